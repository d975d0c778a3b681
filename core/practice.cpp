// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "practice.h"

#include "take_moments.h"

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

} // namespace

std::vector<ChannelDifference> channelDifferences(const Eigen::MatrixXd &attempt,
                                                  const std::vector<Eigen::MatrixXd> &references,
                                                  const InputNormalisation &normalisation, int alignedFrames)
{
    if (references.empty())
        throw std::invalid_argument("there is no reference to compare the attempt with");
    if (alignedFrames < 2)
        throw std::invalid_argument("the aligned length must be at least two frames");
    const Eigen::Index channels = attempt.cols();
    auto prepared = [&](const Eigen::MatrixXd &frames, const char *what) {
        if (frames.cols() != channels)
            throw std::invalid_argument(std::string(what) + " has " + std::to_string(frames.cols())
                                        + " channels; the attempt has " + std::to_string(channels));
        if (frames.rows() < 2)
            throw std::invalid_argument(std::string(what) + " has fewer than two frames");
        return alignTo(normalisation.apply(frames), alignedFrames);
    };
    const Eigen::MatrixXd a = prepared(attempt, "the attempt");
    std::vector<Eigen::MatrixXd> refs;
    refs.reserve(references.size());
    Eigen::MatrixXd course = Eigen::MatrixXd::Zero(alignedFrames, channels);
    for (const Eigen::MatrixXd &r : references) {
        refs.push_back(prepared(r, "a reference"));
        course += refs.back();
    }
    course /= double(refs.size());

    const double n = double(alignedFrames);
    const Eigen::VectorXd difference = ((a - course).colwise().squaredNorm() / n).cwiseSqrt().transpose();
    Eigen::VectorXd spread = Eigen::VectorXd::Zero(channels);
    for (const Eigen::MatrixXd &r : refs)
        spread += (r - course).colwise().squaredNorm().transpose();
    spread = (spread / (n * double(refs.size()))).cwiseSqrt();

    // A floor under the spread: a channel the references hold still would
    // otherwise turn rounding noise in the attempt into "many deviations".
    std::vector<double> sorted(spread.data(), spread.data() + spread.size());
    std::nth_element(sorted.begin(), sorted.begin() + std::ptrdiff_t(sorted.size() / 2), sorted.end());
    const double median = sorted[sorted.size() / 2];
    const double spreadFloor = median > 0.0 ? 0.1 * median : 1.0;

    std::vector<ChannelDifference> result(static_cast<std::size_t>(channels));
    for (Eigen::Index c = 0; c < channels; ++c)
        result[std::size_t(c)] = {c, difference(c), spread(c), difference(c) / std::max(spread(c), spreadFloor)};
    std::stable_sort(result.begin(), result.end(), [](const ChannelDifference &x, const ChannelDifference &y) {
        return x.deviations > y.deviations;
    });
    return result;
}

const char *practiceOutcomeName(PracticeOutcome outcome)
{
    switch (outcome) {
    case PracticeOutcome::Match: return "match";
    case PracticeOutcome::Wrong: return "wrong";
    case PracticeOutcome::NoMatch: return "no-match";
    }
    return "no-match";
}

PracticeGrade gradeAttempt(const MotionIndex &index, const TakeMoments &attempt, const std::string &target, int nearest)
{
    const PsiProfile profile = index.describe(attempt);
    QueryOptions options;
    options.topK = std::max(1, nearest);
    options.withTrace = false;
    const QueryResult untargeted = index.query(profile, options);
    options.topK = 1;
    options.targetLabel = target;
    const QueryResult targeted = index.query(profile, options);

    PracticeGrade grade;
    grade.target = target;
    grade.best = untargeted.verdict;
    grade.targeted = targeted.verdict;
    grade.nearest = untargeted.matches;
    if (grade.targeted.kind == VerdictKind::Match) {
        grade.outcome = PracticeOutcome::Match;
        grade.matchedLabel = target;
    } else if (grade.best.kind == VerdictKind::Match && grade.best.label != target) {
        grade.outcome = PracticeOutcome::Wrong;
        grade.matchedLabel = grade.best.label;
    }
    return grade;
}

} // namespace motiondex
