#include "motion_signature.h"

#include <Eigen/Eigenvalues>

#include <stdexcept>

namespace motiondex {

double MotionSignature::firstSingularValueShare() const
{
    const double sum = eigenvalues.cwiseSqrt().sum();
    return sum > 0 ? std::sqrt(eigenvalues(0)) / sum : 0.0;
}

MotionSignature computeSignature(const Eigen::MatrixXd &frames)
{
    if (frames.rows() == 0 || frames.cols() == 0)
        throw std::invalid_argument("cannot decompose an empty motion matrix");
    if (!frames.allFinite())
        throw std::invalid_argument("the motion matrix holds a NaN or Inf");

    return signatureFromGram(frames.transpose() * frames);
}

MotionSignature signatureFromGram(const Eigen::MatrixXd &gram)
{
    if (!gram.allFinite())
        throw std::invalid_argument("the motion matrix's values are too large to square");
    if (!(gram.trace() > 0.0))
        throw std::invalid_argument("the motion matrix is all zeros");

    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(gram);
    if (solver.info() != Eigen::Success)
        throw std::invalid_argument("the eigen-decomposition of MᵀM did not converge");

    // Eigen sorts ascending; the paper's order is descending.
    MotionSignature signature;
    signature.eigenvalues = solver.eigenvalues().reverse().cwiseMax(0.0);
    signature.vectors = solver.eigenvectors().rowwise().reverse();
    return signature;
}

} // namespace motiondex
