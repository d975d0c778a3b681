// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include "input_normalisation.h"

#include <Eigen/Core>

#include <vector>

namespace motiondex {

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
    // The references hold the channel (nearly) still: its spread is below the
    // floor, and the deviations are counted against the floor instead.
    bool stillInReferences = false;
};

// Every channel, most different first (ties by channel). Throws
// std::invalid_argument when there is no reference, a take has fewer than
// two frames, or the channel counts differ.
std::vector<ChannelDifference> channelDifferences(const Eigen::MatrixXd &attempt,
                                                  const std::vector<Eigen::MatrixXd> &references,
                                                  const InputNormalisation &normalisation, int alignedFrames = 64);

// The therapist's profile of a long recording (a walk) against a patient's
// reference recordings: for each channel, in its own units (no
// normalisation: a therapist reads degrees, g or volts), how far the take's
// mean and standard deviation lie from the references' mean ones:
// difference = √((μ − μ̄)² + (s − s̄)²). `spread` is the references' own
// RMS of that distance from their mean, and `deviations` the ratio (with the
// same floor as above). In channel order, like the gait literature's Movement
// Analysis Profile (which compares gait-cycle-normalised curves; this compares
// each channel's level and range, which needs no cycle detection). Throws
// like channelDifferences.
std::vector<ChannelDifference> channelProfile(const Eigen::MatrixXd &take,
                                              const std::vector<Eigen::MatrixXd> &references);

} // namespace motiondex
