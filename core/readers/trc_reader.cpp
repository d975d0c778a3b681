// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "trc_reader.h"

#include "input_error.h"
#include "input_limits.h"
#include "marker_gaps.h"
#include "reader_support.h"
#include "skeleton/body_normalisation.h"
#include "take_validation.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <optional>

namespace motiondex {

namespace {

constexpr std::string_view byteOrderMark = "\xEF\xBB\xBF";
// The key line holds 8 keys; past this it is not a TRC header.
constexpr std::size_t maxHeaderKeys = 64;

std::string lineRef(std::size_t line)
{
    return "line " + std::to_string(line);
}

std::string columnRef(std::size_t line, std::size_t column)
{
    return lineRef(line) + ", column " + std::to_string(column);
}

std::string excerpt(std::string_view text)
{
    return "'" + std::string(text.substr(0, 40)) + (text.size() > 40 ? "...'" : "'");
}

bool isBlank(char c)
{
    return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}

bool isBlankLine(std::string_view line)
{
    return std::all_of(line.begin(), line.end(), isBlank);
}

// Whitespace-separated words: the header key and value lines are padded with
// spaces and doubled tabs by some writers ("  100.0\t\t  100.0\t\t  238").
// Collects at most `limit` + 1 words, so that a 16 MiB line of short words
// costs no more than the words a caller can use.
std::vector<std::string_view> splitWords(std::string_view line, std::size_t limit)
{
    std::vector<std::string_view> words;
    std::size_t i = 0;
    while (i < line.size() && words.size() <= limit) {
        while (i < line.size() && isBlank(line[i]))
            ++i;
        const std::size_t start = i;
        while (i < line.size() && !isBlank(line[i]))
            ++i;
        if (i > start)
            words.push_back(line.substr(start, i - start));
    }
    return words;
}

// Tab-separated fields, one at a time, each without surrounding spaces or
// '\r': in the marker name line and the frames an empty field means
// something (a name's two spare columns, a missing coordinate), so tabs are
// not merged. Nothing is stored, so a line of millions of tabs costs nothing.
class TabFields
{
public:
    explicit TabFields(std::string_view line)
        : m_line(line)
    {}

