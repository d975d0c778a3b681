// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include "take_reader.h"

namespace motiondex {

class Skeleton;

// Acclaim motion capture (CMU, HDM05): an .amc file of frames, read with the
// .asf skeleton beside it. Each bone has an axis frame C; its local rotation is
// C * M * C^-1 with M from its dof values (rotations about fixed axes, first
// listed applied first), and it ends at its parent's end plus its rotated
// direction * length. Joint positions are the root and every bone's end.
class AsfAmcReader final : public TakeReader
{
public:
    // Acclaim files carry no frame rate. HDM05 names say it ("..._120.amc");
    // otherwise this is assumed (CMU and HDM05 both capture at 120 Hz).
    static constexpr double defaultFrameRate = 120.0;

    std::string formatName() const override { return "Acclaim ASF/AMC"; }
    std::vector<std::string> extensions() const override { return {".amc"}; }
    bool recognises(std::string_view head) const override;
    Take read(const std::filesystem::path &file, const ReadOptions &options) const override;

    // The parsers themselves, for in-memory input (tests, fuzzing). The names
    // identify the inputs in errors.
    static Take parse(std::string_view asfText, const std::string &asfName, std::string_view amcText,
                      const std::string &amcName, const ReadOptions &options,
                      double frameRate = defaultFrameRate);

    // The skeleton for an AMC file: the .asf of the same stem, else the one
    // whose stem starts the AMC's (HDM_bd.asf for HDM_bd_kick_001_120.amc,
    // 01.asf for 01_02.amc), else the only .asf in the folder. Throws
    // InputError when there is none.
    static std::filesystem::path findSkeletonFile(const std::filesystem::path &amcFile);

    // The frame rate an AMC file's name implies.
    static double frameRateFor(const std::filesystem::path &amcFile);
};

} // namespace motiondex
