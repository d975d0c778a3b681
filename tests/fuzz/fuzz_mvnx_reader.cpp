// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "fuzz_check.h"
#include "input_error.h"
#include "mvnx_reader.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace {

// A take the reader returns is one the index can use: a name per column and
// finite values (validateTake promises both).
void checkTake(const motiondex::Take &take)
{
    check(take.channelNames.size() == std::size_t(take.frames.cols()), "one channel name per column");
    check(take.frames.rows() >= 2, "at least two frames");
    check(take.frames.allFinite(), "finite values");
}

} // namespace

// Any input either parses into a valid take or throws InputError; anything
// else (a crash, another exception, a sanitizer report) is a bug. A second
// pass with the non-default options reaches the paths the defaults skip.
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const std::string_view text(reinterpret_cast<const char *>(data), size);
    try {
        checkTake(motiondex::MvnxReader::parse(text, "fuzz-input", {}));
    } catch (const motiondex::InputError &) {
    }
    motiondex::ReadOptions other;
    other.rootRelative = false;
    other.fillGaps = false;
    other.alignHeading = false;
    other.scaleByHeight = false;
    other.resampleRate = 37.0;
    try {
        checkTake(motiondex::MvnxReader::parse(text, "fuzz-input", other));
    } catch (const motiondex::InputError &) {
    }
    return 0;
}
