// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include "gait_cycles.h"
#include "motion_index.h"
#include "verdict.h"

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace motiondex {

// A recording cut into windows asks, window by window, "does this move like
// the references?". The library's thresholds cannot answer that: they were
// calibrated on whole takes against whole takes, and a window of a walk scores
// lower against whole walks than a whole walk does (measured on HuGaDB: every
// window of a patient's own new walk scored 0.8–1.45 against a whole-walk
// threshold of 1.71, so not one was accepted). So the thresholds for windows
// are calibrated on windows of the same length, cut from the library's own
// takes, as the library's calibration does for whole takes:
// - wrong answers: windows of the other labels' takes, each scored against the
//   target's references with its own take left out (another known person's
//   new walk) and with its whole label left out (a person the library has
//   never seen); the match threshold is where the library's false-accept rate
//   of them remains (VerdictParams::falseAcceptRate);
// - right answers, reported and not used for the threshold: windows of each of
//   the target's references against the other references, the reference left
//   out with its group — what a new recording of the same person should get.
struct CalibrationTake
{
    std::int64_t id = 0; // as the index knows it
    std::string label;
    Eigen::MatrixXd frames;
    double frameRate = 0.0; // frames per second, for gait cycles (0: not known)
};

struct WindowCalibration
{
    VerdictCalibration::Thresholds thresholds; // from the wrong windows' scores
    int window = 0;                            // frames; 0 with gaitCycles
    bool gaitCycles = false;                   // calibrated on gait cycles (calibrateCycles), not windows
    std::size_t otherTakes = 0;                // takes of other labels that gave wrong windows
    std::size_t referenceWindows = 0;          // right-answer windows scored
    std::size_t referenceWindowsAccepted = 0;  // of them, at or above the match threshold

    bool isCalibrated() const { return !thresholds.wrong.empty(); }
    double referenceAcceptance() const
    {
        return referenceWindows ? double(referenceWindowsAccepted) / double(referenceWindows) : 0.0;
    }
};

// `takes`: the target's references and takes of other labels, as the index
// holds them; takes shorter than a window, or whose windows do not move, give
// no samples. At most `windowsPerTake` windows of a take, spread evenly over it,
// so a library of long recordings calibrates in a bounded time.
WindowCalibration calibrateWindows(const MotionIndex &index, const std::string &target,
                                   const std::vector<CalibrationTake> &takes, int window, int windowsPerTake = 16);

// The same on gait cycles (findGaitCycles) instead of windows, for a recording
// cut into its strides: at most `cyclesPerTake` cycles of a take, spread evenly
// over it; a take in which no cycle is found gives no samples.
WindowCalibration calibrateCycles(const MotionIndex &index, const std::string &target,
                                  const std::vector<CalibrationTake> &takes, int cyclesPerTake = 16);

} // namespace motiondex
