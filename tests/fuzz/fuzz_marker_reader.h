// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include "fuzz_check.h"
#include "input_error.h"
#include "take.h"
#include "take_reader.h"

#include <cstddef>
#include <string_view>

// The harness body of a marker-trajectory reader (TRC, MVNX): any input
// either parses into a valid take or throws InputError; anything else (a
// crash, another exception, a sanitizer report, a broken invariant) is a bug.
// A second pass with the non-default options reaches the paths the defaults
// skip.
template<class Reader> int fuzzMarkerReader(std::string_view text)
{
    // A take the reader returns is one the index can use: a name per column
    // and finite values (validateTake promises both).
    auto checkTake = [](const motiondex::Take &take) {
        check(take.channelNames.size() == std::size_t(take.frames.cols()), "one channel name per column");
        check(take.frames.rows() >= 2, "at least two frames");
        check(take.frames.allFinite(), "finite values");
    };
    try {
        checkTake(Reader::parse(text, "fuzz-input", {}));
    } catch (const motiondex::InputError &) {
    }
    motiondex::ReadOptions other;
    other.rootRelative = false;
    other.fillGaps = false;
    other.alignHeading = false;
    other.scaleByHeight = false;
    other.resampleRate = 37.0;
    try {
        checkTake(Reader::parse(text, "fuzz-input", other));
    } catch (const motiondex::InputError &) {
    }
    return 0;
}