    bool next(std::string_view &field)
    {
        if (m_done)
            return false;
        const std::size_t end = std::min(m_line.find('\t', m_pos), m_line.size());
        field = m_line.substr(m_pos, end - m_pos);
        while (!field.empty() && isBlank(field.front()))
            field.remove_prefix(1);
        while (!field.empty() && isBlank(field.back()))
            field.remove_suffix(1);
        m_done = end == m_line.size();
        m_pos = end + 1;
        ++m_column;
        return true;
    }
    std::size_t column() const { return m_column; } // of the last field, from 1

private:
    std::string_view m_line;
    std::size_t m_pos = 0;
    std::size_t m_column = 0;
    bool m_done = false;
};

std::optional<std::size_t> wholeNumber(std::string_view text)
{
    std::size_t value = 0;
    const auto parsed = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || parsed.ec != std::errc() || parsed.ptr != text.data() + text.size())
        return std::nullopt;
    return value;
}

struct Header
{
    double frameRate = 0.0;
    std::size_t frameCount = 0;
    std::string frameCountWhere; // line and column of NumFrames' value
    std::vector<std::string> markers;
};

std::string_view nextHeaderLine(LineCursor &cursor, const std::string &fileName, const char *expected)
{
    std::string_view line;
    // The empty "line" after a final newline is the end of the file too.
    if (!cursor.next(line) || (isBlankLine(line) && cursor.remainingBytes() == 0))
        throw InputError(fileName, lineRef(cursor.number()),
                         std::string("the file ends inside the header, before ") + expected + ": truncated");
    return line;
}

// The key line and the value line below it, as key -> (value, column).
std::map<std::string, std::pair<std::string_view, std::size_t>> headerValues(LineCursor &cursor,
                                                                             const std::string &fileName)
{
    const auto keys = splitWords(nextHeaderLine(cursor, fileName, "the line of header keys (DataRate ...)"),
                                 maxHeaderKeys);
    const std::size_t keysLine = cursor.number();
    if (keys.size() > maxHeaderKeys)
        throw InputError(fileName, lineRef(keysLine),
                         "more than " + std::to_string(maxHeaderKeys) + " header keys: not a TRC header");
    const auto values = splitWords(nextHeaderLine(cursor, fileName, "the line of header values"), maxHeaderKeys);
    if (keys.empty() || keys.front() != "DataRate")
        throw InputError(fileName, lineRef(keysLine),
                         "expected the header keys 'DataRate CameraRate NumFrames NumMarkers Units ...', found "
                             + excerpt(keys.empty() ? std::string_view() : keys.front()));
    if (values.size() != keys.size())
        throw InputError(fileName, lineRef(cursor.number()),
                         std::to_string(values.size()) + " header values for the " + std::to_string(keys.size())
                             + " keys of " + lineRef(keysLine));
    std::map<std::string, std::pair<std::string_view, std::size_t>> byKey;
    for (std::size_t i = 0; i < keys.size(); ++i)
        byKey.emplace(std::string(keys[i]), std::pair(values[i], i + 1));
    return byKey;
}

Header readHeader(LineCursor &cursor, const std::string &fileName)
{
    const auto first = splitWords(nextHeaderLine(cursor, fileName, "PathFileType"), 1);
    if (first.empty() || first.front() != "PathFileType")
        throw InputError(fileName, lineRef(cursor.number()),
                         "expected 'PathFileType' (a TRC file's first line), found "
                             + excerpt(first.empty() ? std::string_view() : first.front()));

    const auto byKey = headerValues(cursor, fileName);
    const std::size_t valuesLine = cursor.number();
    const auto valueOf = [&](const std::string &key) {
        const auto found = byKey.find(key);
        if (found == byKey.end())
            throw InputError(fileName, lineRef(valuesLine - 1), "the header has no " + key);
        return found->second;
    };

    Header header;
    const auto [rateText, rateColumn] = valueOf("DataRate");
    const auto rate = toNumber(rateText);
    if (!rate)
        throw InputError(fileName, columnRef(valuesLine, rateColumn), "DataRate is not a number: " + excerpt(rateText));
    if (const std::string refusal = limits::frameRateRefusal(*rate); !refusal.empty())
        throw InputError(fileName, columnRef(valuesLine, rateColumn), "DataRate: " + refusal);
    header.frameRate = *rate;

    const auto [framesText, framesColumn] = valueOf("NumFrames");
    header.frameCountWhere = columnRef(valuesLine, framesColumn);
    const auto frames = wholeNumber(framesText);
    if (!frames)
        throw InputError(fileName, header.frameCountWhere, "NumFrames is not a whole number: " + excerpt(framesText));
    header.frameCount = *frames;

    const auto [markersText, markersColumn] = valueOf("NumMarkers");
    const auto markers = wholeNumber(markersText);
    if (!markers)
        throw InputError(fileName, columnRef(valuesLine, markersColumn),
                         "NumMarkers is not a whole number: " + excerpt(markersText));
    if (*markers == 0)
        throw InputError(fileName, columnRef(valuesLine, markersColumn), "NumMarkers is 0: the file has no markers");
    if (*markers > limits::kMaxAttributes / 3)
        throw InputError(fileName, columnRef(valuesLine, markersColumn),
                         std::to_string(*markers) + " markers have more coordinates than the limit of "
                             + std::to_string(limits::kMaxAttributes) + " channels per take");

    // "Frame#  Time  LASI  <tab> <tab> RASI ...": the names, each over its three columns.
    TabFields names(nextHeaderLine(cursor, fileName, "the line of marker names"));
    const std::size_t namesLine = cursor.number();
    std::string_view frameWord;
    std::string_view timeWord;
    if (!names.next(frameWord) || !names.next(timeWord) || lowerCase(frameWord) != "frame#"
        || lowerCase(timeWord) != "time")
        throw InputError(fileName, lineRef(namesLine), "expected 'Frame#', 'Time' and the marker names");
    std::map<std::string, std::size_t, std::less<>> seen;
    std::string_view name;
    while (names.next(name)) {
        if (name.empty())
            continue;
        const std::string where = columnRef(namesLine, names.column());
        if (name.size() > limits::kMaxNameLength)
            throw InputError(fileName, where,
                             "a marker name of " + std::to_string(name.size()) + " bytes is longer than the limit of "
                                 + std::to_string(limits::kMaxNameLength));
        if (const auto earlier = seen.find(name); earlier != seen.end())
            throw InputError(fileName, where,
                             "the marker " + excerpt(name) + " is named twice (also in column "
                                 + std::to_string(earlier->second) + ")");
        if (header.markers.size() == *markers)
            throw InputError(fileName, where,
                             "more marker names than the " + std::to_string(*markers) + " NumMarkers declares in "
                                 + columnRef(valuesLine, markersColumn));
        seen.emplace(std::string(name), names.column());
        header.markers.emplace_back(name);
    }
    if (header.markers.size() != *markers)
        throw InputError(fileName, lineRef(namesLine),
                         std::to_string(header.markers.size()) + " marker names but NumMarkers declares "
                             + std::to_string(*markers) + " in " + columnRef(valuesLine, markersColumn));

    const auto axes = splitWords(nextHeaderLine(cursor, fileName, "the line of coordinate names (X1 Y1 Z1 ...)"),
                                 3 * *markers);
    if (axes.size() != 3 * *markers)
        throw InputError(
            fileName, lineRef(cursor.number()),
            (axes.size() > 3 * *markers ? "more than " + std::to_string(3 * *markers) : std::to_string(axes.size()))
                + " coordinate names (X1 Y1 Z1 ...) for " + std::to_string(*markers) + " markers: expected "
                + std::to_string(3 * *markers));
    return header;
}

// One coordinate: nullopt when missing (empty or NaN), else a finite number.
std::optional<double> coordinate(std::string_view field, const std::string &where, const std::string &fileName)
{
    if (field.empty())
        return std::nullopt;
    const auto value = toNumber(field);
    if (!value)
        throw InputError(fileName, where, "not a number: " + excerpt(field));
    if (std::isnan(*value))
        return std::nullopt;
    if (!std::isfinite(*value))
        throw InputError(fileName, where, "the coordinate is not finite: " + excerpt(field));
    return value;
}

// `fields` is scratch space for the frame's 2 + 3 × markers fields.
void readFrame(std::string_view text, std::size_t frame, std::size_t line, std::vector<std::string_view> &fields,
               MarkerData &data, const Header &header, const std::string &fileName)
{
    const std::size_t markers = header.markers.size();
    const std::size_t expected = 2 + 3 * markers;
    TabFields cursor(text);
    fields.clear();
    std::string_view field;
    while (fields.size() < expected && cursor.next(field))
        fields.push_back(field);
    // Writers end lines with a tab (or several): empty fields past the last
    // marker are not data.
    std::size_t used = fields.size();
    while (cursor.next(field))
        if (!field.empty())
            used = cursor.column();
    if (used != expected)
        throw InputError(fileName, lineRef(line),
                         "frame " + std::to_string(frame + 1) + " has " + std::to_string(used) + " columns but "
                             + std::to_string(markers) + " markers need " + std::to_string(expected)
                             + " (Frame#, Time and X, Y, Z of each)");
    for (std::size_t column : {std::size_t(0), std::size_t(1)}) {
        const auto value = toNumber(fields[column]);
        if (!value || !std::isfinite(*value))
            throw InputError(fileName, columnRef(line, column + 1),
                             std::string(column == 0 ? "the frame number" : "the time")
                                 + " is not a finite number: " + excerpt(fields[column]));
    }
    for (std::size_t marker = 0; marker < markers; ++marker) {
        std::optional<double> xyz[3];
        int present = 0;
        for (std::size_t axis = 0; axis < 3; ++axis) {
            const std::size_t column = 2 + 3 * marker + axis;
            xyz[axis] = coordinate(fields[column], columnRef(line, column + 1), fileName);
            present += xyz[axis] ? 1 : 0;
        }
        if (present == 3) {
            data.set(frame, marker, *xyz[0], *xyz[1], *xyz[2]);
        } else if (present != 0) {
            std::size_t axis = 0;
            while (xyz[axis])
                ++axis;
            throw InputError(fileName, columnRef(line, 2 + 3 * marker + axis + 1),
                             "marker " + excerpt(header.markers[marker])
                                 + " has some of its coordinates and not others: a missing marker leaves all "
                                   "three empty (or NaN)");
        }
    }
}

} // namespace

