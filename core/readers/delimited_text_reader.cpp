// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "delimited_text_reader.h"

#include "input_error.h"
#include "input_limits.h"
#include "reader_support.h"
#include "take_validation.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <limits>
#include <optional>
#include <string_view>

namespace motiondex {

namespace {

// The 22 channels of an Auslan .tsd take (UCI KDD "Australian Sign Language
// signs (High Quality)", M. W. Kadous): 11 per hand, position, orientation and
// five finger bends. Which block is which hand is not documented with the data;
// the second carries about three times the first's motion (mean within-take
// standard deviation over all 1,710 takes: y 0.119 against 0.034, thumb bend
// 0.264 against 0.078), so it is the signer's dominant hand, and that is what
// the names say rather than left or right.
constexpr std::array<std::string_view, 22> kAuslanChannels{
    "non-dominant x",      "non-dominant y",     "non-dominant z",    "non-dominant roll",   "non-dominant pitch",
    "non-dominant yaw",    "non-dominant thumb", "non-dominant fore", "non-dominant middle", "non-dominant ring",
    "non-dominant little", "dominant x",         "dominant y",        "dominant z",          "dominant roll",
    "dominant pitch",      "dominant yaw",       "dominant thumb",    "dominant fore",       "dominant middle",
    "dominant ring",       "dominant little"};

// Columns that label a frame rather than measure it (HuGaDB's "act").
constexpr std::array labelColumnNames{"act", "activity", "label", "class"};

bool isSeparator(char c)
{
    return c == ' ' || c == '\t' || c == ',' || c == ';' || c == '\r';
}

std::string_view trimmed(std::string_view field)
{
    while (!field.empty() && (field.front() == ' ' || field.front() == '\t' || field.front() == '\r'))
        field.remove_prefix(1);
    while (!field.empty() && (field.back() == ' ' || field.back() == '\t' || field.back() == '\r'))
        field.remove_suffix(1);
    return field;
}

// How a file separates its fields, decided once from its first line that is
// not blank or a '#' comment: a line with a semicolon makes it a semicolon
// file, as a spreadsheet with a decimal comma writes CSV ("1,5;2,25"); there a
// comma inside a field is the decimal separator. Other files split each line
// on commas if it has one (an empty field is a missing value), else on runs of
// white space.
struct Dialect
{
    bool semicolons = false;

