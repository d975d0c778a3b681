// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "delta_estimation.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <unordered_map>

namespace motiondex {

static double quantileOf(std::vector<double> values, double q)
{
    // Linear interpolation between order statistics (type 7, as R and NumPy default).
    std::sort(values.begin(), values.end());
    const double position = std::clamp(q, 0.0, 1.0) * double(values.size() - 1);
    const auto below = std::size_t(std::floor(position));
    const auto above = std::min(below + 1, values.size() - 1);
    return values[below] + (position - double(below)) * (values[above] - values[below]);
}

bool operator==(const DeltaOptions &a, const DeltaOptions &b)
{
    return a.estimator == b.estimator && a.quantile == b.quantile && a.overrides == b.overrides;
}

DeltaEstimate estimateDelta(const std::vector<Eigen::VectorXd> &features, const std::vector<std::string> &labels,
                            int levels, const DeltaOptions &options)
{
    if (features.size() != labels.size())
        throw std::invalid_argument("estimateDelta: one label per feature vector is needed");
    Eigen::MatrixXd matrix(levels, Eigen::Index(features.size()));
    std::unordered_map<std::string, int> ids;
    std::vector<int> labelIds;
    for (std::size_t t = 0; t < features.size(); ++t) {
        if (features[t].size() < levels)
            throw std::invalid_argument("estimateDelta: a feature vector is shorter than the levels");
        matrix.col(Eigen::Index(t)) = features[t].head(levels);
        labelIds.push_back(ids.try_emplace(labels[t], int(ids.size())).first->second);
    }
    return estimateDelta(matrix, labelIds, levels, options);
}

DeltaEstimate estimateDelta(const Eigen::MatrixXd &features, const std::vector<int> &labelIds, int levels,
                            const DeltaOptions &options)
{
    if (std::size_t(features.cols()) != labelIds.size())
        throw std::invalid_argument("estimateDelta: one label per feature vector is needed");
    if (features.rows() < levels)
        throw std::invalid_argument("estimateDelta: the feature vectors are shorter than the levels");

    struct Range
    {
        Eigen::VectorXd low, high;
        int count = 0;
    };
    std::unordered_map<int, Range> ranges;
    for (Eigen::Index t = 0; t < features.cols(); ++t) {
        const auto head = features.col(t).head(levels);
        Range &range = ranges[labelIds[std::size_t(t)]];
        if (range.count++ == 0) {
            range.low = range.high = head;
        } else {
            range.low = range.low.cwiseMin(head);
            range.high = range.high.cwiseMax(head);
        }
    }

    DeltaEstimate estimate;
    estimate.delta.assign(std::size_t(levels), 0.0);
    std::vector<std::vector<double>> spreads(static_cast<std::size_t>(levels));
    for (const auto &[label, range] : ranges) {
        if (range.count < 2)
            continue;
        ++estimate.labelsWithSpread;
        for (int i = 0; i < levels; ++i)
            spreads[std::size_t(i)].push_back(range.high(i) - range.low(i));
    }
    for (int i = 0; i < levels; ++i) {
        auto &s = spreads[std::size_t(i)];
        if (s.empty())
            continue;
        // Sorted so that the quantile and the maximum do not depend on the hash map's order.
        std::sort(s.begin(), s.end());
        estimate.delta[std::size_t(i)] = options.estimator == DeltaEstimator::LargestSpread
                                             ? s.back()
                                             : quantileOf(s, options.quantile);
    }
    for (const auto &[level, value] : options.overrides) {
        if (level >= 0 && level < levels && std::isfinite(value) && value >= 0)
            estimate.delta[std::size_t(level)] = value;
    }
    return estimate;
}

} // namespace motiondex
