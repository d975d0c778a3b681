#include "feature_space.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <stdexcept>

namespace motiondex {

FeatureSpace FeatureSpace::fromFirstVectors(const std::vector<Eigen::VectorXd> &firstVectors, int components)
{
    if (firstVectors.empty())
        throw std::invalid_argument("a feature space needs at least one take");
    const Eigen::Index n = firstVectors.front().size();
    if (components < 1)
        throw std::invalid_argument("a feature space needs at least one component");

    // Z = eigenvectors of AᵀA (n×n), Σ² its eigenvalues: the same as an SVD of
    // the N×n matrix A, at O(N·n²) instead of holding A.
    Eigen::MatrixXd gram = Eigen::MatrixXd::Zero(n, n);
    for (const auto &v : firstVectors) {
        if (v.size() != n)
            throw std::invalid_argument("takes with different attribute counts cannot share a feature space");
        gram.selfadjointView<Eigen::Lower>().rankUpdate(v);
    }
    gram = gram.selfadjointView<Eigen::Lower>();
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(gram);
    if (solver.info() != Eigen::Success)
        throw std::invalid_argument("the SVD of the library's first singular vectors did not converge");

    FeatureSpace space;
    space.m_basis = solver.eigenvectors().rowwise().reverse();
    space.m_singularValues = solver.eigenvalues().reverse().cwiseMax(0.0).cwiseSqrt();
    // Z's columns have arbitrary signs; fix them so that rebuilding the same
    // library gives the same tree.
    for (Eigen::Index j = 0; j < n; ++j) {
        Eigen::Index largest = 0;
        space.m_basis.col(j).cwiseAbs().maxCoeff(&largest);
        if (space.m_basis(largest, j) < 0)
            space.m_basis.col(j) *= -1.0;
    }
    space.m_components = int(std::min<Eigen::Index>(components, n));
    return space;
}

Eigen::VectorXd FeatureSpace::project(const Eigen::VectorXd &firstVector) const
{
    if (firstVector.size() != m_basis.rows())
        throw std::invalid_argument("the take has " + std::to_string(firstVector.size())
                                    + " attributes but the library has " + std::to_string(m_basis.rows()));
    Eigen::VectorXd feature = m_basis.leftCols(m_components).transpose() * firstVector;
    if (feature(0) < 0)
        feature = -feature;
    return feature;
}

} // namespace motiondex
