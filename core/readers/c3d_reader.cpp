// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "c3d_reader.h"

#include "input_error.h"
#include "input_limits.h"
#include "marker_gaps.h"
#include "reader_registry.h"
#include "reader_support.h"
#include "take_validation.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <set>

namespace motiondex {

namespace {

constexpr std::size_t blockSize = 512;
constexpr unsigned char pointDataKey = 0x50;

enum class Processor { Intel, Dec, Mips };

std::string byteAt(std::size_t offset)
{
    return "byte " + std::to_string(offset);
}

std::string parameterAt(const std::string &key)
{
    return "parameter " + key;
}

// VAX F-floating: sign, 8-bit exponent with bias 128 and a 0.1fff mantissa, so
// the same bits read as IEEE are 4 times too large; working in double keeps
// the exponents IEEE single reserves for Inf/NaN (255) finite, as they are on a VAX.
double vaxToDouble(std::uint32_t bits)
{
    const unsigned exponent = (bits >> 23) & 0xffu;
    const bool negative = (bits >> 31) != 0;
    if (exponent == 0)
        return negative ? std::numeric_limits<double>::quiet_NaN() : 0.0; // sign + zero exponent: "reserved operand"
    const double mantissa = double((bits & 0x7fffffu) | 0x800000u);
    const double value = std::ldexp(mantissa, int(exponent) - 128 - 24);
    return negative ? -value : value;
}

// Numbers as the file's processor wrote them. Callers check bounds first.
class Decoder
{
public:
    Decoder(std::string_view bytes, Processor processor)
        : m_bytes(bytes)
        , m_processor(processor)
    {}

    Processor processor() const { return m_processor; }
    std::uint8_t u8(std::size_t at) const { return std::uint8_t(m_bytes[at]); }
    std::int8_t i8(std::size_t at) const { return std::int8_t(u8(at)); }

    std::uint16_t u16(std::size_t at) const
    {
        const unsigned first = u8(at);
        const unsigned second = u8(at + 1);
        return std::uint16_t(m_processor == Processor::Mips ? (first << 8) | second : (second << 8) | first);
    }

    std::int16_t i16(std::size_t at) const { return std::int16_t(u16(at)); }

    double f32(std::size_t at) const
    {
        if (m_processor == Processor::Dec) {
            // Little-endian 16-bit words, most significant word first.
            const std::uint32_t bits = (std::uint32_t(u16(at)) << 16) | u16(at + 2);
            return vaxToDouble(bits);
        }
        const std::uint32_t high = u16(m_processor == Processor::Mips ? at : at + 2);
        const std::uint32_t low = u16(m_processor == Processor::Mips ? at + 2 : at);
        return double(std::bit_cast<float>((high << 16) | low));
    }

private:
    std::string_view m_bytes;
    Processor m_processor;
};

struct Header
{
    std::size_t parameterBlock = 0; // 1-based, as in the file
    std::size_t parameterStart = 0;
    Processor processor = Processor::Intel;
    unsigned pointCount = 0;
    unsigned analogPerFrame = 0;        // analog channels × samples per 3D frame
    unsigned analogSamplesPerFrame = 0; // of each channel
    unsigned firstFrame = 0;
    unsigned lastFrame = 0;
    double scale = 0.0;
    unsigned dataStartBlock = 0;
    double frameRate = 0.0;
};

// The parameter header's 4th byte is 83 + processor type.
Processor processorFromByte(unsigned value, std::size_t at, const std::string &fileName)
{
    switch (value) {
    case 84: return Processor::Intel;
    case 85: return Processor::Dec;
    case 86: return Processor::Mips;
    default:
        throw InputError(fileName, byteAt(at),
                         "unknown processor type " + std::to_string(value) + " (expected 84 Intel, 85 DEC or 86 MIPS)");
    }
}

// Checks the head (the first bytes) of a would-be C3D file: the second byte of
// the header is the 3D data key 0x50. Shared by parse() and read(), which
// checks it before reading the whole file.
void checkPointDataKey(std::string_view head, const std::string &fileName)
{
    if (head.size() >= 2 && std::uint8_t(head[1]) != pointDataKey)
        throw InputError(fileName, byteAt(1),
                         "not a C3D file: the second byte is " + std::to_string(std::uint8_t(head[1]))
                             + ", not 80 (0x50)");
}

Header readHeader(std::string_view bytes, const std::string &fileName)
{
    if (bytes.empty())
        throw InputError(fileName, {}, "the file is empty");
    if (bytes.size() < blockSize)
        throw InputError(fileName, byteAt(0),
                         "the file has only " + std::to_string(bytes.size())
                             + " bytes, less than the 512-byte C3D header");
    checkPointDataKey(bytes, fileName);
    Header header;
    header.parameterBlock = std::uint8_t(bytes[0]);
    if (header.parameterBlock < 2)
        throw InputError(fileName, byteAt(0),
                         "the parameter section pointer is block " + std::to_string(header.parameterBlock)
                             + "; it must follow the header");
    header.parameterStart = (header.parameterBlock - 1) * blockSize;
    if (header.parameterStart + 4 > bytes.size())
        throw InputError(fileName, byteAt(0),
                         "the parameter section starts at byte " + std::to_string(header.parameterStart)
                             + " but the file has only " + std::to_string(bytes.size()) + " bytes");
    header.processor = processorFromByte(std::uint8_t(bytes[header.parameterStart + 3]), header.parameterStart + 3,
                                         fileName);

    // Header numbers use the processor's encoding too.
    const Decoder decoder(bytes, header.processor);
    header.pointCount = decoder.u16(2);
    header.analogPerFrame = decoder.u16(4);
    header.firstFrame = decoder.u16(6);
    header.lastFrame = decoder.u16(8);
    header.scale = decoder.f32(12);
    header.dataStartBlock = decoder.u16(16);
    header.analogSamplesPerFrame = decoder.u16(18);
    header.frameRate = decoder.f32(20);
    return header;
}

struct Parameter
{
    int type = 0; // -1 char, 1 byte, 2 int16, 4 float
    std::vector<std::size_t> dimensions;
    std::size_t dataOffset = 0;
    std::size_t elementCount = 0;
};

using ParameterMap = std::map<std::string, Parameter, std::less<>>;

std::string upperCase(std::string_view text)
{
    std::string upper(text);
    std::transform(upper.begin(), upper.end(), upper.begin(), [](unsigned char c) { return char(std::toupper(c)); });
    return upper;
}

// The standard wants letters, digits and underscores, but writers use spaces
// and lower case (sample28); anything unprintable means the chain has wandered
// into bytes that are not an entry (sample18).
bool isPrintableName(std::string_view name)
{
    return std::all_of(name.begin(), name.end(), [](unsigned char c) { return c >= 0x20 && c < 0x7f; });
}

class ParameterSectionReader
{
public:
    ParameterSectionReader(std::string_view bytes, const Decoder &decoder, const std::string &fileName)
        : m_bytes(bytes)
        , m_decoder(decoder)
        , m_fileName(fileName)
    {}

