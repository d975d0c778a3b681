// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include "motion_signature.h"

namespace motiondex {

// Psi of Li & Prabhakaran (2005), section 5.2 of the indexing paper:
//   Psi(Q,P) = 1/2 · Σ_{i=1..k} (σᵢ/Σσ + λᵢ/Σλ) · |uᵢ·vᵢ|
// σ,u from QᵀQ and λ,v from PᵀP; the sums run over all n values, as
// published. Psi lies in [0,1]; for identical takes it is the share of the
// first k singular values (1 when k = n, just under 1 for k = 6 since the
// first values dominate). k is clamped to n.
double psiSimilarity(const MotionSignature &query, const MotionSignature &take, int k = 6);

// What Psi needs of one take, in the layout the scans read: the first k
// vectors and their weights σᵢ/Σσ.
struct PsiProfile
{
    Eigen::MatrixXd vectors; // n×k
    Eigen::VectorXd weights; // k

    static PsiProfile fromSignature(const MotionSignature &signature, int k);
};

double psiSimilarity(const PsiProfile &query, const PsiProfile &take);

} // namespace motiondex
