#pragma once

#include <Eigen/Core>

namespace motiondex {

// The sufficient statistics of one take M (m frames × n channels) for every
// input normalisation the index offers: its frame count, its channel means μ
// and its centred Gram matrix C = (M − 1μᵀ)ᵀ(M − 1μᵀ). Any normalised
// matrix (M − 1cᵀ)·D, with c a per-channel offset and D a diagonal scale, has
// Gram matrix D (C + m (μ − c)(μ − c)ᵀ) D, so a library keeps these n×n
// numbers per take and re-derives every signature when its statistics change
// without going back to the frames. C is computed from centred values, which
// keeps it accurate when a channel's offset dwarfs its motion (a bend sensor
// resting at 0.9, a marker a metre from the origin).
struct TakeMoments
{
    Eigen::Index frames = 0;
    Eigen::VectorXd mean;        // n
    Eigen::MatrixXd centredGram; // n×n, symmetric

    Eigen::Index channels() const { return mean.size(); }
    bool isEmpty() const { return frames == 0; }

    // Throws std::invalid_argument for an empty or non-finite matrix.
    static TakeMoments of(const Eigen::MatrixXd &frames);
};

} // namespace motiondex
