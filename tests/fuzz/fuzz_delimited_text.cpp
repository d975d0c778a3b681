// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "delimited_text_reader.h"
#include "input_error.h"

#include <cstddef>
#include <cstdint>
#include <string_view>

// Any input either parses into a valid take or throws InputError; anything
// else (a crash, another exception, a sanitizer report) is a bug.
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    try {
        motiondex::DelimitedTextReader::parse(std::string_view(reinterpret_cast<const char *>(data), size),
                                              "fuzz-input", {});
    } catch (const motiondex::InputError &) {
    }
    return 0;
}