    ParameterMap read(const Header &header)
    {
        // The declared block count is too small in some files (sample13 says 3 blocks
        // and uses 6), so the section may reach up to the header's data pointer; a zero
        // count leaves only the file end as the bound.
        const std::size_t declaredBlocks = m_decoder.u8(header.parameterStart + 2);
        const std::size_t dataStart = header.dataStartBlock > header.parameterBlock
                                          ? (std::size_t(header.dataStartBlock) - 1) * blockSize
                                          : 0;
        m_end = declaredBlocks == 0
                    ? m_bytes.size()
                    : std::min(m_bytes.size(), std::max(header.parameterStart + declaredBlocks * blockSize, dataStart));
        std::size_t at = header.parameterStart + 4;
        while (at + 2 <= m_end) {
            const std::optional<std::size_t> next = readEntry(at);
            if (!next)
                break;
            at = *next;
        }
        return resolveGroups();
    }

private:
    struct PendingParameter
    {
        int groupId;
        std::string name;
        Parameter parameter;
    };

    void need(std::size_t at, std::uint64_t size, std::size_t entry, const char *what) const
    {
        if (at > m_end || size > m_end - at)
            throw InputError(m_fileName, byteAt(entry),
                             std::string("the parameter entry's ") + what
                                 + " runs past the end of the parameter section (byte " + std::to_string(m_end) + ")");
    }

    // Returns where the next entry starts, or nothing at the end of the chain.
    std::optional<std::size_t> readEntry(std::size_t at)
    {
        const std::size_t nameLength = std::size_t(std::abs(int(m_decoder.i8(at)))); // negative = locked
        if (nameLength == 0)
            return std::nullopt;
        const int id = m_decoder.i8(at + 1);
        if (id == 0)
            throw InputError(m_fileName, byteAt(at), "parameter entry with group id 0");
        need(at + 2, nameLength + 2, at, "name");
        const std::string_view name = m_bytes.substr(at + 2, nameLength);
        if (!isPrintableName(name))
            throw InputError(m_fileName, byteAt(at),
                             std::string(id < 0 ? "group" : "parameter")
                                 + " name holds unprintable bytes: the parameter section is damaged");
        const std::size_t offsetField = at + 2 + nameLength;
        const int offset = m_decoder.i16(offsetField);

        std::size_t entryEnd = offsetField + 2;
        if (id < 0)
            m_groups.emplace(-id, upperCase(name));
        else
            entryEnd = readParameterBody(at, entryEnd, id, name);

        if (offset == 0)
            return std::nullopt; // the last entry, by the standard
        const std::ptrdiff_t next = std::ptrdiff_t(offsetField) + offset;
        // Entries only move forward, which also rules out loops; a description may be
        // missing (mocap36), so the next entry may start right after the data.
        if (next < std::ptrdiff_t(entryEnd))
            throw InputError(m_fileName, byteAt(offsetField),
                             "the offset to the next parameter entry (" + std::to_string(offset)
                                 + ") points back into the entry at byte " + std::to_string(at)
                                 + ": the parameter section is damaged");
        // Some writers leave a stray offset on the last entry (sample02's SGI files):
        // past the declared section there is nothing more to read.
        if (std::size_t(next) >= m_end)
            return std::nullopt;
        return std::size_t(next);
    }

