// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include "take_reader.h"

namespace motiondex {

// Whitespace-, TAB-, comma- or semicolon-separated numbers, one frame a line:
// Auslan .tsd, CSV/TSV with or without a header row, HuGaDB .txt (leading '#'
// lines, a header row, and an activity column that is a label, not a channel).
// A file whose first line has a semicolon is read as a spreadsheet with a
// decimal comma writes it ("0,01;1,5"). A header column named as a time
// ("time", "Time (s)", "timestamp_ms", "Zeit") is the frames' clock: it gives
// the frame rate (the mean over the take; it must increase) and is not a channel.
class DelimitedTextReader final : public TakeReader
{
public:
    std::string formatName() const override { return "Delimited text"; }
    std::vector<std::string> extensions() const override { return {".tsd", ".csv", ".tsv", ".txt"}; }
    bool recognises(std::string_view head) const override;
    Take read(const std::filesystem::path &file, const ReadOptions &options) const override;

    // The parser itself, for in-memory input (tests, fuzzing). `fileName` names
    // the input in errors.
    static Take parse(std::string_view text, const std::string &fileName, const ReadOptions &options);
};

} // namespace motiondex
