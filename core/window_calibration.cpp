// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "window_calibration.h"

#include "take_moments.h"

#include <algorithm>
#include <optional>
#include <stdexcept>

namespace motiondex {

namespace {

// At most `most` windows spread evenly over `frames` frames.
std::vector<FrameSpan> spreadWindows(Eigen::Index frames, int window, int most)
{
    std::vector<FrameSpan> spans;
    if (window <= 0 || frames < window || most <= 0)
        return spans;
    const Eigen::Index span = frames - window; // the last window starts here
    const Eigen::Index count = std::min<Eigen::Index>(most, span + 1);
    for (Eigen::Index i = 0; i < count; ++i)
        spans.push_back({count == 1 ? 0 : i * span / (count - 1), window});
    return spans;
}

// At most `most` of a take's gait cycles, spread evenly over them.
std::vector<FrameSpan> cycleSpans(const CalibrationTake &take, int most)
{
    const std::vector<FrameSpan> cycles = findGaitCycles(take.frames, take.frameRate).cycles;
    if (most <= 0 || cycles.size() <= std::size_t(most))
        return cycles;
    std::vector<FrameSpan> spread;
    for (std::size_t i = 0; i < std::size_t(most); ++i)
        spread.push_back(cycles[most == 1 ? 0 : i * (cycles.size() - 1) / std::size_t(most - 1)]);
    return spread;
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

// What calibrateWindows and calibrateCycles share: the pieces of each take
// that `spansOf` cuts are the samples.
template<typename SpansOf>
WindowCalibration calibrate(const MotionIndex &index, const std::string &target,
                            const std::vector<CalibrationTake> &takes, SpansOf spansOf)
{
    WindowCalibration calibration;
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
        for (const FrameSpan &span : spansOf(take)) {
            const Eigen::MatrixXd frames = take.frames.middleRows(span.first, span.count);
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

} // namespace

WindowCalibration calibrateWindows(const MotionIndex &index, const std::string &target,
                                   const std::vector<CalibrationTake> &takes, int window, int windowsPerTake)
{
    WindowCalibration calibration = calibrate(index, target, takes, [&](const CalibrationTake &take) {
        return spreadWindows(take.frames.rows(), window, windowsPerTake);
    });
    calibration.window = window;
    return calibration;
}

WindowCalibration calibrateCycles(const MotionIndex &index, const std::string &target,
                                  const std::vector<CalibrationTake> &takes, int cyclesPerTake)
{
    WindowCalibration calibration = calibrate(
        index, target, takes, [&](const CalibrationTake &take) { return cycleSpans(take, cyclesPerTake); });
    calibration.gaitCycles = true;
    return calibration;
}

} // namespace motiondex
