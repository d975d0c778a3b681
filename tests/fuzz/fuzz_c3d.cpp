// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "c3d_reader.h"
#include "input_error.h"

#include <cstddef>
#include <cstdint>
#include <string_view>

// Any input either parses into a valid take or throws InputError; anything
// else (a crash, another exception, a sanitizer report) is a bug. A second
// pass with the non-default options reaches the code paths the defaults skip
// (gap errors, raw coordinates, resampling).
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const std::string_view bytes(reinterpret_cast<const char *>(data), size);
    try {
        motiondex::C3dReader::parse(bytes, "fuzz-input", {});
    } catch (const motiondex::InputError &) {
    }
    motiondex::ReadOptions other;
    other.rootRelative = false;
    other.fillGaps = false;
    other.resampleRate = 37.0;
    try {
        motiondex::C3dReader::parse(bytes, "fuzz-input", other);
    } catch (const motiondex::InputError &) {
    }
    return 0;
}
