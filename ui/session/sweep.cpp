// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "sweep.h"

#include "library_derivation.h"

#include <algorithm>

namespace motiondex {

namespace {

constexpr std::size_t kSweepQueries = 150;

Evaluation evaluationOf(const LibrarySnapshot &library)
{
    std::vector<TakeMoments> moments;
    moments.reserve(library.moments.size());
    for (const auto &m : library.moments)
        moments.push_back(*m);
    // The paper's counts: each query take left out by itself (its calibration
    // group, a session, would leave half a small library out of the charts).
    return Evaluation(std::move(moments), library.labels);
}

SweepPoint pointOf(const EvaluationRow &row, double x)
{
    return {x, row.pruningRate, row.recall};
}

} // namespace

void runSweep(QPromise<SweepResult> &promise, std::shared_ptr<const LibrarySnapshot> library, IndexParams base)
{
    SweepResult result;
    result.params = base;
    if (!library || library->moments.size() < 2) {
        promise.addResult(result);
        return;
    }
    const Evaluation evaluation = evaluationOf(*library);
    EvaluationOptions options;
    options.sectionSixOnly = true;
    options.maxQueries = kSweepQueries;
    options.timeTreeSearch = false;
    const std::vector<double> epsilons = {0.1, 0.25, 0.5, 0.75, 1.0, 1.5, 2.0, 3.0};
    const int maxLevels = std::min<int>(12, int(library->moments.front()->channels()));
    const int steps = int(epsilons.size()) + maxLevels;
    promise.setProgressRange(0, steps);
    int done = 0;
    auto step = [&](IndexParams p, double x, std::vector<SweepPoint> &into) {
        try {
            into.push_back(pointOf(evaluation.run(p, options), x));
        } catch (const std::exception &) {
            // A setting the library cannot be indexed with is left out of the chart.
        }
        promise.setProgressValue(++done);
    };
    for (double eps : epsilons) {
        if (promise.isCanceled()) {
            result.cancelled = true;
            break;
        }
        IndexParams p = base;
        p.epsilon = eps;
        step(p, eps, result.byEpsilon);
    }
    for (int levels = 1; levels <= maxLevels && !result.cancelled; ++levels) {
        if (promise.isCanceled()) {
            result.cancelled = true;
            break;
        }
        IndexParams p = base;
        p.levels = levels;
        step(p, levels, result.byLevels);
    }
    // Figures 2 and 4 from the library's own index, built once.
    if (!result.cancelled) {
        try {
            DerivationInput input;
            input.count = library->moments.size();
            input.moments = [&](std::size_t i) { return *library->moments[i]; };
            input.id = [](std::size_t i) { return std::int64_t(i); };
            input.label = [&](std::size_t i) { return library->labels[i]; };
            IndexParams p = base;
            p.levels = std::min(4, maxLevels);
            const MotionIndex index = deriveIndex(input, p, 1).index;
            result.components.assign(std::size_t(p.levels), {});
            for (std::size_t s = 0; s < index.slotCount(); ++s) {
                const Eigen::VectorXd f = index.featureOfSlot(MotionIndex::Slot(s));
                for (int c = 0; c < p.levels && c < f.size(); ++c)
                    result.components[std::size_t(c)].push_back(f(c));
            }
            for (const auto &m : library->moments) {
                try {
                    result.firstShare.push_back(index.normalisation().signature(*m).firstSingularValueShare());
                } catch (const std::invalid_argument &) {
                    // a still take has no first direction to share
                }
            }
        } catch (const std::exception &) {
        }
    }
    promise.addResult(result);
}

void runRecallTuning(QPromise<RecallChoice> &promise, std::shared_ptr<const LibrarySnapshot> library, IndexParams base,
                     double targetRecall)
{
    if (!library || library->moments.size() < 2) {
        RecallChoice none;
        none.params = base;
        promise.addResult(none);
        return;
    }
    const Evaluation evaluation = evaluationOf(*library);
    promise.setProgressRange(0, 44);
    promise.addResult(chooseForRecall(evaluation, base, targetRecall, 300, [&](int done, int total) {
        promise.setProgressRange(0, total);
        promise.setProgressValue(done);
        return !promise.isCanceled();
    }));
}

} // namespace motiondex
