// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "feature_space.h"
#include "small_side_svd.h"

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
    return fromGram(gram, components);
}

FeatureSpace FeatureSpace::fromParts(Eigen::MatrixXd basis, Eigen::VectorXd singularValues, int components)
{
    if (basis.rows() != basis.cols() || basis.rows() == 0 || singularValues.size() != basis.rows() || components < 1
        || !basis.allFinite() || !singularValues.allFinite())
        throw std::invalid_argument("the stored feature space is malformed");
    FeatureSpace space;
    space.m_basis = std::move(basis);
    space.m_singularValues = std::move(singularValues);
    space.m_components = int(std::min<Eigen::Index>(components, space.m_basis.rows()));
    return space;
}

FeatureSpace FeatureSpace::fromGram(const Eigen::MatrixXd &gram, int components)
{
    const Eigen::Index n = gram.rows();
    if (n == 0 || gram.cols() != n)
        throw std::invalid_argument("a feature space needs a square, non-empty Gram matrix");
    if (components < 1)
        throw std::invalid_argument("a feature space needs at least one component");
    if (!gram.allFinite())
        throw std::invalid_argument("the library's first singular vectors hold a NaN or Inf");
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(gram);
    if (solver.info() != Eigen::Success)
        throw std::invalid_argument("the SVD of the library's first singular vectors did not converge");

    FeatureSpace space;
    space.m_basis = solver.eigenvectors().rowwise().reverse();
    space.m_singularValues = solver.eigenvalues().reverse().cwiseMax(0.0).cwiseSqrt();
    space.fixSigns();
    space.m_components = int(std::min<Eigen::Index>(components, n));
    return space;
}

FeatureSpace FeatureSpace::fromRows(const Eigen::MatrixXd &rows, int components)
{
    const Eigen::Index n = rows.cols();
    if (rows.rows() >= n) // the n×n side is the small one
        return fromGram(rows.transpose() * rows, components);
    if (components < 1)
        throw std::invalid_argument("a feature space needs at least one component");
    if (!rows.allFinite())
        throw std::invalid_argument("the library's first singular vectors hold a NaN or Inf");
    if (!(rows.squaredNorm() > 0.0))
        throw std::invalid_argument("a feature space needs at least one take");
    SmallSideSvd svd = smallSideSvd(rows);
    FeatureSpace space;
    space.m_components = int(std::min<Eigen::Index>(components, n));
    space.m_basis = completeOrthonormal(svd.vectors, std::max<Eigen::Index>(space.m_components, svd.vectors.cols()));
    space.m_singularValues = svd.squares.cwiseSqrt();
    space.fixSigns();
    return space;
}

void FeatureSpace::fixSigns()
{
    for (Eigen::Index j = 0; j < m_basis.cols(); ++j) {
        Eigen::Index largest = 0;
        m_basis.col(j).cwiseAbs().maxCoeff(&largest);
        if (m_basis(largest, j) < 0)
            m_basis.col(j) *= -1.0;
    }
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