    std::size_t readParameterBody(std::size_t entry, std::size_t at, int groupId, std::string_view name)
    {
        need(at, 2, entry, "type");
        Parameter parameter;
        parameter.type = m_decoder.i8(at);
        if (parameter.type != -1 && parameter.type != 1 && parameter.type != 2 && parameter.type != 4)
            throw InputError(m_fileName, byteAt(at),
                             "parameter " + std::string(name) + " has type " + std::to_string(parameter.type)
                                 + " (expected -1, 1, 2 or 4)");
        const std::size_t dimensionCount = m_decoder.u8(at + 1);
        need(at + 2, dimensionCount, entry, "dimensions");
        // At most 7 dimensions of at most 255: the product fits easily in 64 bits.
        std::uint64_t elements = 1;
        for (std::size_t d = 0; d < dimensionCount; ++d) {
            const std::size_t size = m_decoder.u8(at + 2 + d);
            parameter.dimensions.push_back(size);
            elements *= size;
            if (elements > m_end)
                break; // already far past the section; need() reports it below
        }
        parameter.dataOffset = at + 2 + dimensionCount;
        const std::uint64_t dataBytes = elements * std::uint64_t(std::abs(parameter.type));
        need(parameter.dataOffset, dataBytes, entry, "data");
        parameter.elementCount = std::size_t(elements);
        m_pending.push_back({groupId, upperCase(name), std::move(parameter)});
        return m_pending.back().parameter.dataOffset + std::size_t(dataBytes);
    }

    // Groups may come after their parameters, so names are joined at the end.
    ParameterMap resolveGroups()
    {
        ParameterMap parameters;
        for (auto &pending : m_pending) {
            const auto group = m_groups.find(pending.groupId);
            if (group == m_groups.end())
                continue; // an orphan parameter is nothing the reader needs
            parameters.emplace(group->second + ":" + pending.name, std::move(pending.parameter));
        }
        return parameters;
    }

    std::string_view m_bytes;
    const Decoder &m_decoder;
    const std::string &m_fileName;
    std::size_t m_end = 0;
    std::map<int, std::string> m_groups;
    std::vector<PendingParameter> m_pending;
};

class Parameters
{
public:
    Parameters(ParameterMap map, std::string_view bytes, const Decoder &decoder)
        : m_map(std::move(map))
        , m_bytes(bytes)
        , m_decoder(decoder)
    {}

    bool has(std::string_view key) const { return m_map.find(key) != m_map.end(); }

    // The first element as a number; nothing for strings, empty arrays and absent keys.
    std::optional<double> number(std::string_view key) const { return numberAt(key, 0); }

    // Element `index` of a numeric array; nothing past its end. `unsignedInt16`
    // reads int16 elements as 0–65535 (ANALOG:OFFSET of UNSIGNED analog data).
    std::optional<double> numberAt(std::string_view key, std::size_t index, bool unsignedInt16 = false) const
    {
        const Parameter *parameter = find(key);
        if (!parameter || index >= parameter->elementCount)
            return std::nullopt;
        const std::size_t at = parameter->dataOffset + index * std::size_t(std::abs(parameter->type));
        switch (parameter->type) {
        case 1: return double(m_decoder.u8(at));
        case 2: return unsignedInt16 ? double(m_decoder.u16(at)) : double(m_decoder.i16(at));
        case 4: return m_decoder.f32(at);
        default: return std::nullopt;
        }
    }

    // Counts and block numbers: C3D stores them as int16 but means them unsigned
    // (POINT:FRAMES past 32767 is common).
    std::optional<std::size_t> count(std::string_view key) const
    {
        const Parameter *parameter = find(key);
        if (!parameter || parameter->elementCount == 0)
            return std::nullopt;
        if (parameter->type == 2)
            return m_decoder.u16(parameter->dataOffset);
        const std::optional<double> value = number(key);
        if (!value || !std::isfinite(*value) || *value < 0 || *value > 65535)
            return std::nullopt;
        return std::size_t(std::lround(*value));
    }

