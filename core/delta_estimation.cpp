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

DeltaEstimate estimateDelta(const std::vector<Eigen::VectorXd> &features, const std::vector<std::string> &labels,
                            int levels, const DeltaOptions &options)
{
    if (features.size() != labels.size())
        throw std::invalid_argument("estimateDelta: one label per feature vector is needed");

    struct Range { Eigen::VectorXd low, high; int count = 0; };
    std::unordered_map<std::string, Range> ranges;
    for (std::size_t t = 0; t < features.size(); ++t) {
        const Eigen::VectorXd head = features[t].head(levels);
        Range &range = ranges[labels[t]];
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
        const auto &s = spreads[std::size_t(i)];
        if (s.empty())
            continue;
        estimate.delta[std::size_t(i)] = options.estimator == DeltaEstimator::LargestSpread
                                             ? *std::max_element(s.begin(), s.end())
                                             : quantileOf(s, options.quantile);
    }
    for (const auto &[level, value] : options.overrides) {
        if (level >= 0 && level < levels && std::isfinite(value) && value >= 0)
            estimate.delta[std::size_t(level)] = value;
    }
    return estimate;
}

} // namespace motiondex
