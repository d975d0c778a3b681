#include "sweep.h"

#include <unordered_map>

namespace motiondex {

// The paper's definitions, as core/evaluation.h computes them: the query (a
// library take) is excluded from every count, pruning is over the takes of
// other labels, recall over the other takes of its label. Only a sample of
// queries is taken so that a sweep over a large library stays interactive.
SweepPoint measure(const MotionIndex &index, const std::vector<MotionIndex::Input> &inputs, double x, std::size_t maxQueries)
{
    SweepPoint point;
    point.x = x;
    std::unordered_map<std::string, std::size_t> perLabel;
    for (const auto &in : inputs)
        ++perLabel[in.label];
    const std::size_t step = std::max<std::size_t>(1, inputs.size() / std::max<std::size_t>(1, maxQueries));
    double pruned = 0.0, recall = 0.0;
    int prunedQueries = 0, recallQueries = 0;
    for (std::size_t q = 0; q < inputs.size(); q += step) {
        std::size_t relevantKept = 0, irrelevantKept = 0;
        for (auto slot : index.candidateSlots(index.featureOf(inputs[q].signature))) {
            if (index.idOf(slot) == inputs[q].id)
                continue;
            (index.labelOf(slot) == inputs[q].label ? relevantKept : irrelevantKept)++;
        }
        const std::size_t relevant = perLabel[inputs[q].label] - 1;
        const std::size_t irrelevant = inputs.size() - perLabel[inputs[q].label];
        if (irrelevant > 0) {
            pruned += double(irrelevant - irrelevantKept) / double(irrelevant);
            ++prunedQueries;
        }
        if (relevant > 0) {
            recall += double(relevantKept) / double(relevant);
            ++recallQueries;
        }
    }
    point.pruningRate = prunedQueries ? pruned / prunedQueries : 0.0;
    point.recall = recallQueries ? recall / recallQueries : 1.0;
    return point;
}

void runSweep(QPromise<SweepResult> &promise, std::shared_ptr<const std::vector<MotionIndex::Input>> inputs, IndexParams base)
{
    SweepResult result;
    if (!inputs || inputs->size() < 2) {
        promise.addResult(result);
        return;
    }
    const std::vector<double> epsilons = {0.1, 0.25, 0.5, 0.75, 1.0, 1.5, 2.0, 3.0};
    const int maxLevels = std::min<int>(12, int(inputs->front().signature.attributes()));
    const int steps = int(epsilons.size()) + maxLevels;
    promise.setProgressRange(0, steps);
    const std::size_t maxQueries = 150;
    int done = 0;
    for (double eps : epsilons) {
        if (promise.isCanceled()) {
            result.cancelled = true;
            promise.addResult(result);
            return;
        }
        IndexParams p = base;
        p.epsilon = eps;
        try {
            result.byEpsilon.push_back(measure(MotionIndex::build(*inputs, p), *inputs, eps, maxQueries));
        } catch (const std::exception &) {
        }
        promise.setProgressValue(++done);
    }
    for (int levels = 1; levels <= maxLevels; ++levels) {
        if (promise.isCanceled()) {
            result.cancelled = true;
            promise.addResult(result);
            return;
        }
        IndexParams p = base;
        p.levels = levels;
        try {
            const MotionIndex index = MotionIndex::build(*inputs, p);
            result.byLevels.push_back(measure(index, *inputs, levels, maxQueries));
            if (levels == std::min(4, maxLevels)) {
                result.components.assign(levels, {});
                for (std::size_t s = 0; s < index.slotCount(); ++s)
                    for (int c = 0; c < levels; ++c)
                        result.components[c].push_back(index.featureOfSlot(MotionIndex::Slot(s))(c));
            }
        } catch (const std::exception &) {
        }
        promise.setProgressValue(++done);
    }
    for (const auto &in : *inputs)
        result.firstShare.push_back(in.signature.firstSingularValueShare());
    promise.addResult(result);
}

} // namespace motiondex