bool TrcReader::recognises(std::string_view head) const
{
    if (head.starts_with(byteOrderMark))
        head.remove_prefix(byteOrderMark.size());
    return head.starts_with("PathFileType");
}

Take TrcReader::read(const std::filesystem::path &file, const ReadOptions &options) const
{
    return parse(readTextFile(file), file.string(), options);
}

Take TrcReader::parse(std::string_view text, const std::string &fileName, const ReadOptions &options)
{
    if (text.starts_with(byteOrderMark))
        text.remove_prefix(byteOrderMark.size());
    if (text.find_first_not_of(" \t\r\n") == std::string_view::npos)
        throw InputError(fileName, {}, "the file is empty");
    LineCursor cursor(text);
    const Header header = readHeader(cursor, fileName);
    const std::size_t markers = header.markers.size();
    const std::size_t declared = header.frameCount;
    if (declared < 2)
        throw InputError(fileName, header.frameCountWhere,
                         "NumFrames is " + std::to_string(declared) + ": a motion needs at least two frames");
    // A frame line holds at least its 1 + 3 × markers tabs and a newline: a
    // count the rest of the file cannot hold is refused before anything is
    // allocated for it.
    const std::size_t room = cursor.remainingBytes() / (3 * markers + 2) + 1;
    if (declared > room)
        throw InputError(fileName, header.frameCountWhere,
                         "NumFrames declares " + std::to_string(declared)
                             + " frames but the rest of the file can hold at most " + std::to_string(room)
                             + ": truncated or corrupt");
    if (const std::string refusal = limits::valuesRefusal(double(declared), 3.0 * double(markers)); !refusal.empty())
        throw InputError(fileName, header.frameCountWhere,
                         "NumFrames declares " + std::to_string(declared) + " frames: " + refusal);

    MarkerData data(declared, markers);
    std::vector<std::string_view> fields;
    fields.reserve(2 + 3 * markers);
    std::size_t frame = 0;
    std::string_view line;
    while (cursor.next(line)) {
        if (isBlankLine(line))
            continue;
        if (frame == declared)
            throw InputError(fileName, lineRef(cursor.number()),
                             "more frame lines than the " + std::to_string(declared) + " NumFrames declares in "
                                 + header.frameCountWhere);
        readFrame(line, frame, cursor.number(), fields, data, header, fileName);
        ++frame;
    }
    if (frame < declared)
        throw InputError(fileName, lineRef(cursor.number()),
                         "the file ends after " + std::to_string(frame) + " of the " + std::to_string(declared)
                             + " frames NumFrames declares in " + header.frameCountWhere + ": truncated");

    Take take = markerTake(data, header.markers, header.frameRate, options, fileName,
                           "every marker's coordinates are empty or NaN");
    if (options.resampleRate > 0.0 && options.resampleRate != header.frameRate) {
        take.frames = resampleFrames(take.frames, header.frameRate, options.resampleRate, fileName);
        take.frameRate = options.resampleRate;
    }
    validateTake(take);
    return take;
}

} // namespace motiondex
