// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "motion_figure.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace motiondex {

namespace {

bool endsWith(const std::string &s, const char *suffix)
{
    const std::string_view tail(suffix);
    return s.size() > tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

bool isPositional(const Take &take)
{
    const auto &n = take.channelNames;
    if (n.empty() || n.size() % 3 != 0 || n.size() != std::size_t(take.attributeCount()))
        return false;
    for (std::size_t i = 0; i < n.size(); i += 3)
        if (!endsWith(n[i], ".x") || !endsWith(n[i + 1], ".y") || !endsWith(n[i + 2], ".z"))
            return false;
    return true;
}

MotionFigure positionalFigure(const Take &take)
{
    MotionFigure figure;
    figure.positions = take.frames;
    figure.frameRate = take.frameRate;
    const int points = int(take.channelNames.size() / 3);
    for (int p = 0; p < points; ++p) {
        const std::string &x = take.channelNames[std::size_t(3 * p)];
        figure.names.push_back(x.substr(0, x.size() - 2));
        const int parent = std::size_t(p) < take.jointParents.size() ? take.jointParents[std::size_t(p)] : -1;
        figure.parents.push_back(parent >= 0 && parent < points ? parent : -1);
    }
    return figure;
}

// The channels of one hand of an Auslan take, as the .tsd reader names them.
constexpr std::array<const char *, 11> kHandChannels{"x",     "y",    "z",      "roll", "pitch", "yaw",
                                                     "thumb", "fore", "middle", "ring", "little"};

int channelIndex(const Take &take, const std::string &name)
{
    for (std::size_t c = 0; c < take.channelNames.size(); ++c)
        if (take.channelNames[c] == name)
            return int(c);
    return -1;
}

// Each hand: a wrist at the tracked place, turned by roll, pitch and yaw
// (the glove reports them as fractions of a turn), and five fingers of three
// joints; a finger's bend (0 straight, 1 fully bent) curls each of its joints
// by up to 90 degrees. The hand's proportions are a generic adult's, in the
// tracker's units (about metres).
MotionFigure gloveFigure(const Take &take)
{
    struct Hand
    {
        const char *prefix;
        std::array<int, 11> channels;
    };
    std::array<Hand, 2> hands{Hand{"non-dominant", {}}, Hand{"dominant", {}}};
    for (Hand &hand : hands)
        for (std::size_t c = 0; c < kHandChannels.size(); ++c)
            hand.channels[c] = channelIndex(take, std::string(hand.prefix) + " " + kHandChannels[c]);
    constexpr int kFingers = 5;
    constexpr int kJoints = 3;
    MotionFigure figure;
    figure.frameRate = take.frameRate;
    for (const Hand &hand : hands) {
        const int wrist = int(figure.names.size());
        figure.names.push_back(std::string(hand.prefix) + " wrist");
        figure.parents.push_back(-1);
        for (int f = 0; f < kFingers; ++f) {
            figure.names.push_back(std::string(hand.prefix) + " " + kHandChannels[std::size_t(6 + f)] + " knuckle");
            figure.parents.push_back(wrist);
            for (int j = 0; j < kJoints; ++j) {
                figure.names.push_back(std::string(hand.prefix) + " " + kHandChannels[std::size_t(6 + f)] + " joint "
                                       + std::to_string(j + 1));
                figure.parents.push_back(int(figure.names.size()) - 2);
            }
        }
    }
    const double turn = 2.0 * std::numbers::pi;
    const std::array<double, kFingers> spread{-0.045, -0.022, 0.0, 0.02, 0.038}; // across the palm
    const std::array<double, kFingers> reach{0.03, 0.09, 0.095, 0.09, 0.08};     // wrist to knuckle
    const std::array<double, kFingers> segment{0.03, 0.028, 0.03, 0.028, 0.022};
    figure.positions.resize(take.frameCount(), 3 * Eigen::Index(figure.names.size()));
    for (Eigen::Index r = 0; r < take.frameCount(); ++r) {
        int p = 0;
        for (std::size_t h = 0; h < hands.size(); ++h) {
            const auto value = [&](int c) { return take.frames(r, hands[h].channels[std::size_t(c)]); };
            const Eigen::Vector3d place(value(0), value(1), value(2));
            const Eigen::Matrix3d turnOfHand = (Eigen::AngleAxisd(value(5) * turn, Eigen::Vector3d::UnitY())
                                                * Eigen::AngleAxisd(value(4) * turn, Eigen::Vector3d::UnitX())
                                                * Eigen::AngleAxisd(value(3) * turn, Eigen::Vector3d::UnitZ()))
                                                   .toRotationMatrix();
            const double side = h == 0 ? -1.0 : 1.0; // the hands mirror each other
            figure.positions.block<1, 3>(r, 3 * p++) = place.transpose();
            for (int f = 0; f < kFingers; ++f) {
                // In the hand's frame: fingers point along -z (away from the signer), y up from the back of the hand.
                Eigen::Vector3d at(side * spread[std::size_t(f)], 0.0, -reach[std::size_t(f)]);
                figure.positions.block<1, 3>(r, 3 * p++) = (place + turnOfHand * at).transpose();
                const double bend = std::clamp(value(6 + f), 0.0, 1.0) * std::numbers::pi / 2.0;
                for (int j = 0; j < kJoints; ++j) {
                    const double angle = bend * double(j + 1);
                    at += segment[std::size_t(f)] * Eigen::Vector3d(0.0, -std::sin(angle), -std::cos(angle));
                    figure.positions.block<1, 3>(r, 3 * p++) = (place + turnOfHand * at).transpose();
                }
            }
        }
    }
    return figure;
}

bool isGlove(const Take &take)
{
    for (const char *prefix : {"non-dominant ", "dominant "})
        for (const char *channel : kHandChannels)
            if (channelIndex(take, std::string(prefix) + channel) < 0)
                return false;
    return true;
}

} // namespace

ReadOptions figureReadOptions()
{
    ReadOptions options;
    options.skeletal = SkeletalAttributes::JointPositions;
    options.rootRelative = false;
    options.alignHeading = false;
    options.scaleByHeight = false;
    return options;
}

MotionFigure figureOf(const Take &take)
{
    if (isPositional(take))
        return positionalFigure(take);
    if (isGlove(take))
        return gloveFigure(take);
    throw std::invalid_argument("its " + std::to_string(take.attributeCount())
                                + " channels are neither positions (x, y, z of joints or markers) nor a glove's");
}

} // namespace motiondex
