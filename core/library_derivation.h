// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include "motion_index.h"

#include <functional>
#include <string>
#include <vector>

namespace motiondex {

// A library's takes as the derivation visits them: by position, twice (the
// normalisation's statistics, then the signatures), possibly from several
// threads at once. The callbacks must be thread-safe and give the same
// answer every time.
struct DerivationInput
{
    std::size_t count = 0;
    std::function<TakeMoments(std::size_t)> moments;
    std::function<std::int64_t(std::size_t)> id;
    std::function<std::string(std::size_t)> label;
    std::function<std::string(std::size_t)> group; // may be empty: every take is its own group
    // May be empty: the index then has no frames for the DTW second opinion
    // (IndexedTake::frames). Only read when IndexParams::dtwRerank asks for it.
    std::function<std::shared_ptr<const Eigen::MatrixXf>(std::size_t)> frames;
};

struct DerivationResult
{
    MotionIndex index;
    // Takes left out of the index: position and why (no signature under the normalisation).
    std::vector<std::pair<std::size_t, std::string>> unindexed;
    double statisticsMs = 0.0;
    double signaturesMs = 0.0;
    double buildMs = 0.0;
};

// Everything a library's index derives from its takes, in one place: the
// normalisation statistics over the whole library, every take's signature
// under them, then Z, the ranges, δ, the trees and the verdict's calibration
// (MotionIndex::build). The same takes in the same order give a bit-identical
// index whatever the thread count: statistics are accumulated in fixed
// blocks and merged in order. `threads` (0: one per core) bounds the
// statistics, the signatures and the calibration alike.
DerivationResult deriveIndex(const DerivationInput &input, const IndexParams &params, unsigned threads = 0);

} // namespace motiondex
