// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "psi_similarity.h"

#include <algorithm>

namespace motiondex {

PsiProfile PsiProfile::fromSignature(const MotionSignature &signature, int k)
{
    const Eigen::Index n = signature.attributes();
    const Eigen::Index used = std::clamp<Eigen::Index>(k, 1, n);
    const double total = signature.eigenvalues.sum();
    PsiProfile profile;
    profile.vectors = signature.leadingVectors(used);
    profile.weights = total > 0 ? Eigen::VectorXd(signature.eigenvalues.head(used) / total)
                                : Eigen::VectorXd::Zero(used);
    return profile;
}

double psiSimilarity(const PsiProfile &query, const PsiProfile &take)
{
    const Eigen::Index k = std::min(query.weights.size(), take.weights.size());
    double sum = 0.0;
    for (Eigen::Index i = 0; i < k; ++i)
        sum += (query.weights(i) + take.weights(i)) * std::abs(query.vectors.col(i).dot(take.vectors.col(i)));
    return 0.5 * sum;
}

double psiSimilarity(const MotionSignature &query, const MotionSignature &take, int k)
{
    return psiSimilarity(PsiProfile::fromSignature(query, k), PsiProfile::fromSignature(take, k));
}

} // namespace motiondex
