// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include <Eigen/Core>

namespace motiondex {

// The SVD facts of one take M (m frames × n attributes) that indexing and Psi use.
// Computed from the n×n square matrix MᵀM: its eigenvectors are M's right
// singular vectors and its eigenvalues (= its singular values, MᵀM being
// positive semi-definite) are the squares of M's singular values. Psi, as
// published, weights by the singular values of the square matrix, so those are
// what is kept. For a take with many frames and few attributes (22–100) this
// costs one m·n² product and an n×n symmetric eigensolve instead of an SVD of
// M. A take with fewer frames than attributes is decomposed on its small side
// instead (signatureFromFactor): the m×m matrix MMᵀ has the same non-zero
// eigenvalues, and each right singular vector is Mᵀu/σ.
struct MotionSignature
{
    Eigen::VectorXd eigenvalues; // n, of MᵀM, descending, clamped at 0
    // n×c, c ≤ n: column i pairs with eigenvalues(i). A signature decomposed on
    // the frames' side holds only the vectors of its non-zero eigenvalues; the
    // rest span MᵀM's null space, where any orthonormal basis is as right as
    // another (an n×n eigensolver returns an arbitrary one too).
    Eigen::MatrixXd vectors;

    Eigen::Index attributes() const { return vectors.rows(); }
    // The first right singular vector u₁ of M (unit length; its sign is arbitrary).
    Eigen::VectorXd firstVector() const { return vectors.col(0); }
    // The first `count` (≤ n) right singular vectors; those past vectors.cols()
    // complete the basis with an orthonormal basis of the null space.
    Eigen::MatrixXd leadingVectors(Eigen::Index count) const;
    // σ₁/Σσ of M itself (Figure 2 of the paper plots this share).
    double firstSingularValueShare() const;
};

// Throws std::invalid_argument for an empty, non-finite or all-zero matrix:
// its decomposition has no meaningful first direction. The paper's raw values;
// InputNormalisation::signature() gives the normalised ones.
MotionSignature computeSignature(const Eigen::MatrixXd &frames);

// The signature of the take whose MᵀM is `gram` (n×n, symmetric, positive
// semi-definite). Throws std::invalid_argument when it is zero or non-finite.
MotionSignature signatureFromGram(const Eigen::MatrixXd &gram);

// The signature of the take whose MᵀM is FᵀF, computed on F's row side
// (r×r for F of r×n), for r < n. Throws like signatureFromGram.
MotionSignature signatureFromFactor(const Eigen::MatrixXd &factor);

} // namespace motiondex
