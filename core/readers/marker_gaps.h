// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include "take_reader.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

// Marker trajectories with missing samples, as the marker formats (C3D, TRC)
// give them, and the one way every such reader turns them into a take, so a
// recording exported to either format loads the same:
// - a marker that is missing in some frames is interpolated linearly inside a
//   gap and held at its nearest valid sample before its first and after its
//   last (ReadOptions::fillGaps); with fillGaps off a gap is an InputError
//   naming the frame and the marker;
// - a marker missing in every frame is left out of the take;
// - rootRelative subtracts, frame by frame, the centroid of the markers
//   visible in that frame (of all kept markers when none is).
// Columns are "<label>.x", "<label>.y", "<label>.z".
namespace motiondex {

// Samples frame-major; a missing sample's coordinates are unspecified until
// markerTake fills them.
struct MarkerData
{
    std::size_t frameCount = 0;
    std::size_t pointCount = 0;
    std::vector<double> xyz;         // ((frame * pointCount) + point) * 3 + axis
    std::vector<std::uint8_t> valid; // frame * pointCount + point

    MarkerData() = default;
    // Every sample missing until set().
    MarkerData(std::size_t frames, std::size_t points);

    double &at(std::size_t frame, std::size_t point, std::size_t axis)
    {
        return xyz[(frame * pointCount + point) * 3 + axis];
    }
    bool isValid(std::size_t frame, std::size_t point) const { return valid[frame * pointCount + point] != 0; }
    void set(std::size_t frame, std::size_t point, double x, double y, double z);
};

// The take of the markers (gaps filled, invisible markers dropped, centroid
// subtracted as options ask), before resampling and validation. `labels` has
// one name per point. Throws InputError when no marker is visible in any frame
// (`noneVisible` says why, in the format's terms) or a gap is not to be filled.
Take markerTake(MarkerData &data, const std::vector<std::string> &labels, double frameRate, const ReadOptions &options,
                const std::string &fileName, const std::string &noneVisible);

} // namespace motiondex
