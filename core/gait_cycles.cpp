// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "gait_cycles.h"

#include <algorithm>
#include <cmath>
#include <deque>

namespace motiondex {

namespace {

// The stride is estimated on at most a minute of the recording, averaged down
// to at most 100 frames a second, and on at most 96 of its channels: a walk
// repeats within a minute, a stride is found to a hundredth of a second, and
// a 13,000-frame recording, or a 10 kHz one of 900 channels, costs at most a
// few hundred million products.
constexpr double kEstimationRate = 100.0;
constexpr Eigen::Index kEstimationFrames = 6000;
constexpr Eigen::Index kEstimationChannels = 96;

// Pearson correlation of a channel with itself `lag` frames later.
double autocorrelation(const Eigen::VectorXd &x, Eigen::Index lag)
{
    const Eigen::Index n = x.size() - lag;
    const auto a = x.head(n), b = x.segment(lag, n);
    const double aa = a.squaredNorm() - n * std::pow(a.mean(), 2);
    const double bb = b.squaredNorm() - n * std::pow(b.mean(), 2);
    if (aa <= 0.0 || bb <= 0.0)
        return 0.0;
    return (a.dot(b) - n * a.mean() * b.mean()) / std::sqrt(aa * bb);
}

// The channel smoothed over `width` frames (a centred moving average).
Eigen::VectorXd smoothed(const Eigen::VectorXd &x, Eigen::Index width)
{
    const Eigen::Index n = x.size(), half = width / 2;
    Eigen::VectorXd prefix(n + 1);
    prefix(0) = 0.0;
    for (Eigen::Index i = 0; i < n; ++i)
        prefix(i + 1) = prefix(i) + x(i);
    Eigen::VectorXd out(n);
    for (Eigen::Index i = 0; i < n; ++i) {
        const Eigen::Index a = std::max<Eigen::Index>(0, i - half), b = std::min(n, i + half + 1);
        out(i) = (prefix(b) - prefix(a)) / double(b - a);
    }
    return out;
}

// Frames that are the largest within `reach` frames either side and above `floor`.
std::vector<Eigen::Index> peaks(const Eigen::VectorXd &x, Eigen::Index reach, double floor)
{
    std::vector<Eigen::Index> found;
    std::deque<Eigen::Index> window; // indices of a decreasing run: the sliding maximum
    const Eigen::Index n = x.size();
    for (Eigen::Index right = 0; right < n + reach; ++right) {
        if (right < n) {
            while (!window.empty() && x(window.back()) <= x(right))
                window.pop_back();
            window.push_back(right);
        }
        const Eigen::Index centre = right - reach;
        if (centre < 0)
            continue;
        while (window.front() < centre - reach)
            window.pop_front();
        // The (last) maximum of [centre - reach, centre + reach] is this frame,
        // and not the first or last frame: a recording that begins falling or
        // ends rising has its peak outside it.
        const bool interior = centre > 0 && centre + 1 < n;
        if (window.front() == centre && interior && x(centre) > floor
            && (found.empty() || centre - found.back() > reach))
            found.push_back(centre);
    }
    return found;
}

} // namespace

GaitCycles findGaitCycles(const Eigen::MatrixXd &frames, double rate, const GaitCycleOptions &options)
{
    GaitCycles result;
    if (!(rate > 0.0))
        rate = 100.0;
    const Eigen::Index n = frames.rows();
    const auto factor = std::max<Eigen::Index>(1, Eigen::Index(std::ceil(rate / kEstimationRate)));
    const double estimationRate = rate / double(factor);
    const auto shortest = std::max<Eigen::Index>(
        2, Eigen::Index(std::lround(options.shortestStrideSeconds * estimationRate)));
    const Eigen::Index span = std::min(n / factor, kEstimationFrames);
    const Eigen::Index longest = std::min(Eigen::Index(std::lround(options.longestStrideSeconds * estimationRate)),
                                          span / 2);
    if (longest < shortest) {
        result.failure = "too short to find a stride: " + std::to_string(n) + " frames, at least "
                         + std::to_string(2 * shortest * factor) + " needed";
        return result;
    }
    // Each moving channel (up to kEstimationChannels, evenly spread), averaged
    // over `factor` frames and centred, over the estimation span.
    std::vector<Eigen::Index> moving;
    for (Eigen::Index c = 0; c < frames.cols(); ++c) {
        const auto column = frames.col(c).head(span * factor);
        if (column.allFinite()
            && column.maxCoeff() - column.minCoeff() > 1e-12 * std::max(1.0, column.cwiseAbs().maxCoeff()))
            moving.push_back(c);
    }
    std::vector<Eigen::VectorXd> channels;
    std::vector<Eigen::Index> columns;
    const std::size_t kept = std::min<std::size_t>(moving.size(), kEstimationChannels);
    for (std::size_t i = 0; i < kept; ++i) {
        const Eigen::Index c = moving[i * moving.size() / kept];
        Eigen::VectorXd x = frames.col(c).head(span * factor).reshaped(factor, span).colwise().mean().transpose();
        x.array() -= x.mean();
        channels.push_back(std::move(x));
        columns.push_back(c);
    }
    if (channels.empty()) {
        result.failure = "no channel moves";
        return result;
    }
    // From lag 1: a stride is a peak of the autocorrelation after a dip (half a
    // stride, when the other foot swings), where a drift only decays.
    std::vector<double> mean(std::size_t(longest + 1), 0.0);
    for (Eigen::Index lag = 1; lag <= longest; ++lag) {
        for (const Eigen::VectorXd &x : channels)
            mean[std::size_t(lag)] += autocorrelation(x, lag);
        mean[std::size_t(lag)] /= double(channels.size());
    }
    auto at = [&](Eigen::Index lag) { return mean[std::size_t(lag)]; };
    auto isPeak = [&](Eigen::Index lag) { return at(lag) >= at(lag - 1) && at(lag) >= at(lag + 1); };
    double best = -1.0;
    for (Eigen::Index lag = shortest; lag < longest; ++lag)
        if (isPeak(lag))
            best = std::max(best, at(lag));
    // The stride is the shortest lag that repeats almost as well as the best
    // one: its multiples repeat nearly as well, and a noisy one may come first.
    Eigen::Index stride = 0;
    for (Eigen::Index lag = shortest; lag < longest && !stride; ++lag)
        if (isPeak(lag) && at(lag) >= 0.9 * best)
            stride = lag;
    const double dip = stride ? *std::min_element(mean.begin() + 1, mean.begin() + stride) : 0.0;
    result.stride = int(stride * factor);
    result.periodicity = stride ? at(stride) : 0.0;
    if (!stride || result.periodicity < options.minimumPeriodicity || result.periodicity - dip < options.minimumRise) {
        auto twoDigits = [](double v) { return std::to_string(std::lround(100.0 * v) / 100.0).substr(0, 4); };
        result.failure = stride ? "does not repeat like a walk: the best stride (" + std::to_string(result.stride)
                                      + " frames) correlates " + twoDigits(result.periodicity) + " with itself, rising "
                                      + twoDigits(result.periodicity - dip) + " from half a stride; at least "
                                      + twoDigits(options.minimumPeriodicity) + " and " + twoDigits(options.minimumRise)
                                      + " needed"
                                : "does not repeat like a walk: nothing recurs between "
                                      + std::to_string(shortest * factor) + " and " + std::to_string(longest * factor)
                                      + " frames";
        return result;
    }
    std::size_t event = 0;
    double eventCorrelation = -2.0;
    for (std::size_t i = 0; i < channels.size(); ++i) {
        const double r = autocorrelation(channels[i], stride);
        if (r > eventCorrelation) {
            eventCorrelation = r;
            event = i;
        }
    }
    result.eventChannel = int(columns[event]);
    // The event channel over the whole recording at its own rate, turned so
    // that its sharper extremes (the tail its skew points to) are the peaks.
    Eigen::VectorXd x = frames.col(columns[event]);
    if (!x.allFinite()) {
        result.failure = "channel " + std::to_string(columns[event] + 1) + " is not finite after the first minute";
        return result;
    }
    x.array() -= x.mean();
    if ((x.array().cube()).sum() < 0.0)
        x = -x;
    // A stride's peak stands above half the channel's spread; standing still's
    // noise, a stride apart by chance, does not.
    const Eigen::Index full = result.stride;
    const double floor = 0.5 * std::sqrt(x.squaredNorm() / double(x.size()));
    const std::vector<Eigen::Index> events = peaks(smoothed(x, std::max<Eigen::Index>(1, full / 10)), full / 2, floor);
    for (std::size_t i = 1; i < events.size(); ++i) {
        const Eigen::Index length = events[i] - events[i - 1];
        if (length >= options.shortestCycle * double(full) && length <= options.longestCycle * double(full))
            result.cycles.push_back({events[i - 1], length});
    }
    if (result.cycles.empty())
        result.failure = "no two stride events a stride apart";
    return result;
}

} // namespace motiondex
