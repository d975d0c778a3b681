// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include <Eigen/Core>

#include <map>
#include <string>
#include <vector>

namespace motiondex {

enum class DeltaEstimator {
    LargestSpread, // the paper: δᵢ = the largest difference of component i among takes of one label
    Quantile       // robust: the q-quantile over labels of each label's spread
};

struct DeltaOptions
{
    DeltaEstimator estimator = DeltaEstimator::LargestSpread;
    double quantile = 0.9;           // for Quantile, in [0,1]
    std::map<int, double> overrides; // level (0-based) -> δ set by hand
};

struct DeltaEstimate
{
    std::vector<double> delta; // one per level
    int labelsWithSpread = 0;  // labels with at least two takes
};

// features: one vector (≥ levels components) per take; labels: one per take.
// A level with no labelled spread (no label has two takes) gets δ = 0, which
// the partition turns into the finest allowed intervals.
DeltaEstimate estimateDelta(const std::vector<Eigen::VectorXd> &features, const std::vector<std::string> &labels,
                            int levels, const DeltaOptions &options);
// The same over a (≥ levels)×N matrix, one column per take, and label ids ≥ 0.
DeltaEstimate estimateDelta(const Eigen::MatrixXd &features, const std::vector<int> &labelIds, int levels,
                            const DeltaOptions &options);

bool operator==(const DeltaOptions &a, const DeltaOptions &b);

} // namespace motiondex
