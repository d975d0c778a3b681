// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include "motion_segmenter.h"
#include "take.h"

#include <utility>
#include <vector>

namespace motiondex {

// How well the segmenter finds attempts whose bounds are known: separate takes
// (one sign each) joined into one stream, as a student performs them one after
// another with pauses.

// The inverse of each channel's spread within takes (pooled over the takes;
// 0 for a channel that does not move): the segmenter's weights, as the
// library's centred normalisation scales channels.
Eigen::VectorXd withinTakeWeights(const std::vector<Take> &takes);

struct JoinedStream
{
    Eigen::MatrixXd frames;
    std::vector<std::pair<long long, long long>> attempts; // first and last frame of each take
};

// The takes in order, with `gapSeconds` between two: the hand moves slowly
// (a raised cosine over the whole gap) from where one take ended to where the
// next begins, with sensor noise as in the takes' stillest moments (seeded:
// the same stream every time).
JoinedStream joinWithPauses(const std::vector<Take> &takes, double rate, double gapSeconds, unsigned seed = 1);

struct SegmentationScore
{
    int attempts = 0;
    int found = 0;        // segments the segmenter returned
    int matched = 0;      // attempts found by a segment overlapping them by at least half (IoU ≥ 0.5)
    int spurious = 0;     // segments matching no attempt
    double meanIoU = 0.0; // over the matched attempts
    double recall() const { return attempts ? double(matched) / attempts : 0.0; }
    double precision() const { return found ? double(found - spurious) / found : 0.0; }
};

// The segments MotionSegmenter cuts from the stream, as [first, last] frames.
std::vector<std::pair<long long, long long>> segmentStream(const Eigen::MatrixXd &frames, double rate,
                                                           const Eigen::VectorXd &weights,
                                                           const SegmenterOptions &options);
SegmentationScore scoreSegments(const std::vector<std::pair<long long, long long>> &attempts,
                                const std::vector<std::pair<long long, long long>> &segments);

} // namespace motiondex
