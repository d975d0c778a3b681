// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include <Eigen/Core>

#include <vector>

namespace motiondex {

// Section 4 of the paper. A holds the library's first right singular vectors
// as rows; A = WΣZᵀ. A take's feature vector is u₁Z truncated to r components,
// negated when its first component is negative (u₁'s sign is arbitrary).
//
// Z belongs to the library it was built from. Takes enrolled later are
// projected with that same Z (and land in the existing tree); Z, the value
// ranges and δ are recomputed only by a rebuild. Recomputing Z on every insert
// would move every stored feature vector and so every tree entry, turning a
// sub-millisecond insert into a full rebuild, and Z of a large library barely
// moves when one take is added.
class FeatureSpace
{
public:
    FeatureSpace() = default;

    // rows = first right singular vectors (each of length n). Throws
    // std::invalid_argument when there are none or their lengths differ.
    static FeatureSpace fromFirstVectors(const std::vector<Eigen::VectorXd> &firstVectors, int components);
    // The same from AᵀA = Σ u₁u₁ᵀ (n×n), accumulated by the caller.
    static FeatureSpace fromGram(const Eigen::MatrixXd &gram, int components);
    // The same from A itself (N×n), on its small side when N < n (a library of
    // fewer takes than attributes): O(N²·n) instead of an n×n eigensolve.
    static FeatureSpace fromRows(const Eigen::MatrixXd &rows, int components);

    Eigen::VectorXd project(const Eigen::VectorXd &firstVector) const;
    // Rebuilds a stored space (Z with orthonormal columns, n×n; its singular values of length n).
    static FeatureSpace fromParts(Eigen::MatrixXd basis, Eigen::VectorXd singularValues, int components);

    int components() const { return m_components; }
    Eigen::Index attributes() const { return m_basis.rows(); }
    bool isEmpty() const { return m_components == 0; }
    // Z, n×c with components() ≤ c ≤ n: all of it from an n×n eigensolve, the
    // leading columns from the small side (the rest span A's null space).
    const Eigen::MatrixXd &basis() const { return m_basis; }
    const Eigen::VectorXd &singularValues() const { return m_singularValues; } // Σ of A, length n

private:
    // Z's columns have arbitrary signs; fix them so that rebuilding the same
    // library gives the same tree.
    void fixSigns();

    Eigen::MatrixXd m_basis;
    Eigen::VectorXd m_singularValues;
    int m_components = 0;
};

} // namespace motiondex
