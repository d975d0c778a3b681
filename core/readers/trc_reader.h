// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include "take_reader.h"

namespace motiondex {

// TRC marker trajectories (Motion Analysis Cortex/EVaRT, OpenSim): a
// "PathFileType 4 (X/Y/Z) name" line, the line of header keys (DataRate,
// CameraRate, NumFrames, NumMarkers, Units, OrigDataRate, ...) and the line of
// their values, "Frame# Time <marker> <tab> <tab> <marker> ...", "X1 Y1 Z1 X2
// ...", then one tab-separated line per frame: frame number, time and three
// coordinates per marker. The take's rate is DataRate; its values stay in the
// file's Units (mm or m, as written; they are not converted).
//
// A missing marker is a triple of empty fields (Cortex, Mokka) or of NaN
// (OpenSim writes "NaN"); it is handled exactly as C3D's invalid points are
// (marker_gaps.h): gaps filled or refused per ReadOptions::fillGaps, markers
// never seen dropped, rootRelative as the centroid of the visible markers.
// A triple with some coordinates missing, and any infinite value, is refused.
// Errors name the line and the tab-separated column, counted from 1.
class TrcReader final : public TakeReader
{
public:
    std::string formatName() const override { return "TRC"; }
    std::vector<std::string> extensions() const override { return {".trc"}; }
    bool recognises(std::string_view head) const override;
    Take read(const std::filesystem::path &file, const ReadOptions &options) const override;

    // The parser itself, for in-memory input (tests, fuzzing). `fileName`
    // names the input in errors.
    static Take parse(std::string_view text, const std::string &fileName, const ReadOptions &options);
};

} // namespace motiondex
