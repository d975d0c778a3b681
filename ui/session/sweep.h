// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include "library_worker.h"
#include "recall_tuning.h"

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
    std::vector<SweepPoint> byEpsilon;           // Figure 7
    std::vector<SweepPoint> byLevels;            // Figure 6
    std::vector<double> firstShare;              // Figure 2: σ₁/Σσ per take
    std::vector<std::vector<double>> components; // Figure 4: first components of every feature vector
    IndexParams params;                          // the setting swept around (marked on the charts)
    bool cancelled = false;
};

// The paper's Figures 6 and 7 for a library: the core evaluation (section 6,
// each query take and its group left out) rebuilt for each ε and each level
// count, on a sample of the takes so that a large library stays interactive.
// Long: runs on a pool thread, reports progress and stops when cancelled.
void runSweep(QPromise<SweepResult> &promise, std::shared_ptr<const LibrarySnapshot> library, IndexParams base);

// δ and ε for a target recall (core/recall_tuning.h) over the library's takes.
void runRecallTuning(QPromise<RecallChoice> &promise, std::shared_ptr<const LibrarySnapshot> library, IndexParams base,
                     double targetRecall);

} // namespace motiondex

Q_DECLARE_METATYPE(motiondex::SweepResult)
Q_DECLARE_METATYPE(motiondex::RecallChoice)
