// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include <Eigen/Core>

namespace motiondex {

// The right singular vectors of a wide matrix F (r×n, r < n) from its small
// side: FFᵀ (r×r) has the same non-zero eigenvalues as FᵀF (n×n), and each right
// singular vector is Fᵀw/σ for an eigenvector w of FFᵀ. O(r²·n + r³) instead of
// the n×n eigensolve's O(n³): a take of 3 frames × 2,000 channels, or a
// library of 4 takes of 2,000 channels, decomposes in microseconds, not seconds.
struct SmallSideSvd
{
    Eigen::VectorXd squares; // n: σᵢ², descending, zero past r
    // n×c, c ≤ r: the vectors of the eigenvalues well above rounding noise (see
    // the .cpp); the rest span FᵀF's null space (completeOrthonormal).
    Eigen::MatrixXd vectors;
};

// F must be finite and not all zero (callers say why in their own words).
// Throws std::invalid_argument when the eigensolver does not converge.
SmallSideSvd smallSideSvd(const Eigen::MatrixXd &factor);

// `count` orthonormal columns whose first vectors.cols() are `vectors`
// (orthonormal, n rows, count ≤ n); the others an orthonormal basis of part of
// their complement, from the Householder reflectors of their QR: O(n·c·count),
// never an n×n matrix. Any basis of a null space is as right as another (an
// n×n eigensolver returns an arbitrary one too).
Eigen::MatrixXd completeOrthonormal(const Eigen::MatrixXd &vectors, Eigen::Index count);

} // namespace motiondex
