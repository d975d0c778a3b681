// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include <Eigen/Core>

namespace motiondex {

// What the DTW second opinion compares: a take's normalised frames, and beside
// each channel its rate of change (central differences, one-sided at the
// ends) divided by the library's spread of that rate and multiplied by a
// weight. Two signs that pass through the same postures at different speeds or
// in different directions differ in the rates where the values alone may not
// (value-and-derivative DTW). A weight of 1 gives the rates the same spread as
// the values. Weight 0, the default (IndexParams::dtwRateWeight): the values
// alone.
class DtwInput
{
public:
    // Streams a library's normalised takes into the spread of their rates, one
    // take at a time (a library's frames may be larger than a second copy fits).
    class Accumulator
    {
    public:
        // Throws std::invalid_argument when the channel count differs from the first take's.
        void add(const Eigen::MatrixXd &normalisedTake);
        // Throws std::invalid_argument for a negative weight.
        DtwInput finish(double weight) const;

    private:
        Eigen::VectorXd m_sum;     // of the rates over all frames
        Eigen::VectorXd m_squares; // of their squares
        double m_frames = 0.0;
    };

    DtwInput() = default; // the values alone

    double weight() const { return m_weight; }
    const Eigen::VectorXd &rateSpread() const { return m_rateSpread; }
    // frames × 2·channels, or the frames themselves for weight 0 (taken by
    // value, so that a temporary moves through: the default costs no copy).
    // Throws std::invalid_argument when the channel count is not the library's.
    Eigen::MatrixXd apply(Eigen::MatrixXd normalised) const;

private:
    double m_weight = 0.0;
    Eigen::VectorXd m_rateSpread;
};

// The rate of change of every channel: (x[t+1] − x[t−1]) / 2 inside, the
// difference to the neighbour at either end, zero for a single frame.
Eigen::MatrixXd rateOfChange(const Eigen::MatrixXd &frames);

} // namespace motiondex
