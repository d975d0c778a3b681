// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include "take_reader.h"

namespace motiondex {

// Xsens MVN's XML export (.mvnx): <subject frameRate=...> with its
// <segments> (<segment label=...>), the <joints> that connect them
// (<connector1>Pelvis/jL5S1</connector1>) and <frames>, whose type="normal"
// <frame>s each give <position>: x y z of every segment's origin, in metres,
// in MVN's Z-up frame. The calibration frames (identity, tpose, tpose-isb)
// are not motion and are skipped.
//
// The take is the segments' positions, as BVH and ASF/AMC give joint
// positions: columns "<segment>.x/.y/.z" in the Y-up frame those readers use
// (x = MVN x, y = MVN z, z = −MVN y), normalised alike: relative to the
// Pelvis (the first segment when there is none), heading from the Pelvis's
// <orientation> in the first frame, and scaled by the body size, the longest
// path between two segment origins along the joints in the first frame.
// SkeletalAttributes::JointAngles is not offered (MVNX joint angles follow
// Xsens' own conventions) and is refused.
//
// Read with QXmlStreamReader after readTextFile's checks (no NUL byte, no line
// past limits::kMaxLineBytes); elements nested deeper than a real export
// nests them (kMaxDepth) are refused. Errors name the line and column of the
// element at fault.
class MvnxReader final : public TakeReader
{
public:
    static constexpr int kMaxDepth = 32;

    std::string formatName() const override { return "Xsens MVNX"; }
    std::vector<std::string> extensions() const override { return {".mvnx"}; }
    bool recognises(std::string_view head) const override;
    Take read(const std::filesystem::path &file, const ReadOptions &options) const override;

    // The parser itself, for in-memory input (tests, fuzzing). `fileName`
    // names the input in errors.
    static Take parse(std::string_view text, const std::string &fileName, const ReadOptions &options);
};

} // namespace motiondex
