#include "sweep.h"

#include <unordered_map>

namespace motiondex {

SweepPoint measure(const MotionIndex &index, const std::vector<MotionIndex::Input> &inputs, double x, std::size_t maxQueries)
{
    SweepPoint point;
    point.x = x;
    std::unordered_map<std::string, int> perLabel;
    for (const auto &in : inputs)
        ++perLabel[in.label];
    const std::size_t step = std::max<std::size_t>(1, inputs.size() / std::max<std::size_t>(1, maxQueries));
    double pruned = 0.0, recall = 0.0;
    int queries = 0;
    for (std::size_t q = 0; q < inputs.size(); q += step) {
        const auto kept = index.candidateSlots(index.featureOf(inputs[q].signature));
        int relevant = 0;
        for (auto slot : kept)
            relevant += index.labelOf(slot) == inputs[q].label ? 1 : 0;
        pruned += 1.0 - double(kept.size()) / double(inputs.size());
        recall += double(relevant) / double(perLabel[inputs[q].label]);
        ++queries;
    }
    if (queries > 0) {
        point.pruningRate = pruned / queries;
        point.recall = recall / queries;
    }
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
