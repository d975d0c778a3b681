#pragma once

#include <Eigen/Core>

namespace motiondex {

// The SVD facts of one take M (m frames × n attributes) that indexing and Psi use.
// Computed from the n×n square matrix MᵀM: its eigenvectors are M's right
// singular vectors and its eigenvalues (= its singular values, MᵀM being
// positive semi-definite) are the squares of M's singular values. Psi, as
// published, weights by the singular values of the square matrix, so those are
// what is kept. n is small (22–100) while m is not, so this costs one m·n²
// product and an n×n symmetric eigensolve instead of an SVD of M.
struct MotionSignature
{
    Eigen::VectorXd eigenvalues; // of MᵀM, descending, clamped at 0
    Eigen::MatrixXd vectors;     // n×n; column i pairs with eigenvalues(i)

    Eigen::Index attributes() const { return vectors.rows(); }
    // The first right singular vector u₁ of M (unit length; its sign is arbitrary).
    Eigen::VectorXd firstVector() const { return vectors.col(0); }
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

} // namespace motiondex