    // A char array [length, count...] as trimmed strings.
    std::vector<std::string> strings(std::string_view key) const
    {
        std::vector<std::string> result;
        const Parameter *parameter = find(key);
        if (!parameter || parameter->type != -1 || parameter->elementCount == 0)
            return result;
        const std::size_t length = parameter->dimensions.empty() ? 1 : parameter->dimensions.front();
        const std::size_t count = parameter->elementCount / length;
        for (std::size_t i = 0; i < count; ++i)
            result.push_back(trimmed(m_bytes.substr(parameter->dataOffset + i * length, length)));
        return result;
    }

private:
    const Parameter *find(std::string_view key) const
    {
        const auto found = m_map.find(key);
        return found == m_map.end() ? nullptr : &found->second;
    }

    static std::string trimmed(std::string_view text)
    {
        const auto isPadding = [](char c) { return c == ' ' || c == '\0' || c == '\t' || c == '\r' || c == '\n'; };
        while (!text.empty() && isPadding(text.front()))
            text.remove_prefix(1);
        while (!text.empty() && isPadding(text.back()))
            text.remove_suffix(1);
        return std::string(text);
    }

    ParameterMap m_map;
    std::string_view m_bytes;
    const Decoder &m_decoder;
};

struct Layout
{
    std::size_t pointCount = 0;
    std::string pointCountWhere;
    std::size_t frameCount = 0;
    std::size_t analogChannels = 0;
    std::size_t analogRatio = 1; // analog samples of each channel per 3D frame
    std::string analogWhere;
    std::size_t dataOffset = 0;
    std::size_t wordSize = 2;
    bool floatForm = false;
    double scale = 1.0;
    double frameRate = 0.0;

