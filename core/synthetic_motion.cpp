// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "synthetic_motion.h"

#include <array>
#include <cmath>
#include <numbers>
#include <random>

namespace motiondex {

namespace {

constexpr std::array gestureNames{"wave",  "point", "fist",   "pinch", "thumbs-up", "ok",
                                  "open",  "grab",  "peace",  "call",  "swipe",     "circle",
                                  "tap",   "flick", "rotate", "count"};

std::mt19937_64 generatorFor(std::uint64_t seed, int classIndex, int repetition)
{
    std::seed_seq sequence{seed, std::uint64_t(classIndex), std::uint64_t(repetition) + 1000003u};
    return std::mt19937_64(sequence);
}

struct ChannelPrototype
{
    double offset, amplitude, cycles, phase, harmonic;
};

std::vector<ChannelPrototype> prototypeOf(int classIndex, const SyntheticGestureOptions &options)
{
    auto random = generatorFor(options.seed, classIndex, -1);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::vector<ChannelPrototype> channels(static_cast<std::size_t>(options.attributes));
    for (auto &c : channels) {
        c.offset = 0.1 + 0.8 * unit(random);
        // About one sensor in five is idle during a gesture.
        c.amplitude = unit(random) < 0.2 ? 0.0 : 0.05 + 0.35 * unit(random);
        c.cycles = 0.5 + 1.5 * unit(random);
        c.phase = 2 * std::numbers::pi * unit(random);
        c.harmonic = 0.3 * unit(random);
    }
    return channels;
}

} // namespace

std::string syntheticGestureName(int classIndex)
{
    if (classIndex >= 0 && classIndex < int(gestureNames.size()))
        return gestureNames[std::size_t(classIndex)];
    return "gesture-" + std::to_string(classIndex + 1);
}

Take makeSyntheticGesture(int classIndex, int repetition, const SyntheticGestureOptions &options)
{
    const auto prototype = prototypeOf(classIndex, options);
    auto random = generatorFor(options.seed, classIndex, repetition);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::normal_distribution<double> noise(0.0, options.noise);

    const int frames = options.minFrames + int(unit(random) * (options.maxFrames - options.minFrames + 1));
    // t -> t^γ warps the gesture's pace unevenly, as a person's repetition does.
    const double warp = 1.0 + options.speedVariation * (2 * unit(random) - 1);
    const double gain = 1.0 + 0.1 * (2 * unit(random) - 1);

    Take take;
    take.frames.resize(frames, options.attributes);
    for (int r = 0; r < frames; ++r) {
        const double t = std::pow(double(r) / double(std::max(1, frames - 1)), warp);
        for (int c = 0; c < options.attributes; ++c) {
            const auto &p = prototype[std::size_t(c)];
            const double angle = 2 * std::numbers::pi * p.cycles * t + p.phase;
            const double value = p.offset + gain * p.amplitude * (std::sin(angle) + p.harmonic * std::sin(2 * angle));
            take.frames(r, c) = p.amplitude == 0.0 ? p.offset : value + noise(random);
        }
    }
    for (int c = 0; c < options.attributes; ++c)
        take.channelNames.push_back("sensor " + std::to_string(c + 1));
    take.frameRate = options.frameRate;
    take.label = syntheticGestureName(classIndex);
    take.performer = "synthetic performer " + std::to_string(repetition % 3 + 1);
    take.source = "synthetic:" + take.label + "-" + std::to_string(repetition + 1);
    return take;
}

std::vector<Take> makeSyntheticGestureLibrary(const SyntheticGestureOptions &options)
{
    std::vector<Take> takes;
    takes.reserve(std::size_t(options.classes) * std::size_t(options.takesPerClass));
    for (int c = 0; c < options.classes; ++c)
        for (int r = 0; r < options.takesPerClass; ++r)
            takes.push_back(makeSyntheticGesture(c, r, options));
    return takes;
}

} // namespace motiondex
