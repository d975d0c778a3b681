// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include <Eigen/Core>

namespace motiondex {

// The sufficient statistics of one take M (m frames × n channels) for every
// input normalisation the index offers: its frame count, its channel means μ
// and its centred Gram matrix C = XᵀX of the centred frames X = M − 1μᵀ. Any
// normalised matrix (M − 1cᵀ)·D, with c a per-channel offset and D a diagonal
// scale, has Gram matrix D (C + m (μ − c)(μ − c)ᵀ) D, so a library keeps these
// numbers per take and re-derives every signature when its statistics change
// without going back to the frames. C is computed from centred values, which
// keeps it accurate when a channel's offset dwarfs its motion (a bend sensor
// resting at 0.9, a marker a metre from the origin).
//
// A take with fewer frames than channels keeps X itself instead of C: X is
// then the smaller of the two (3 frames of 2,000 channels: 6,000 values, not
// 4 million), and its signature is computed on the frames' side (m×m), so the
// cost stays O(m·n·min(m, n)).
struct TakeMoments
{
    Eigen::Index frames = 0;
    Eigen::VectorXd mean;          // n
    Eigen::MatrixXd centredGram;   // n×n, symmetric; empty when isThin()
    Eigen::MatrixXd centredFrames; // X, m×n, when m < n; else empty

    Eigen::Index channels() const { return mean.size(); }
    bool isEmpty() const { return frames == 0; }
    bool isThin() const { return centredFrames.size() > 0; }
    // The diagonal of C: each channel's sum of squares about its take mean.
    Eigen::VectorXd centredSquares() const;
    // C itself, n×n, from either form (tests and small takes; the index does not need it).
    Eigen::MatrixXd fullCentredGram() const;

    // Throws std::invalid_argument for an empty or non-finite matrix.
    static TakeMoments of(const Eigen::MatrixXd &frames);
};

} // namespace motiondex
