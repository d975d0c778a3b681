// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "recall_tuning.h"

namespace motiondex {

RecallChoice chooseForRecall(const Evaluation &evaluation, const IndexParams &base, double targetRecall,
                             std::size_t maxQueries, const std::function<bool(int, int)> &progress)
{
    std::vector<DeltaOptions> deltas;
    DeltaOptions largest = base.delta;
    largest.estimator = DeltaEstimator::LargestSpread;
    deltas.push_back(largest);
    for (double q : {0.9, 0.75, 0.5}) {
        DeltaOptions quantile = base.delta;
        quantile.estimator = DeltaEstimator::Quantile;
        quantile.quantile = q;
        deltas.push_back(quantile);
    }
    const std::vector<double> epsilons = {2.0, 1.5, 1.25, 1.0, 0.9, 0.8, 0.7, 0.6, 0.5, 0.4, 0.3};
    EvaluationOptions options;
    options.sectionSixOnly = true;
    options.maxQueries = maxQueries;
    options.timeTreeSearch = false;

    RecallChoice choice;
    choice.params = base;
    choice.params.delta = largest;
    choice.params.epsilon = 1.0;
    bool found = false;
    const int total = int(deltas.size() * epsilons.size());
    int done = 0;
    for (const DeltaOptions &delta : deltas) {
        for (double epsilon : epsilons) {
            IndexParams p = base;
            p.delta = delta;
            p.epsilon = epsilon;
            const EvaluationRow row = evaluation.run(p, options);
            choice.tried.push_back({delta, epsilon, row.recall, row.pruningRate});
            if (row.recall >= targetRecall && (!found || row.pruningRate > choice.pruningRate)) {
                found = true;
                choice.params = p;
                choice.recall = row.recall;
                choice.pruningRate = row.pruningRate;
            }
            if (progress && !progress(++done, total))
                return choice;
        }
    }
    if (!found) { // no candidate reached the target: the one with the best recall
        for (const auto &c : choice.tried) {
            if (c.recall > choice.recall || (c.recall == choice.recall && c.pruningRate > choice.pruningRate)) {
                choice.params.delta = c.delta;
                choice.params.epsilon = c.epsilon;
                choice.recall = c.recall;
                choice.pruningRate = c.pruningRate;
            }
        }
    }
    return choice;
}

} // namespace motiondex