    static Dialect of(std::string_view line) { return {line.find(';') != std::string_view::npos}; }
};

// Splitting stops after `limit` + 1 fields: a line of ten million fields is
// refused for its count without first holding ten million of them.
std::vector<std::string_view> splitFields(std::string_view line, Dialect dialect = {},
                                          std::size_t limit = std::numeric_limits<std::size_t>::max() - 1)
{
    std::vector<std::string_view> fields;
    line = trimmed(line);
    if (line.empty())
        return fields;
    const char *delimiters = dialect.semicolons ? ";" : ",;";
    if (dialect.semicolons || line.find_first_of(",;") != std::string_view::npos) {
        std::size_t start = 0;
        while (true) {
            const std::size_t end = line.find_first_of(delimiters, start);
            fields.push_back(trimmed(line.substr(start, end == std::string_view::npos ? end : end - start)));
            if (end == std::string_view::npos || fields.size() > limit)
                break;
            start = end + 1;
        }
        return fields;
    }
    std::size_t i = 0;
    while (i < line.size() && fields.size() <= limit) {
        while (i < line.size() && isSeparator(line[i]))
            ++i;
        std::size_t end = i;
        while (end < line.size() && !isSeparator(line[end]))
            ++end;
        if (end > i)
            fields.push_back(line.substr(i, end - i));
        i = end;
    }
    return fields;
}

bool parseNumber(std::string_view field, double &value, Dialect dialect = {})
{
    std::optional<double> number;
    if (dialect.semicolons && field.find(',') != std::string_view::npos && field.find('.') == std::string_view::npos
        && field.find(',') == field.rfind(',') && field.size() < 64) {
        std::string decimal(field);
        decimal[decimal.find(',')] = '.';
        number = toNumber(decimal);
    } else {
        number = toNumber(field);
    }
    value = number.value_or(0.0);
    return number.has_value();
}

// A column of frame times, by its header name ("time", "Time (s)",
// "timestamp_ms", "Zeit"): it is the frames' clock, not a motion channel.
// Returns the factor to seconds, or 0 for a name that is not a time.
double timeColumnScale(const std::string &name)
{
    std::string key;
    for (char c : lowerCase(name))
        if (c != ' ' && c != '_' && c != '(' && c != ')' && c != '[' && c != ']')
            key += c;
    for (std::string_view base : {"timestamp", "time", "zeit", "temps", "tiempo", "tempo", "t"}) {
        if (!key.starts_with(base))
            continue;
        const std::string_view unit = std::string_view(key).substr(base.size());
        if (unit.empty() || unit == "s" || unit == "sec")
            return 1.0;
        if (unit == "ms")
            return 1e-3;
    }
    return 0.0;
}

bool looksNumeric(std::string_view field)
{
    double ignored = 0;
    return parseNumber(field, ignored);
}

} // namespace

bool DelimitedTextReader::recognises(std::string_view head) const
{
    // Text: no NUL bytes, and some line of the head splits into two or more numbers.
    if (head.find('\0') != std::string_view::npos)
        return false;
    std::size_t start = 0;
    while (start < head.size()) {
        std::size_t end = head.find('\n', start);
        if (end == std::string_view::npos)
            break; // the last line of a head may be cut
        const auto fields = splitFields(head.substr(start, end - start));
        if (fields.size() >= 2 && std::all_of(fields.begin(), fields.end(), looksNumeric))
            return true;
        start = end + 1;
    }
    return false;
}

Take DelimitedTextReader::read(const std::filesystem::path &file, const ReadOptions &options) const
{
    return parse(readTextFile(file), file.string(), options);
}

Take DelimitedTextReader::parse(std::string_view text, const std::string &fileName, const ReadOptions &options)
{
    std::vector<std::string> header;
    std::vector<double> values;
    std::size_t columnCount = 0;
    std::size_t frameCount = 0;
    std::size_t lineNumber = 0;
    std::size_t firstDataLine = 0;
    std::optional<Dialect> dialect;

    std::size_t start = 0;
    while (start <= text.size()) {
        std::size_t end = text.find('\n', start);
        if (end == std::string_view::npos)
            end = text.size();
        const std::string_view line = text.substr(start, end - start);
        start = end + 1;
        ++lineNumber;

        if (!dialect && !trimmed(line).empty() && !trimmed(line).starts_with('#'))
            dialect = Dialect::of(line);
        const auto fields = splitFields(line, dialect.value_or(Dialect{}), limits::kMaxAttributes);
        if (fields.empty() || fields.front().starts_with('#'))
            continue;
        if (fields.size() > limits::kMaxAttributes)
            throw InputError(fileName, "line " + std::to_string(lineNumber),
                             "more than " + std::to_string(limits::kMaxAttributes)
                                 + " columns (the limit of channels per take)");

        const bool numeric = std::all_of(fields.begin(), fields.end(), [&](std::string_view field) {
            double ignored = 0;
            return parseNumber(field, ignored, *dialect);
        });
        if (!numeric && frameCount == 0 && header.empty()) {
            // Header row: every field must be a name, not a stray number.
            for (auto field : fields) {
                if (field.size() > limits::kMaxNameLength)
                    throw InputError(fileName, "line " + std::to_string(lineNumber),
                                     "a column name of " + std::to_string(field.size())
                                         + " bytes: longer than the limit of "
                                         + std::to_string(limits::kMaxNameLength));
                header.emplace_back(field);
            }
            continue;
        }
        if (columnCount == 0) {
            columnCount = fields.size();
            firstDataLine = lineNumber;
            if (!header.empty() && header.size() != columnCount)
                throw InputError(fileName, "line " + std::to_string(lineNumber),
                                 "the header names " + std::to_string(header.size())
                                     + " columns but the first frame has " + std::to_string(columnCount));
        } else if (fields.size() != columnCount) {
            throw InputError(fileName, "line " + std::to_string(lineNumber),
                             "ragged row: " + std::to_string(fields.size()) + " values where line "
                                 + std::to_string(firstDataLine) + " has " + std::to_string(columnCount));
        }
        if (const std::string refusal = limits::valuesRefusal(double(frameCount + 1), double(columnCount));
            !refusal.empty())
            throw InputError(fileName, "line " + std::to_string(lineNumber), refusal);
        for (std::size_t c = 0; c < fields.size(); ++c) {
            double value = 0;
            if (!parseNumber(fields[c], value, *dialect))
                throw InputError(fileName, "line " + std::to_string(lineNumber) + ", column " + std::to_string(c + 1),
                                 fields[c].empty() ? std::string("missing value")
                                                   : "not a number: '" + std::string(fields[c].substr(0, 40)) + "'");
            if (!std::isfinite(value))
                throw InputError(fileName, "line " + std::to_string(lineNumber) + ", column " + std::to_string(c + 1),
                                 "value is not finite (" + std::string(fields[c].substr(0, 40)) + ")");
            values.push_back(value);
        }
        ++frameCount;
    }

    if (frameCount == 0)
        throw InputError(fileName, {},
                         text.find_first_not_of(" \t\r\n") == std::string_view::npos
                             ? "the file is empty"
                             : "the file holds no numeric frames");

    // Which columns become channels.
    std::vector<int> keep;
    if (!options.columns.empty()) {
        for (int c : options.columns) {
            if (c < 0 || std::size_t(c) >= columnCount)
                throw InputError(fileName, {},
                                 "column " + std::to_string(c) + " was asked for but the file has "
                                     + std::to_string(columnCount) + " columns");
            keep.push_back(c);
        }
    }
    // The first column named as a time gives the frame rate and is not a channel.
    std::optional<std::size_t> timeColumn;
    for (std::size_t c = 0; c < header.size() && !timeColumn; ++c)
        if (timeColumnScale(header[c]) > 0)
            timeColumn = c;
    if (options.columns.empty()) {
        for (std::size_t c = 0; c < columnCount; ++c) {
            const bool isLabel = !header.empty()
                                 && std::find(labelColumnNames.begin(), labelColumnNames.end(), lowerCase(header[c]))
                                        != labelColumnNames.end();
            if (!isLabel && c != timeColumn)
                keep.push_back(int(c));
        }
        if (keep.empty())
            throw InputError(fileName, "line " + std::to_string(firstDataLine),
                             "no motion channel: every column is a label or the frame time");
    }

    Take take;
    take.source = fileName;
    take.frameRate = options.defaultFrameRate;
    if (timeColumn && frameCount >= 2) {
        const double scale = timeColumnScale(header[*timeColumn]);
        const auto timeAt = [&](std::size_t r) { return values[r * columnCount + *timeColumn] * scale; };
        for (std::size_t r = 1; r < frameCount; ++r)
            if (!(timeAt(r) > timeAt(r - 1)))
                throw InputError(fileName, "frame " + std::to_string(r + 1),
                                 "the time column '" + header[*timeColumn] + "' does not increase ("
                                     + std::to_string(timeAt(r - 1)) + " s, then " + std::to_string(timeAt(r)) + " s)");
        // The mean rate over the take; a recording with jitter keeps its average.
        take.frameRate = double(frameCount - 1) / (timeAt(frameCount - 1) - timeAt(0));
        if (const std::string refusal = limits::frameRateRefusal(take.frameRate); !refusal.empty())
            throw InputError(fileName, "column '" + header[*timeColumn] + "'", "the frame times give " + refusal);
    }
    take.frames.resize(Eigen::Index(frameCount), Eigen::Index(keep.size()));
    for (std::size_t r = 0; r < frameCount; ++r)
        for (std::size_t k = 0; k < keep.size(); ++k)
            take.frames(Eigen::Index(r), Eigen::Index(k)) = values[r * columnCount + std::size_t(keep[k])];
    const bool auslan = header.empty() && keep.size() == kAuslanChannels.size()
                        && std::filesystem::path(fileName).extension() == ".tsd";
    for (int c : keep)
        take.channelNames.push_back(auslan           ? std::string(kAuslanChannels[std::size_t(c)])
                                    : header.empty() ? "channel " + std::to_string(c + 1)
                                                     : header[std::size_t(c)]);
    validateTake(take);
    return take;
}

} // namespace motiondex