    std::size_t analogPerFrame() const { return analogChannels * analogRatio; }
    std::size_t frameBytes() const { return (pointCount * 4 + analogPerFrame()) * wordSize; }
};

struct Candidate
{
    std::size_t value;
    std::string where;
};

struct AnalogCandidate
{
    std::size_t channels;
    std::size_t ratio;
    std::string where;
};

// The parameter section is the master copy, but real files get either copy
// wrong (PhoeniX's POINT:FRAMES is one too many), so frame and analog counts
// try the parameter first and fall back to the header when the file cannot
// hold what the parameter says.
std::vector<Candidate> frameCandidates(const Header &header, const Parameters &parameters)
{
    std::vector<Candidate> candidates;
    if (const auto frames = parameters.count("POINT:FRAMES"); frames && *frames > 0)
        candidates.push_back({*frames, parameterAt("POINT:FRAMES")});
    if (header.lastFrame >= header.firstFrame)
        candidates.push_back({std::size_t(header.lastFrame - header.firstFrame + 1), byteAt(6)});
    return candidates;
}

// The standard calls POINT:USED the master copy of the point count, but what
// the data section holds is laid out with the header's word 2: writers fill
// both from one count, and where they differ (a POINT:USED of 12 over 11
// labels and a header of 11) the header is the one the frames fit, which is
// also how ezc3d reads the data. So a disagreement tries the header first and
// POINT:USED second; the file size decides (resolveLayout), and missing labels
// get generated names. A header of 0 with a POINT:USED says the header was not
// filled in, so then POINT:USED goes first.
std::vector<Candidate> pointCandidates(const Header &header, const Parameters &parameters)
{
    const auto used = parameters.count("POINT:USED");
    if (!used)
        return {{header.pointCount, byteAt(2)}};
    if (*used == header.pointCount)
        return {{*used, parameterAt("POINT:USED")}};
    if (header.pointCount == 0)
        return {{*used, parameterAt("POINT:USED")}, {0, byteAt(2)}};
    return {{header.pointCount, byteAt(2)}, {*used, parameterAt("POINT:USED")}};
}

std::vector<AnalogCandidate> analogCandidates(const Header &header, const Parameters &parameters, double pointRate)
{
    std::vector<AnalogCandidate> candidates;
    const auto used = parameters.count("ANALOG:USED");
    const auto analogRate = parameters.number("ANALOG:RATE");
    if (used && *used == 0) {
        candidates.push_back({0, 1, parameterAt("ANALOG:USED")});
    } else if (used && analogRate && pointRate > 0 && std::isfinite(*analogRate) && *analogRate > 0) {
        const double ratio = *analogRate / pointRate;
        const double rounded = std::round(ratio);
        if (rounded >= 1 && rounded <= 65535 && std::abs(ratio - rounded) < 1e-3 * rounded)
            candidates.push_back({*used, std::size_t(rounded), parameterAt("ANALOG:USED")});
    }
    // Header word 3 is channels × samples per 3D frame, word 10 the samples per
    // 3D frame; when they do not divide, the channels are unknown but the frame
    // stride (all that the points need) still is.
    const std::size_t total = header.analogPerFrame;
    const std::size_t ratio = header.analogSamplesPerFrame;
    if (total == 0)
        candidates.push_back({0, 1, byteAt(4)});
    else if (ratio > 0 && total % ratio == 0)
        candidates.push_back({total / ratio, ratio, byteAt(4)});
    else
        candidates.push_back({total, 1, byteAt(4)});
    return candidates;
}

// Whether the data are scaled int16 or float, and the scale of int16 data.
// POINT:SCALE is the master copy; the header's word 7–8 is used only when the
// parameter is absent (BTS, sample28). A POINT:SCALE that is there but NaN,
// +Inf or zero is refused rather than replaced by the header's copy: writers
// fill both from one value, so a damaged master copy leaves no reason to trust
// the other, and a wrong scale would silently give every coordinate the wrong
// size (a wrong form would give noise) where a refusal names the parameter.
// Float data (a negative scale) are stored in their units and ignore the
// magnitude, so there only the sign matters and -Inf is as good as -1.
double resolveScale(const Header &header, const Parameters &parameters, const std::string &fileName)
{
    const auto parameter = parameters.number("POINT:SCALE");
    const double scale = parameter ? *parameter : header.scale;
    const std::string where = parameter ? parameterAt("POINT:SCALE") : byteAt(12);
    if (std::isnan(scale))
        throw InputError(fileName, where,
                         "the point scale factor is not a number, so neither the data form (int16 or float) nor "
                         "the scale of int16 data is known");
    if (scale == 0)
        throw InputError(fileName, where,
                         "the point scale factor is zero, so the data form (int16 or float) is unknown");
    if (scale > 0 && !std::isfinite(scale))
        throw InputError(fileName, where,
                         "the point scale factor of the int16 data is infinite, so every coordinate would be too");
    return scale;
}

std::size_t resolveDataOffset(const Header &header, const Parameters &parameters, std::size_t fileSize,
                              const std::string &fileName)
{
    // The data must start after the parameter block (sample13 has POINT:DATA_START = 0).
    const auto usable = [&](std::size_t block) {
        return block > header.parameterBlock && (block - 1) * blockSize < fileSize;
    };
    if (const auto block = parameters.count("POINT:DATA_START"); block && usable(*block))
        return (*block - 1) * blockSize;
    if (usable(header.dataStartBlock))
        return (header.dataStartBlock - 1) * blockSize;
    throw InputError(fileName, byteAt(16),
                     "the 3D data section pointer (block " + std::to_string(header.dataStartBlock)
                         + ") does not point past the parameter section into the file");
}

Layout resolveLayout(const Header &header, const Parameters &parameters, std::size_t fileSize,
                     const std::string &fileName)
{
    Layout layout;
    layout.scale = resolveScale(header, parameters, fileName);
    layout.floatForm = layout.scale < 0;
    layout.wordSize = layout.floatForm ? 4 : 2;

    // Analog-only files have 3D frames too: they set the analog samples' stride.
    const auto rate = parameters.number("POINT:RATE");
    layout.frameRate = rate ? *rate : header.frameRate;
    if (const std::string refusal = limits::frameRateRefusal(layout.frameRate); !refusal.empty())
        throw InputError(fileName, rate ? parameterAt("POINT:RATE") : byteAt(20), "the 3D frame rate: " + refusal);

    layout.dataOffset = resolveDataOffset(header, parameters, fileSize, fileName);

    const std::vector<Candidate> points = pointCandidates(header, parameters);
    const std::vector<Candidate> frames = frameCandidates(header, parameters);
    if (frames.empty())
        throw InputError(fileName, byteAt(6),
                         "the header's frame range " + std::to_string(header.firstFrame) + "–"
                             + std::to_string(header.lastFrame) + " is empty");
    const std::vector<AnalogCandidate> analog = analogCandidates(header, parameters, layout.frameRate);
    const std::size_t available = fileSize - layout.dataOffset;
    const auto take = [&](const Candidate &pointCount, const Candidate &frameCount,
                          const AnalogCandidate &analogCount) {
        layout.pointCount = pointCount.value;
        layout.pointCountWhere = pointCount.where;
        layout.frameCount = frameCount.value;
        layout.analogChannels = analogCount.channels;
        layout.analogRatio = analogCount.ratio;
        layout.analogWhere = analogCount.where;
    };
    for (const Candidate &pointCount : points) {
        for (const Candidate &frameCount : frames) {
            for (const AnalogCandidate &analogCount : analog) {
                take(pointCount, frameCount, analogCount);
                // At most 65535 frames of (65535 × 4 + 65535 × 65535) × 4 bytes: no overflow.
                if (std::uint64_t(layout.frameCount) * layout.frameBytes() <= available)
                    return layout;
            }
        }
    }
    take(points.front(), frames.front(), analog.front());
    std::string pointsWhere = points.front().where;
    if (points.size() > 1)
        pointsWhere += " (and " + points.back().where + ": " + std::to_string(points.back().value) + ")";
    throw InputError(fileName, frames.front().where,
                     "declares " + std::to_string(layout.frameCount) + " frames × " + std::to_string(layout.pointCount)
                         + " points (" + pointsWhere + ") (+ " + std::to_string(layout.analogPerFrame())
                         + " analog samples a frame) of " + std::to_string(layout.wordSize) + "-byte words from byte "
                         + std::to_string(layout.dataOffset) + ", "
                         + std::to_string(std::uint64_t(layout.frameCount) * layout.frameBytes())
                         + " bytes, but the file has only " + std::to_string(fileSize) + " bytes");
}

// Refuses, before anything is allocated, a take past the channel or value
// limits (input_limits.h); `where` is what declared the count.
void checkTakeSize(std::size_t rows, std::size_t columns, const std::string &what, const std::string &where,
                   const std::string &fileName)
{
    if (columns > limits::kMaxAttributes)
        throw InputError(fileName, where,
                         std::to_string(columns) + " " + what + " columns are more than the limit of "
                             + std::to_string(limits::kMaxAttributes) + " channels per take");
    if (double(rows) * double(columns) > limits::kMaxValuesPerTake)
        throw InputError(fileName, where,
                         std::to_string(rows) + " rows × " + std::to_string(columns) + " " + what
                             + " columns are more than the limit of "
                             + std::to_string(std::int64_t(limits::kMaxValuesPerTake)) + " values per take");
}

MarkerData readPoints(const Decoder &decoder, const Layout &layout)
{
    MarkerData data(layout.frameCount, layout.pointCount);
    const std::size_t word = layout.wordSize;
    for (std::size_t frame = 0; frame < layout.frameCount; ++frame) {
        // Analog samples fill the rest of each frame; the stride steps over them.
        const std::size_t frameStart = layout.dataOffset + frame * layout.frameBytes();
        for (std::size_t point = 0; point < layout.pointCount; ++point) {
            const std::size_t at = frameStart + point * 4 * word;
            double xyz[3];
            bool valid = false;
            if (layout.floatForm) {
                for (std::size_t axis = 0; axis < 3; ++axis)
                    xyz[axis] = decoder.f32(at + axis * word);
                const double residual = decoder.f32(at + 3 * word);
                valid = residual >= 0 && std::isfinite(xyz[0]) && std::isfinite(xyz[1]) && std::isfinite(xyz[2]);
            } else {
                for (std::size_t axis = 0; axis < 3; ++axis)
                    xyz[axis] = decoder.i16(at + axis * word) * layout.scale;
                valid = decoder.i16(at + 3 * word) >= 0; // a set sign bit (high byte) marks an invalid point
            }
            if (valid)
                data.set(frame, point, xyz[0], xyz[1], xyz[2]);
        }
    }
    return data;
}

// Names of `count` channels from GROUP:LABELS, continued in LABELS2, LABELS3,
// ... (a char array holds at most 255 names); a missing or empty label gets
// `prefix` and its 1-based number ("POINT12", "ANALOG3"), as ezc3d and BTK
// name them. Labels past `count` (sample01 lists 32 for 16 analog channels)
// are not channels.
std::vector<std::string> channelLabels(const Parameters &parameters, const std::string &group, std::size_t count,
                                       const std::string &prefix)
{
    std::vector<std::string> labels = parameters.strings(group + ":LABELS");
    for (int part = 2; labels.size() < count && parameters.has(group + ":LABELS" + std::to_string(part)); ++part) {
        const auto more = parameters.strings(group + ":LABELS" + std::to_string(part));
        labels.insert(labels.end(), more.begin(), more.end());
    }
    labels.resize(count);
    for (std::size_t i = 0; i < count; ++i) {
        if (labels[i].empty())
            labels[i] = prefix + std::to_string(i + 1);
    }
    // Channel names must tell the columns apart; some writers repeat labels (sample28).
    // Remembering the last suffix per label keeps this linear for 65535 equal labels.
    std::set<std::string> taken;
    std::map<std::string, int> lastCopy;
    for (std::string &label : labels) {
        if (taken.insert(label).second)
            continue;
        int &copy = lastCopy.try_emplace(label, 1).first->second;
        std::string unique;
        do {
            unique = label + "_" + std::to_string(++copy);
        } while (!taken.insert(unique).second);
        label = std::move(unique);
    }
    return labels;
}

Eigen::MatrixXd resampled(const Eigen::MatrixXd &frames, double fromRate, double toRate, const std::string &rateWhere,
                          const std::string &fileName)
{
    if (!(fromRate > 0))
        throw InputError(fileName, rateWhere, "the file gives no frame rate, so it cannot be resampled");
    const double span = double(frames.rows() - 1) * toRate / fromRate;
    if (const std::string refusal = limits::resampleRefusal(frames.rows(), frames.cols(), fromRate, toRate);
        !refusal.empty())
        throw InputError(fileName, rateWhere, refusal);
    // A hair of tolerance keeps the last frame when the span is a whole number.
    const Eigen::Index count = Eigen::Index(std::floor(span + 1e-9)) + 1;
    Eigen::MatrixXd result(count, frames.cols());
    for (Eigen::Index row = 0; row < count; ++row) {
        const double source = double(row) * fromRate / toRate;
        const Eigen::Index before = std::min(Eigen::Index(source), frames.rows() - 1);
        const Eigen::Index after = std::min(before + 1, frames.rows() - 1);
        const double t = source - double(before);
        result.row(row) = frames.row(before) + t * (frames.row(after) - frames.row(before));
    }
    return result;
}

// ANALOG:RATE when the file gives it, else the 3D rate times the samples per
// frame; either must be a rate a recording can have.
double analogRate(const Layout &layout, const Parameters &parameters, std::string &where, const std::string &fileName)
{
    const auto rate = parameters.number("ANALOG:RATE");
    where = rate ? parameterAt("ANALOG:RATE") : byteAt(18);
    const double value = rate ? *rate : layout.frameRate * double(layout.analogRatio);
    if (const std::string refusal = limits::frameRateRefusal(value); !refusal.empty())
        throw InputError(fileName, where, "the analog sample rate: " + refusal);
    return value;
}

// One analog channel's conversion, value = (raw − offset) × scale × GEN_SCALE.
struct AnalogScaling
{
    std::vector<double> offset;
    std::vector<double> factor; // SCALE[i] × GEN_SCALE
    bool unsignedRaw = false;
};

AnalogScaling analogScaling(const Parameters &parameters, std::size_t channels, const std::string &fileName)
{
    AnalogScaling scaling;
    // ANALOG:FORMAT matters for int16 storage only: UNSIGNED raw words (and
    // their offsets, e.g. 32768) run 0–65535.
    const auto format = parameters.strings("ANALOG:FORMAT");
    scaling.unsignedRaw = !format.empty() && upperCase(format.front()) == "UNSIGNED";
    // Some writers leave out GEN_SCALE, SCALE or OFFSET, or give fewer values
    // than channels; 1 and 0 then keep the raw values, which is what such a
    // writer meant by leaving them out. Non-finite factors are refused: they
    // would turn every sample of the channel into Inf or NaN.
    const auto general = parameters.number("ANALOG:GEN_SCALE");
    const double generalScale = general ? *general : 1.0;
    if (!std::isfinite(generalScale))
        throw InputError(fileName, parameterAt("ANALOG:GEN_SCALE"),
                         "the analog general scale factor is not a finite number");
    for (std::size_t c = 0; c < channels; ++c) {
        const double scale = parameters.numberAt("ANALOG:SCALE", c).value_or(1.0);
        const double offset = parameters.numberAt("ANALOG:OFFSET", c, scaling.unsignedRaw).value_or(0.0);
        if (!std::isfinite(scale))
            throw InputError(fileName, parameterAt("ANALOG:SCALE"),
                             "the scale factor of analog channel " + std::to_string(c + 1) + " is not a finite number");
        if (!std::isfinite(offset))
            throw InputError(fileName, parameterAt("ANALOG:OFFSET"),
                             "the offset of analog channel " + std::to_string(c + 1) + " is not a finite number");
        scaling.offset.push_back(offset);
        scaling.factor.push_back(scale * generalScale);
    }
    return scaling;
}

// The analog channels as a take: each 3D frame holds `analogRatio` samples of
// every channel after its points, sample by sample ([s0: c0 c1 ...][s1: ...]).
Take readAnalog(const Decoder &decoder, const Layout &layout, const Parameters &parameters, const ReadOptions &options,
                const std::string &fileName)
{
    if (layout.analogChannels == 0)
        throw InputError(fileName, layout.analogWhere,
                         "the file has no analog channels; read its 3D points instead (the C3D content option "
                         "'points')");
    std::string rateWhere;
    const double rate = analogRate(layout, parameters, rateWhere, fileName);
    const std::size_t rows = layout.frameCount * layout.analogRatio;
    checkTakeSize(rows, layout.analogChannels, "analog", layout.analogWhere, fileName);
    if (options.resampleRate > 0 && rows > 1)
        if (const std::string refusal = limits::resampleRefusal(std::int64_t(rows), std::int64_t(layout.analogChannels),
                                                                rate, options.resampleRate);
            !refusal.empty())
            throw InputError(fileName, rateWhere, refusal);
    const AnalogScaling scaling = analogScaling(parameters, layout.analogChannels, fileName);

    Take take;
    take.source = fileName;
    take.frameRate = rate;
    take.channelNames = channelLabels(parameters, "ANALOG", layout.analogChannels, "ANALOG");
    take.frames.resize(Eigen::Index(rows), Eigen::Index(layout.analogChannels));
    const std::size_t word = layout.wordSize;
    for (std::size_t frame = 0; frame < layout.frameCount; ++frame) {
        const std::size_t analogStart = layout.dataOffset + frame * layout.frameBytes() + layout.pointCount * 4 * word;
        for (std::size_t sample = 0; sample < layout.analogRatio; ++sample) {
            const std::size_t row = frame * layout.analogRatio + sample;
            for (std::size_t c = 0; c < layout.analogChannels; ++c) {
                const std::size_t at = analogStart + (sample * layout.analogChannels + c) * word;
                const double raw = layout.floatForm      ? decoder.f32(at)
                                   : scaling.unsignedRaw ? double(decoder.u16(at))
                                                         : double(decoder.i16(at));
                const double value = (raw - scaling.offset[c]) * scaling.factor[c];
                if (!std::isfinite(value))
                    throw InputError(fileName,
                                     byteAt(at) + " (frame " + std::to_string(frame + 1) + ", analog channel "
                                         + take.channelNames[c] + ")",
                                     "the analog sample is not a finite number");
                take.frames(Eigen::Index(row), Eigen::Index(c)) = value;
            }
        }
    }
    if (options.resampleRate > 0 && take.frames.rows() > 1) {
        take.frames = resampled(take.frames, rate, options.resampleRate, rateWhere, fileName);
        take.frameRate = options.resampleRate;
    }
    validateTake(take);
    return take;
}

Take readMarkers(const Decoder &decoder, const Layout &layout, const Parameters &parameters, const ReadOptions &options,
                 const std::string &fileName)
{
    if (layout.pointCount == 0) {
        if (layout.analogChannels > 0)
            throw InputError(fileName, layout.pointCountWhere,
                             "the file has no 3D points, only " + std::to_string(layout.analogChannels)
                                 + " analog channels; to read them choose the C3D content 'analog channels' "
                                   "(motiondex-cli --c3d analog, or C3D in the import options)");
        throw InputError(fileName, layout.pointCountWhere, "the file declares no 3D points");
    }
    checkTakeSize(layout.frameCount, 3 * layout.pointCount, "point coordinate", layout.pointCountWhere, fileName);

    MarkerData data = readPoints(decoder, layout);
    const std::vector<std::string> labels = channelLabels(parameters, "POINT", layout.pointCount, "POINT");
    Take take = markerTake(data, labels, layout.frameRate, options, fileName,
                           "every residual marks the points invalid");
    if (options.resampleRate > 0 && take.frames.rows() > 1) {
        take.frames = resampled(take.frames, layout.frameRate, options.resampleRate, parameterAt("POINT:RATE"),
                                fileName);
        take.frameRate = options.resampleRate;
    }
    validateTake(take);
    return take;
}

} // namespace

bool C3dReader::recognises(std::string_view head) const
{
    return head.size() >= 2 && std::uint8_t(head[1]) == pointDataKey;
}

Take C3dReader::read(const std::filesystem::path &file, const ReadOptions &options) const
{
    // A file named .c3d may be anything up to the file size limit: its header
    // says whether it is C3D, so that is read before the rest.
    checkPointDataKey(readFileHead(file, blockSize), file.string());
    return parse(readWholeFile(file), file.string(), options);
}

Take C3dReader::parse(std::string_view bytes, const std::string &fileName, const ReadOptions &options)
{
    const Header header = readHeader(bytes, fileName);
    const Decoder decoder(bytes, header.processor);
    const Parameters parameters(ParameterSectionReader(bytes, decoder, fileName).read(header), bytes, decoder);
    const Layout layout = resolveLayout(header, parameters, bytes.size(), fileName);
    return options.c3dContent == C3dContent::Analog ? readAnalog(decoder, layout, parameters, options, fileName)
                                                    : readMarkers(decoder, layout, parameters, options, fileName);
}

} // namespace motiondex
