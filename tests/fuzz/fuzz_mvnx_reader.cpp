// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "fuzz_marker_reader.h"
#include "mvnx_reader.h"

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    return fuzzMarkerReader<motiondex::MvnxReader>(std::string_view(reinterpret_cast<const char *>(data), size));
}
