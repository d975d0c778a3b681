// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include "take_reader.h"

namespace motiondex {

// C3D (c3d.org): the 512-byte header, the parameter section and the 3D point
// data, in all three processor encodings (Intel, DEC/VAX, MIPS/SGI) and both
// storage forms (scaled int16, float). By default each used point becomes three
// columns "<LABEL>.x/.y/.z" and analog samples are skipped; with
// ReadOptions::c3dContent = Analog the analog channels are the take instead,
// one column per channel named from ANALOG:LABELS, at ANALOG:RATE, each value
// (raw − ANALOG:OFFSET) × ANALOG:SCALE × ANALOG:GEN_SCALE (rootRelative and
// fillGaps do not apply to them).
//
// C3D carries markers, not a skeleton, so of the skeletal options only
// rootRelative applies, as "relative to the centroid of the markers visible in
// that frame"; alignHeading and scaleByHeight have nothing to act on.
class C3dReader final : public TakeReader
{
public:
    std::string formatName() const override { return "C3D"; }
    std::vector<std::string> extensions() const override { return {".c3d"}; }
    bool recognises(std::string_view head) const override;
    Take read(const std::filesystem::path &file, const ReadOptions &options) const override;

    // The parser itself, for in-memory input (tests, fuzzing). `fileName` names
    // the input in errors.
    static Take parse(std::string_view bytes, const std::string &fileName, const ReadOptions &options);
};

} // namespace motiondex
