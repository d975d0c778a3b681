// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "segmentation_study.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

namespace motiondex {

Eigen::VectorXd withinTakeWeights(const std::vector<Take> &takes)
{
    if (takes.empty())
        throw std::invalid_argument("no takes to measure the channels' spread on");
    const Eigen::Index channels = takes.front().frames.cols();
    Eigen::VectorXd squares = Eigen::VectorXd::Zero(channels);
    double frames = 0;
    for (const Take &take : takes) {
        if (take.frames.cols() != channels)
            throw std::invalid_argument("the takes do not share one channel layout");
        const Eigen::RowVectorXd mean = take.frames.colwise().mean();
        squares += (take.frames.rowwise() - mean).array().square().colwise().sum().transpose().matrix();
        frames += double(take.frames.rows());
    }
    const Eigen::VectorXd spread = (squares / std::max(1.0, frames)).cwiseSqrt();
    return spread.unaryExpr([](double s) { return s > 0 ? 1.0 / s : 0.0; });
}

JoinedStream joinWithPauses(const std::vector<Take> &takes, double rate, double gapSeconds, unsigned seed)
{
    if (takes.empty())
        throw std::invalid_argument("no takes to join");
    const Eigen::Index channels = takes.front().frames.cols();
    // Sensor noise as in the takes' stillest moments: Auslan's takes are cut to
    // the sign and begin already moving, so there is no rest to measure; the
    // 10th percentile of each channel's frame-to-frame change stands for the
    // sensor's floor (for a difference of two noisy samples the median |Δ| is
    // ≈ 0.95σ; the 10th percentile is ≈ 0.18σ, so σ ≈ that value / 0.18).
    Eigen::VectorXd noise(channels);
    for (Eigen::Index c = 0; c < channels; ++c) {
        std::vector<double> changes;
        for (const Take &take : takes)
            for (Eigen::Index r = 1; r < take.frames.rows(); ++r)
                changes.push_back(std::abs(take.frames(r, c) - take.frames(r - 1, c)));
        if (changes.empty()) {
            noise[c] = 0.0;
            continue;
        }
        const auto tenth = changes.begin() + std::ptrdiff_t(changes.size() / 10);
        std::nth_element(changes.begin(), tenth, changes.end());
        noise[c] = *tenth / 0.18;
    }
    const Eigen::Index gap = std::max<Eigen::Index>(1, Eigen::Index(std::lround(gapSeconds * rate)));
    Eigen::Index total = gap;
    for (const Take &take : takes)
        total += take.frames.rows() + gap;
    JoinedStream stream;
    stream.frames.resize(total, channels);
    std::mt19937 random(seed);
    std::normal_distribution<double> normal;
    Eigen::Index at = 0;
    const auto pause = [&](const Eigen::RowVectorXd &from, const Eigen::RowVectorXd &to) {
        for (Eigen::Index i = 0; i < gap; ++i, ++at) {
            const double w = 0.5 - 0.5 * std::cos(std::numbers::pi * double(i + 1) / double(gap + 1));
            for (Eigen::Index c = 0; c < channels; ++c)
                stream.frames(at, c) = (1 - w) * from[c] + w * to[c] + noise[c] * normal(random);
        }
    };
    Eigen::RowVectorXd last = takes.front().frames.row(0);
    for (const Take &take : takes) {
        if (take.frames.cols() != channels || take.frames.rows() == 0)
            throw std::invalid_argument("the takes do not share one channel layout");
        pause(last, take.frames.row(0));
        stream.attempts.emplace_back(at, at + take.frames.rows() - 1);
        stream.frames.middleRows(at, take.frames.rows()) = take.frames;
        at += take.frames.rows();
        last = take.frames.row(take.frames.rows() - 1);
    }
    pause(last, last);
    return stream;
}

std::vector<std::pair<long long, long long>> segmentStream(const Eigen::MatrixXd &frames, double rate,
                                                           const Eigen::VectorXd &weights,
                                                           const SegmenterOptions &options)
{
    MotionSegmenter segmenter(int(frames.cols()), rate, weights, options);
    std::vector<std::pair<long long, long long>> segments;
    std::vector<double> row(std::size_t(frames.cols()));
    for (Eigen::Index r = 0; r < frames.rows(); ++r) {
        for (Eigen::Index c = 0; c < frames.cols(); ++c)
            row[std::size_t(c)] = frames(r, c);
        if (const auto attempt = segmenter.push(row.data()))
            segments.emplace_back(segmenter.lastStart(), segmenter.lastStart() + attempt->rows() - 1);
    }
    return segments;
}

SegmentationScore scoreSegments(const std::vector<std::pair<long long, long long>> &attempts,
                                const std::vector<std::pair<long long, long long>> &segments)
{
    SegmentationScore score;
    score.attempts = int(attempts.size());
    score.found = int(segments.size());
    std::vector<bool> used(segments.size(), false);
    double iouSum = 0.0;
    for (const auto &[first, last] : attempts) {
        double best = 0.0;
        std::size_t bestAt = 0;
        for (std::size_t s = 0; s < segments.size(); ++s) {
            const long long overlap = std::min(last, segments[s].second) - std::max(first, segments[s].first) + 1;
            if (overlap <= 0 || used[s])
                continue;
            const long long joined = std::max(last, segments[s].second) - std::min(first, segments[s].first) + 1;
            const double iou = double(overlap) / double(joined);
            if (iou > best) {
                best = iou;
                bestAt = s;
            }
        }
        if (best >= 0.5) {
            used[bestAt] = true;
            ++score.matched;
            iouSum += best;
        }
    }
    score.spurious = int(std::count(used.begin(), used.end(), false));
    score.meanIoU = score.matched ? iouSum / score.matched : 0.0;
    return score;
}

} // namespace motiondex
