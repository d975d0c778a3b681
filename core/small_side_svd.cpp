// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "small_side_svd.h"

#include <Eigen/Eigenvalues>
#include <Eigen/QR>

#include <stdexcept>
#include <string>

namespace motiondex {

namespace {

// Below this share of the largest eigenvalue, Fᵀw/σ is mostly rounding noise
// (its error grows like ε·σ₁/σ): such a direction is left to the completion,
// where its weight (≤ 1e-12 of the largest) changes nothing.
constexpr double kNoiseShare = 1e-12;

} // namespace

SmallSideSvd smallSideSvd(const Eigen::MatrixXd &factor)
{
    const Eigen::Index n = factor.cols();
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(factor * factor.transpose());
    if (solver.info() != Eigen::Success)
        throw std::invalid_argument("the eigen-decomposition did not converge");
    // Eigen sorts ascending; descending is wanted.
    const Eigen::VectorXd small = solver.eigenvalues().reverse().cwiseMax(0.0);
    const Eigen::Index rank = std::min(small.size(), n);
    SmallSideSvd svd;
    svd.squares = Eigen::VectorXd::Zero(n);
    svd.squares.head(rank) = small.head(rank);
    Eigen::Index kept = 0;
    while (kept < rank && small(kept) > kNoiseShare * small(0))
        ++kept;
    svd.vectors = factor.transpose() * solver.eigenvectors().rowwise().reverse().leftCols(kept);
    for (Eigen::Index i = 0; i < kept; ++i)
        svd.vectors.col(i) /= std::sqrt(small(i));
    return svd;
}

Eigen::MatrixXd completeOrthonormal(const Eigen::MatrixXd &vectors, Eigen::Index count)
{
    const Eigen::Index held = vectors.cols();
    const Eigen::Index n = vectors.rows();
    if (count <= held)
        return vectors.leftCols(count);
    if (count > n)
        throw std::invalid_argument("there are no " + std::to_string(count) + " orthonormal vectors of length "
                                    + std::to_string(n));
    Eigen::MatrixXd result(n, count);
    result.leftCols(held) = vectors;
    // The reflectors map e₁…e_c onto the held vectors' span (up to sign) and the
    // next unit vectors onto its orthogonal complement.
    const Eigen::HouseholderQR<Eigen::MatrixXd> qr(vectors);
    result.rightCols(count - held) = qr.householderQ() * Eigen::MatrixXd::Identity(n, count).rightCols(count - held);
    return result;
}

} // namespace motiondex
