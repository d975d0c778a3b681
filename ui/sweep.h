#pragma once

#include "motion_index.h"

#include <QPromise>

#include <vector>

namespace motiondex {

struct SweepPoint
{
    double x = 0.0;
    double pruningRate = 0.0; // share of the library the tree discards
    double recall = 0.0;      // share of a query's same-label takes that survive
};

struct SweepResult
{
    std::vector<SweepPoint> byEpsilon;   // Figure 7
    std::vector<SweepPoint> byLevels;    // Figure 6
    std::vector<double> firstShare;      // Figure 2: σ₁/Σσ per take
    std::vector<std::vector<double>> components; // Figure 4: first components of every feature vector
    bool cancelled = false;
};

// Rebuilds the index for each ε and each level count over the same inputs and
// queries a sample of the library's own takes. Long: runs on a pool thread,
// reports progress through the promise and stops when it is cancelled.
void runSweep(QPromise<SweepResult> &promise, std::shared_ptr<const std::vector<MotionIndex::Input>> inputs,
              IndexParams base);

SweepPoint measure(const MotionIndex &index, const std::vector<MotionIndex::Input> &inputs, double x, std::size_t maxQueries);

} // namespace motiondex
