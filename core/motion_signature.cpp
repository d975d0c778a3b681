// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "motion_signature.h"
#include "small_side_svd.h"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <stdexcept>

namespace motiondex {

namespace {

// Eigen sorts ascending; the paper's order is descending.
Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solveSymmetric(const Eigen::MatrixXd &square)
{
    if (!square.allFinite())
        throw std::invalid_argument("the motion matrix's values are too large to square");
    if (!(square.trace() > 0.0))
        throw std::invalid_argument("the motion matrix is all zeros");
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(square);
    if (solver.info() != Eigen::Success)
        throw std::invalid_argument("the eigen-decomposition of MᵀM did not converge");
    return solver;
}

} // namespace

double MotionSignature::firstSingularValueShare() const
{
    const double sum = eigenvalues.cwiseSqrt().sum();
    return sum > 0 ? std::sqrt(eigenvalues(0)) / sum : 0.0;
}

Eigen::MatrixXd MotionSignature::leadingVectors(Eigen::Index count) const
{
    return completeOrthonormal(vectors, count);
}

MotionSignature computeSignature(const Eigen::MatrixXd &frames)
{
    if (frames.rows() == 0 || frames.cols() == 0)
        throw std::invalid_argument("cannot decompose an empty motion matrix");
    if (!frames.allFinite())
        throw std::invalid_argument("the motion matrix holds a NaN or Inf");
    if (frames.rows() < frames.cols())
        return signatureFromFactor(frames);
    return signatureFromGram(frames.transpose() * frames);
}

MotionSignature signatureFromGram(const Eigen::MatrixXd &gram)
{
    const auto solver = solveSymmetric(gram);
    MotionSignature signature;
    signature.eigenvalues = solver.eigenvalues().reverse().cwiseMax(0.0);
    signature.vectors = solver.eigenvectors().rowwise().reverse();
    return signature;
}

MotionSignature signatureFromFactor(const Eigen::MatrixXd &factor)
{
    if (!factor.allFinite())
        throw std::invalid_argument("the motion matrix holds a NaN or Inf");
    if (!(factor.squaredNorm() > 0.0))
        throw std::invalid_argument("the motion matrix is all zeros");
    if (!std::isfinite(factor.squaredNorm()))
        throw std::invalid_argument("the motion matrix's values are too large to square");
    SmallSideSvd svd = smallSideSvd(factor);
    MotionSignature signature;
    signature.eigenvalues = std::move(svd.squares);
    signature.vectors = std::move(svd.vectors);
    return signature;
}

} // namespace motiondex
