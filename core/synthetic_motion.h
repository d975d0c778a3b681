// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include "take.h"

#include <cstdint>
#include <vector>

namespace motiondex {

// Synthetic data-glove gestures made by the project itself: the demo library
// of the application and the large libraries of the benchmark. Each class is a
// prototype of smooth channel curves (some sensors idle, as on a real glove);
// a repetition warps its speed, changes its length, scales its amplitude and
// adds sensor noise. Deterministic for a given seed, class and repetition.
struct SyntheticGestureOptions
{
    int classes = 12;
    int takesPerClass = 5;
    int attributes = 22;
    int minFrames = 60;
    int maxFrames = 140;
    double frameRate = 100.0;
    double noise = 0.02;          // sensor noise, in units of a channel's full range
    double speedVariation = 0.25; // repetitions run up to this much faster or slower
    std::uint64_t seed = 2026;
};

// Names for the first classes ("wave", "point", ...), then "gesture-N".
std::string syntheticGestureName(int classIndex);
Take makeSyntheticGesture(int classIndex, int repetition, const SyntheticGestureOptions &options);
std::vector<Take> makeSyntheticGestureLibrary(const SyntheticGestureOptions &options);

} // namespace motiondex
