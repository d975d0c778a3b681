// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include "take.h"

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace motiondex {

// What the skeletal readers (BVH, ASF/AMC, C3D) turn a body into.
enum class SkeletalAttributes { JointPositions, JointAngles };

// What a C3D file gives as a take: its 3D points (markers) or its analog
// channels (force plates, EMG), which are sampled at their own rate.
enum class C3dContent { Points, Analog };

// Options every reader understands; each uses the ones that apply to it.
// The defaults are what the evaluation uses.
struct ReadOptions
{
    // Delimited text: zero-based columns to keep (empty = every numeric column
    // except a trailing label column the format defines, as in HuGaDB).
    std::vector<int> columns;
    double defaultFrameRate = 100.0; // for formats that carry no rate (Auslan .tsd is ~100 Hz)

    // Skeletal formats.
    SkeletalAttributes skeletal = SkeletalAttributes::JointPositions;
    bool rootRelative = true;  // positions relative to the root joint, frame by frame
    bool alignHeading = true;  // rotate so the first frame's heading (yaw) is zero
    bool scaleByHeight = true; // divide positions by the body's height
    double resampleRate = 0.0; // frames per second; 0 keeps the file's rate
    bool fillGaps = true;      // interpolate missing markers (C3D)

    C3dContent c3dContent = C3dContent::Points; // C3D: markers or analog channels
};

// One file format. Readers are chosen by extension first and by content when
// the extension is unknown (Tiled's format plugins are the model).
class TakeReader
{
public:
    virtual ~TakeReader() = default;

    virtual std::string formatName() const = 0;
    // Lower-case extensions with the dot, e.g. ".bvh".
    virtual std::vector<std::string> extensions() const = 0;
    // Does the start of a file look like this format?
    virtual bool recognises(std::string_view head) const = 0;
    // Reads one take; throws InputError naming the file and the place.
    // The returned take is validated (validateTake) and has source = file.
    virtual Take read(const std::filesystem::path &file, const ReadOptions &options) const = 0;
};

} // namespace motiondex
