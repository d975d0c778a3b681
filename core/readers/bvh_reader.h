// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include "take_reader.h"

namespace motiondex {

// Biovision Hierarchy: a HIERARCHY of ROOT/JOINT/End Site blocks with OFFSET
// and CHANNELS, then MOTION with "Frames:", "Frame Time:" and one line of
// channel values per frame. Rotation channels compose intrinsically in the
// order listed; position channels replace the joint's OFFSET (the Bandai Namco
// files repeat the offset in them). Joint positions exclude End Sites.
class BvhReader final : public TakeReader
{
public:
    std::string formatName() const override { return "BVH"; }
    std::vector<std::string> extensions() const override { return {".bvh"}; }
    bool recognises(std::string_view head) const override;
    Take read(const std::filesystem::path &file, const ReadOptions &options) const override;

    // The parser itself, for in-memory input (tests, fuzzing). `fileName`
    // names the input in errors.
    static Take parse(std::string_view text, const std::string &fileName, const ReadOptions &options);
};

} // namespace motiondex
