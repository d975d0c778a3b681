// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "marker_gaps.h"

#include "input_error.h"

#include <limits>
#include <optional>

namespace motiondex {

namespace {

// Linear interpolation inside the gaps, the nearest valid sample before the
// first and after the last. Returns false when the point is never valid.
bool fillPointGaps(MarkerData &data, std::size_t point)
{
    std::optional<std::size_t> previous;
    for (std::size_t frame = 0; frame < data.frameCount; ++frame) {
        if (!data.isValid(frame, point))
            continue;
        const std::size_t gapStart = previous ? *previous + 1 : 0;
        for (std::size_t missing = gapStart; missing < frame; ++missing) {
            for (std::size_t axis = 0; axis < 3; ++axis) {
                if (!previous) {
                    data.at(missing, point, axis) = data.at(frame, point, axis);
                } else {
                    const double t = double(missing - *previous) / double(frame - *previous);
                    const double from = data.at(*previous, point, axis);
                    data.at(missing, point, axis) = from + t * (data.at(frame, point, axis) - from);
                }
            }
        }
        previous = frame;
    }
    if (!previous)
        return false;
    for (std::size_t missing = *previous + 1; missing < data.frameCount; ++missing)
        for (std::size_t axis = 0; axis < 3; ++axis)
            data.at(missing, point, axis) = data.at(*previous, point, axis);
    return true;
}

std::vector<std::size_t> visiblePoints(MarkerData &data, const ReadOptions &options,
                                       const std::vector<std::string> &labels, const std::string &fileName,
                                       const std::string &noneVisible)
{
    std::vector<std::size_t> kept;
    for (std::size_t point = 0; point < data.pointCount; ++point) {
        if (fillPointGaps(data, point))
            kept.push_back(point);
    }
    if (kept.empty())
        throw InputError(fileName, {}, "no marker is valid in any frame: " + noneVisible);
    if (!options.fillGaps) {
        for (std::size_t point : kept) {
            for (std::size_t frame = 0; frame < data.frameCount; ++frame) {
                if (!data.isValid(frame, point))
                    throw InputError(fileName, "frame " + std::to_string(frame + 1) + ", point " + labels[point],
                                     "the marker is missing and gap filling is off");
            }
        }
    }
    return kept;
}

// Centroid of the points visible in each frame (all kept points when none is).
void subtractCentroid(Eigen::MatrixXd &frames, const MarkerData &data, const std::vector<std::size_t> &kept)
{
    for (Eigen::Index row = 0; row < frames.rows(); ++row) {
        const std::size_t frame = std::size_t(row);
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        int visible = 0;
        for (std::size_t k = 0; k < kept.size(); ++k) {
            if (data.isValid(frame, kept[k])) {
                sum += frames.block<1, 3>(row, Eigen::Index(3 * k)).transpose();
                ++visible;
            }
        }
        if (visible == 0) {
            for (std::size_t k = 0; k < kept.size(); ++k)
                sum += frames.block<1, 3>(row, Eigen::Index(3 * k)).transpose();
            visible = int(kept.size());
        }
        const Eigen::RowVector3d centroid = (sum / double(visible)).transpose();
        for (std::size_t k = 0; k < kept.size(); ++k)
            frames.block<1, 3>(row, Eigen::Index(3 * k)) -= centroid;
    }
}

} // namespace

MarkerData::MarkerData(std::size_t frames, std::size_t points)
    : frameCount(frames)
    , pointCount(points)
    , xyz(frames * points * 3, std::numeric_limits<double>::quiet_NaN())
    , valid(frames * points, 0)
{}

void MarkerData::set(std::size_t frame, std::size_t point, double x, double y, double z)
{
    valid[frame * pointCount + point] = 1;
    at(frame, point, 0) = x;
    at(frame, point, 1) = y;
    at(frame, point, 2) = z;
}

Take markerTake(MarkerData &data, const std::vector<std::string> &labels, double frameRate, const ReadOptions &options,
                const std::string &fileName, const std::string &noneVisible)
{
    const std::vector<std::size_t> kept = visiblePoints(data, options, labels, fileName, noneVisible);
    Take take;
    take.source = fileName;
    take.frameRate = frameRate;
    take.frames.resize(Eigen::Index(data.frameCount), Eigen::Index(3 * kept.size()));
    for (std::size_t k = 0; k < kept.size(); ++k) {
        for (std::size_t frame = 0; frame < data.frameCount; ++frame)
            for (std::size_t axis = 0; axis < 3; ++axis)
                take.frames(Eigen::Index(frame), Eigen::Index(3 * k + axis)) = data.at(frame, kept[k], axis);
        for (const char *axis : {".x", ".y", ".z"})
            take.channelNames.push_back(labels[kept[k]] + axis);
    }
    if (options.rootRelative)
        subtractCentroid(take.frames, data, kept);
    return take;
}

} // namespace motiondex
