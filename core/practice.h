// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include "input_normalisation.h"
#include "motion_index.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace motiondex {

// A teacher's practice: a student performs a target sign, and the answer is
// whether the attempt was that sign, which sign it looked like otherwise, and
// which channels were off. Used by `motiondex-cli practice`; the GUI's
// practice mode is to call the same functions from its worker.

// How one channel of an attempt differs from a label's references, after the
// library's input normalisation and with every take stretched to the same
// number of frames (a linear time alignment: a slower attempt is compared
// point for point with the references' course, not frame by frame).
struct ChannelDifference
{
    Eigen::Index channel = 0;
    // RMS over the aligned frames of (attempt − the references' mean course).
    double difference = 0.0;
    // The references' usual spread: the RMS of each reference about that same
    // mean course. 0 with a single reference.
    double spread = 0.0;
    // difference / max(spread, a floor of a tenth of the median channel's
    // spread): how many of the references' usual deviations the attempt is
    // away. What the channels are ranked by.
    double deviations = 0.0;
};

// Every channel, most different first (ties by channel). Throws
// std::invalid_argument when there is no reference, a take has fewer than
// two frames, or the channel counts differ.
std::vector<ChannelDifference> channelDifferences(const Eigen::MatrixXd &attempt,
                                                  const std::vector<Eigen::MatrixXd> &references,
                                                  const InputNormalisation &normalisation, int alignedFrames = 64);

enum class PracticeOutcome {
    Match,  // the calibrated verdict accepts the attempt as the target
    Wrong,  // it confidently matches another label instead
    NoMatch // neither: not recognised (the targeted verdict may be "uncertain")
};
const char *practiceOutcomeName(PracticeOutcome outcome); // "match", "wrong", "no-match"

struct PracticeGrade
{
    PracticeOutcome outcome = PracticeOutcome::NoMatch;
    std::string target;
    std::string matchedLabel;   // Match: the target; Wrong: the label it was taken for; else empty
    Verdict targeted;           // "was this an attempt at target?" (scored against the target's references)
    Verdict best;               // "what was it?" (the untargeted verdict)
    std::vector<Match> nearest; // the nearest library takes, best first
};

// Grades one attempt with the index's calibrated verdict. Throws
// std::invalid_argument for a take the index cannot describe (another channel
// count, no motion).
PracticeGrade gradeAttempt(const MotionIndex &index, const TakeMoments &attempt, const std::string &target,
                           int nearest = 5);

} // namespace motiondex
