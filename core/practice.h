// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include "channel_difference.h"
#include "motion_index.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace motiondex {

// A teacher's practice: a student performs a target sign, and the answer is
// whether the attempt was that sign, which sign it looked like otherwise, and
// which channels were off (channel_difference.h). Used by `motiondex-cli practice`; the GUI's
// practice mode is to call the same functions from its worker.

// In this order (the CLI's tallies index by it). A confident other sign wins
// over an uncertain target: "it looked like Y" tells the student more.
enum class PracticeOutcome {
    Match,     // the calibrated verdict accepts the attempt as the target
    Wrong,     // it confidently matches another label instead
    Uncertain, // neither, and the targeted verdict is "uncertain": close to the target, not sure
    NoMatch    // none of these: not recognised as the target
};
constexpr int kPracticeOutcomes = 4;
const char *practiceOutcomeName(PracticeOutcome outcome); // "match", "wrong", "uncertain", "no-match"

struct PracticeGrade
{
    PracticeOutcome outcome = PracticeOutcome::NoMatch;
    std::string target;
    std::string matchedLabel;   // Match: the target; Wrong: the label it was taken for; else empty
    Verdict targeted;           // "was this an attempt at target?" (scored against the target's references)
    Verdict best;               // "what was it?" (the untargeted verdict)
    std::vector<Match> nearest; // the nearest library takes, best first
};

// Grades one attempt (its frames, as recorded) with the index's calibrated
// verdict. Throws std::invalid_argument for a take the index cannot describe
// (another channel count, no motion).
PracticeGrade gradeAttempt(const MotionIndex &index, const Eigen::MatrixXd &attempt, const std::string &target,
                           int nearest = 5);

} // namespace motiondex
