// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "channel_difference.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace motiondex {

namespace {

// `frames` stretched to `count` rows, linear between neighbouring frames.
Eigen::MatrixXd alignTo(const Eigen::MatrixXd &frames, int count)
{
    const Eigen::Index last = frames.rows() - 1;
    Eigen::MatrixXd aligned(count, frames.cols());
    for (int r = 0; r < count; ++r) {
        const double at = double(r) * double(last) / double(count - 1);
        const Eigen::Index below = std::min<Eigen::Index>(Eigen::Index(at), last - 1);
        const double w = at - double(below);
        aligned.row(r) = (1.0 - w) * frames.row(below) + w * frames.row(below + 1);
    }
    return aligned;
}

// A tenth of the median channel's spread (1 when every spread is 0): a channel
// the references hold still would otherwise turn rounding noise into "many
// deviations".
double spreadFloor(const Eigen::VectorXd &spread)
{
    std::vector<double> sorted(spread.data(), spread.data() + spread.size());
    std::nth_element(sorted.begin(), sorted.begin() + std::ptrdiff_t(sorted.size() / 2), sorted.end());
    const double median = sorted[sorted.size() / 2];
    return median > 0.0 ? 0.1 * median : 1.0;
}

void checkComparable(const Eigen::MatrixXd &take, const std::vector<Eigen::MatrixXd> &references)
{
    if (references.empty())
        throw std::invalid_argument("there is no reference to compare the attempt with");
    auto check = [&](const Eigen::MatrixXd &frames, const char *what) {
        if (frames.cols() != take.cols())
            throw std::invalid_argument(std::string(what) + " has " + std::to_string(frames.cols())
                                        + " channels; the attempt has " + std::to_string(take.cols()));
        if (frames.rows() < 2)
            throw std::invalid_argument(std::string(what) + " has fewer than two frames");
    };
    check(take, "the attempt");
    for (const Eigen::MatrixXd &r : references)
        check(r, "a reference");
}

std::vector<ChannelDifference> rows(const Eigen::VectorXd &difference, const Eigen::VectorXd &spread)
{
    const double floor = spreadFloor(spread);
    std::vector<ChannelDifference> result(static_cast<std::size_t>(difference.size()));
    for (Eigen::Index c = 0; c < difference.size(); ++c)
        result[std::size_t(c)] = {c, difference(c), spread(c), difference(c) / std::max(spread(c), floor),
                                  spread(c) < floor};
    return result;
}

} // namespace

std::vector<ChannelDifference> channelDifferences(const Eigen::MatrixXd &attempt,
                                                  const std::vector<Eigen::MatrixXd> &references,
                                                  const InputNormalisation &normalisation, int alignedFrames)
{
    checkComparable(attempt, references);
    if (alignedFrames < 2)
        throw std::invalid_argument("the aligned length must be at least two frames");
    const auto prepared = [&](const Eigen::MatrixXd &frames) {
        return alignTo(normalisation.apply(frames), alignedFrames);
    };
    const Eigen::MatrixXd a = prepared(attempt);
    std::vector<Eigen::MatrixXd> refs;
    refs.reserve(references.size());
    Eigen::MatrixXd course = Eigen::MatrixXd::Zero(alignedFrames, attempt.cols());
    for (const Eigen::MatrixXd &r : references) {
        refs.push_back(prepared(r));
        course += refs.back();
    }
    course /= double(refs.size());

    const double n = double(alignedFrames);
    const Eigen::VectorXd difference = ((a - course).colwise().squaredNorm() / n).cwiseSqrt().transpose();
    Eigen::VectorXd spread = Eigen::VectorXd::Zero(attempt.cols());
    for (const Eigen::MatrixXd &r : refs)
        spread += (r - course).colwise().squaredNorm().transpose();
    spread = (spread / (n * double(refs.size()))).cwiseSqrt();

    std::vector<ChannelDifference> result = rows(difference, spread);
    std::stable_sort(result.begin(), result.end(), [](const ChannelDifference &x, const ChannelDifference &y) {
        return x.deviations > y.deviations;
    });
    return result;
}

std::vector<ChannelDifference> channelProfile(const Eigen::MatrixXd &take,
                                              const std::vector<Eigen::MatrixXd> &references)
{
    checkComparable(take, references);
    // Each take's channel means and standard deviations, one column per take.
    const auto moments = [](const Eigen::MatrixXd &frames) {
        const Eigen::RowVectorXd mean = frames.colwise().mean();
        const Eigen::RowVectorXd sd =
            ((frames.rowwise() - mean).colwise().squaredNorm() / double(frames.rows())).cwiseSqrt();
        return std::pair{Eigen::VectorXd(mean.transpose()), Eigen::VectorXd(sd.transpose())};
    };
    const auto [mean, sd] = moments(take);
    const Eigen::Index channels = take.cols();
    Eigen::MatrixXd refMeans(channels, Eigen::Index(references.size()));
    Eigen::MatrixXd refSds(channels, Eigen::Index(references.size()));
    for (std::size_t j = 0; j < references.size(); ++j) {
        const auto [m, s] = moments(references[j]);
        refMeans.col(Eigen::Index(j)) = m;
        refSds.col(Eigen::Index(j)) = s;
    }
    const Eigen::VectorXd usualMean = refMeans.rowwise().mean();
    const Eigen::VectorXd usualSd = refSds.rowwise().mean();
    const Eigen::VectorXd difference = ((mean - usualMean).array().square() + (sd - usualSd).array().square()).sqrt();
    const Eigen::VectorXd spread =
        (((refMeans.colwise() - usualMean).array().square() + (refSds.colwise() - usualSd).array().square())
             .rowwise()
             .mean())
            .sqrt();
    return rows(difference, spread);
}

} // namespace motiondex
