// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include "evaluation.h"

#include <functional>
#include <vector>

namespace motiondex {

// Choosing δ and ε for a target recall on the library itself: every
// candidate (δ estimator × ε) is evaluated leaving each query take (and its
// group) out, as the paper's section 6 counts, and the one that prunes most
// while keeping at least the target recall wins. The paper's δ with ε = 1
// keeps every same-label take by construction, so a choice always exists.
struct RecallChoice
{
    IndexParams params;  // the base with the chosen δ estimator and ε
    double recall = 0.0; // measured for the choice
    double pruningRate = 0.0;
    struct Candidate
    {
        DeltaOptions delta;
        double epsilon = 0.0;
        double recall = 0.0;
        double pruningRate = 0.0;
    };
    std::vector<Candidate> tried;
};

// `progress(done, total)` may return false to stop early (the best so far is returned).
RecallChoice chooseForRecall(const Evaluation &evaluation, const IndexParams &base, double targetRecall,
                             std::size_t maxQueries = 300, const std::function<bool(int, int)> &progress = {});

} // namespace motiondex
