// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "bvh_reader.h"
#include "input_error.h"

#include <cstddef>
#include <cstdint>
#include <string_view>

// Any input either parses into a valid take or throws InputError; anything
// else (a crash, another exception, a sanitizer report) is a bug. Both
// attribute modes run: they take different paths after the parse.
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const std::string_view text(reinterpret_cast<const char *>(data), size);
    motiondex::ReadOptions options;
    try {
        motiondex::BvhReader::parse(text, "fuzz-input", options);
    } catch (const motiondex::InputError &) {
    }
    options.skeletal = motiondex::SkeletalAttributes::JointAngles;
    options.resampleRate = 50.0;
    try {
        motiondex::BvhReader::parse(text, "fuzz-input", options);
    } catch (const motiondex::InputError &) {
    }
    return 0;
}
