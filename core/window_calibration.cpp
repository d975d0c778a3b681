// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "window_calibration.h"

#include "take_moments.h"

#include <algorithm>
#include <optional>
#include <stdexcept>

namespace motiondex {

namespace {

// First frames of at most `most` windows spread evenly over `frames` frames.
std::vector<Eigen::Index> windowStarts(Eigen::Index frames, int window, int most)
{
    std::vector<Eigen::Index> starts;
    if (window <= 0 || frames < window || most <= 0)
        return starts;
    const Eigen::Index span = frames - window; // the last window starts here
    const Eigen::Index count = std::min<Eigen::Index>(most, span + 1);
    for (Eigen::Index i = 0; i < count; ++i)
        starts.push_back(count == 1 ? 0 : i * span / (count - 1));
    return starts;
}

// The targeted score of one window, or nothing when the window does not move or
// the exclusions leave the target without a reference.
std::optional<double> windowScore(const MotionIndex &index, const Eigen::MatrixXd &window, const QueryOptions &options)
{
    PsiProfile profile;
    try {
        profile = index.describe(TakeMoments::of(window));
    } catch (const std::invalid_argument &) {
        return std::nullopt;
    }
    const VerdictEvidence evidence = index.evidence(profile, options);
    if (!evidence.found)
        return std::nullopt;
    return index.calibration().score(evidence);
}

} // namespace

WindowCalibration calibrateWindows(const MotionIndex &index, const std::string &target,
                                   const std::vector<CalibrationTake> &takes, int window, int windowsPerTake)
{
    WindowCalibration calibration;
    calibration.window = window;
    std::vector<double> wrong, right;
    for (const CalibrationTake &take : takes) {
        const auto slot = index.slotOf(take.id);
        if (!slot || take.frames.cols() != index.attributes())
            continue;
        QueryOptions options;
        options.topK = 1;
        options.withTrace = false;
        options.targetLabel = target;
        options.excludeId = take.id;
        QueryOptions withGroup = options;
        withGroup.excludeGroup = index.groupOf(*slot);
        QueryOptions unknown = withGroup;
        unknown.excludeLabels.push_back(index.labelIdOf(*slot));
        // The take's group (its session) goes with it, unless that leaves the target no reference.
        auto leftOut = [&](const Eigen::MatrixXd &frames, const QueryOptions &o) {
            auto score = o.excludeGroup >= 0 ? windowScore(index, frames, o) : std::nullopt;
            if (!score) {
                QueryOptions takeOnly = o;
                takeOnly.excludeGroup = -1;
                score = windowScore(index, frames, takeOnly);
            }
            return score;
        };
        const bool reference = take.label == target;
        bool gaveSamples = false;
        for (const Eigen::Index start : windowStarts(take.frames.rows(), window, windowsPerTake)) {
            const Eigen::MatrixXd frames = take.frames.middleRows(start, window);
            if (reference) {
                if (const auto score = leftOut(frames, withGroup))
                    right.push_back(*score);
                continue;
            }
            for (const QueryOptions *o : {&withGroup, &unknown}) {
                if (const auto score = leftOut(frames, *o)) {
                    wrong.push_back(*score);
                    gaveSamples = true;
                }
            }
        }
        calibration.otherTakes += gaveSamples ? 1 : 0;
    }
    calibration.thresholds = index.calibration().thresholdsOf(target, std::move(wrong));
    if (calibration.isCalibrated()) {
        calibration.referenceWindows = right.size();
        calibration.referenceWindowsAccepted = std::size_t(
            std::count_if(right.begin(), right.end(), [&](double s) { return s >= calibration.thresholds.match; }));
    }
    return calibration;
}

} // namespace motiondex
