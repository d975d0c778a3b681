// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include <Eigen/Core>

#include <string>
#include <vector>

namespace motiondex {

// A walk cut into its strides. A therapist compares a patient's walk stride by
// stride; fixed windows cut strides at arbitrary phases, so two windows of
// the same walk differ by where in the stride they begin.
//
// The cut needs no knowledge of where the sensors are: the stride is the lag
// at which the recording repeats best (the channels' mean autocorrelation,
// searched between 0.4 and 3 seconds), and its events are the peaks of the
// channel that repeats best at that lag (on HuGaDB a shin gyroscope), one peak
// per stride, standing above half the channel's spread. A cycle runs from one
// event to the next; a gap between events that is not about one stride (a
// pause, a turn) is not a cycle. A recording that does not repeat has no
// cycles and says why: the mean autocorrelation at the stride is below
// `minimumPeriodicity`, or rises less than `minimumRise` above its dip at
// shorter lags (a drift correlates with itself at every lag, without a dip).
struct GaitCycleOptions
{
    double shortestStrideSeconds = 0.4;
    double longestStrideSeconds = 3.0;
    double minimumPeriodicity = 0.3; // mean normalised autocorrelation at the stride
    double minimumRise = 0.3;        // above its lowest at shorter lags
    // A cycle is kept when its length is within these fractions of the stride.
    double shortestCycle = 0.6;
    double longestCycle = 1.5;
};

struct FrameSpan
{
    Eigen::Index first = 0; // 0-based
    Eigen::Index count = 0;
};

struct GaitCycles
{
    std::vector<FrameSpan> cycles; // in time order, not overlapping
    int stride = 0;                // frames, the lag found
    int eventChannel = -1;         // column whose peaks cut the cycles
    double periodicity = 0.0;      // mean normalised autocorrelation at `stride`
    std::string failure;           // why there are no cycles; empty when there are
};

// `rate`: frames per second (0 or less: 100, the delimited-text default).
GaitCycles findGaitCycles(const Eigen::MatrixXd &frames, double rate, const GaitCycleOptions &options = {});

} // namespace motiondex
