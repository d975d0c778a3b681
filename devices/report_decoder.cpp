// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "report_decoder.h"

#include "input_error.h"
#include "input_limits.h"

#include <QHash>
#include <QSet>

#include <algorithm>
#include <bit>
#include <cstring>

namespace motiondex {

namespace {

constexpr std::size_t NoIdGroup = 256;

[[noreturn]] void fail(const QString &origin, std::size_t channel, const std::string &reason)
{
    throw InputError(origin.toStdString(), "channel " + std::to_string(channel), reason);
}

} // namespace

ReportDecoder::ReportDecoder(std::vector<ChannelLayout> channels, const QString &origin)
    : m_channels(std::move(channels))
{
    // Profiles and parsed descriptors are bounded before they get here; this
    // holds for layouts built any other way.
    if (m_channels.size() > limits::kMaxDeviceChannels)
        fail(origin, limits::kMaxDeviceChannels,
             std::to_string(m_channels.size()) + " channels, more than the limit of "
                 + std::to_string(limits::kMaxDeviceChannels));
    bool anyId = false;
    bool anyNoId = false;
    for (std::size_t i = 0; i < m_channels.size(); ++i) {
        ChannelLayout &c = m_channels[i];
        // In 64 bits: a byte offset near 2^32 plus a bit offset of 8 or more
        // wrapped round to the start of the report.
        const std::uint64_t byte = std::uint64_t(c.byteOffset) + c.bitOffset / 8;
        c.bitOffset %= 8;
        if (c.type == ChannelLayout::Type::Float32 && (c.bitSize != 32 || c.bitOffset != 0))
            fail(origin, i, "a float32 channel must be 32 bits at a byte boundary");
        if (c.bitSize < 1 || c.bitSize > 32)
            fail(origin, i, "bit size " + std::to_string(c.bitSize) + " is outside 1..32");
        if (c.reportId > 255 || c.reportId < -1)
            fail(origin, i, "report id " + std::to_string(c.reportId) + " is outside 0..255");
        // HidGloveSource reads kMaxReportBytes at a time: a channel ending
        // past them could never be decoded.
        if (byte + (c.bitOffset + c.bitSize + 7) / 8 > limits::kMaxReportBytes)
            fail(origin, i,
                 "a " + std::to_string(c.bitSize) + "-bit channel at byte " + std::to_string(byte)
                     + " ends past the limit of " + std::to_string(limits::kMaxReportBytes) + " bytes of a report");
        c.byteOffset = std::uint32_t(byte);
        (c.reportId >= 0 ? anyId : anyNoId) = true;
    }
    if (anyId && anyNoId)
        fail(origin, 0, "either every channel names a report id or none does");
    m_usesReportIds = anyId;

    for (std::size_t i = 0; i < m_channels.size(); ++i) {
        const ChannelLayout &c = m_channels[i];
        const std::size_t key = c.reportId >= 0 ? std::size_t(c.reportId) : NoIdGroup;
        if (m_groupFor[key] == 0) {
            m_groups.emplace_back();
            m_groupFor[key] = std::uint16_t(m_groups.size());
        }
        Group &group = m_groups[m_groupFor[key] - 1];
        Compiled f{};
        f.byteOffset = c.byteOffset;
        f.byteCount = (c.bitOffset + c.bitSize + 7) / 8;
        f.bitSize = c.bitSize;
        f.mask = c.bitSize == 64 ? ~0ull : ((1ull << c.bitSize) - 1);
        f.isSigned = c.isSigned;
        f.bigEndian = c.endian == ChannelLayout::Endian::Big;
        f.isFloat = c.type == ChannelLayout::Type::Float32;
        f.shift = f.bigEndian ? 8 * f.byteCount - c.bitOffset - c.bitSize : c.bitOffset;
        f.scale = c.scale;
        f.offset = c.offset;
        f.channel = std::uint32_t(i);
        group.fields.push_back(f);
        group.minimumLength = std::max<std::size_t>(group.minimumLength, f.byteOffset + f.byteCount);
    }
}

ReportDecoder ReportDecoder::fromDescriptor(const ReportDescriptor &descriptor, const DescriptorFilter &filter)
{
    // Counted before any channel is made: the parser refuses descriptors
    // with more, but a ReportDescriptor can be built by hand (a field of
    // 2^32 elements would be 2^32 channels). Filtered-out elements count too,
    // so the check costs one pass over the fields, not over the elements.
    std::uint64_t declared = 0;
    for (const ReportField &field : descriptor.fields) {
        if (field.kind == ReportField::Kind::Input && !field.isConstant() && field.isVariable() && field.bitSize >= 1
            && field.bitSize <= 32)
            declared += field.count;
    }
    if (declared > limits::kMaxDeviceChannels)
        throw InputError("report descriptor", "input fields",
                         std::to_string(declared) + " input channels, more than the limit of "
                             + std::to_string(limits::kMaxDeviceChannels));
    std::vector<ChannelLayout> channels;
    channels.reserve(std::size_t(declared));
    QSet<QString> names;
    QHash<QString, int> nextSuffix;
    const std::uint64_t idBits = descriptor.usesReportIds ? 8 : 0;
    for (const ReportField &field : descriptor.fields) {
        if (field.kind != ReportField::Kind::Input || field.isConstant() || !field.isVariable())
            continue;
        if (field.bitSize < 1 || field.bitSize > 32)
            continue;
        for (std::uint32_t i = 0; i < field.count; ++i) {
            const std::uint32_t usage = i < field.usages.size() ? field.usages[i] : 0;
            const std::uint16_t page = (usage >> 16) ? std::uint16_t(usage >> 16) : field.usagePage;
            const std::uint32_t id = usage & 0xFFFF;
            if (!filter.include.empty()) {
                const bool wanted = std::any_of(filter.include.begin(), filter.include.end(), [&](const auto &r) {
                    return r.usagePage == page && id >= r.usageMinimum && id <= r.usageMaximum;
                });
                if (!wanted)
                    continue;
            }
            ChannelLayout c;
            QString name = hidUsageName(page, id);
            // Two X axes (two thumbsticks) must stay distinguishable. The next
            // suffix to try is kept per name, so 32,768 same-named inputs cost
            // linear time, not quadratic (issue 13: 104 s on the GUI thread).
            if (names.contains(name)) {
                int &n = nextSuffix[name];
                if (n < 2)
                    n = 2;
                while (names.contains(name + QStringLiteral(" (%1)").arg(n)))
                    ++n;
                name += QStringLiteral(" (%1)").arg(n++);
            }
            names.insert(name);
            c.name = name;
            c.reportId = descriptor.usesReportIds ? field.reportId : -1;
            // In 64 bits, and checked before it is narrowed to the layout's
            // 32: a hand-built field may sit anywhere.
            const std::uint64_t bit = idBits + field.bitOffset + std::uint64_t(i) * field.bitSize;
            if (bit + field.bitSize > std::uint64_t(limits::kMaxReportBytes) * 8)
                fail(QStringLiteral("report descriptor"), channels.size(),
                     "a " + std::to_string(field.bitSize) + "-bit input at bit " + std::to_string(bit)
                         + " ends past the limit of " + std::to_string(limits::kMaxReportBytes) + " bytes of a report");
            c.byteOffset = std::uint32_t(bit / 8);
            c.bitOffset = std::uint32_t(bit % 8);
            c.bitSize = field.bitSize;
            c.isSigned = field.logicalMinimum < 0;
            c.rangeMinimum = field.logicalMinimum;
            c.rangeMaximum = field.logicalMaximum;
            channels.push_back(c);
        }
    }
    return ReportDecoder(std::move(channels), QStringLiteral("report descriptor"));
}

QStringList ReportDecoder::channelNames() const
{
    QStringList names;
    names.reserve(qsizetype(m_channels.size()));
    for (const ChannelLayout &c : m_channels)
        names << c.name;
    return names;
}

std::size_t ReportDecoder::requiredLength(int reportId) const
{
    const std::size_t key = reportId >= 0 ? std::size_t(reportId) : NoIdGroup;
    if (key > NoIdGroup || m_groupFor[key] == 0)
        return 0;
    return m_groups[m_groupFor[key] - 1].minimumLength;
}

ReportDecoder::Result ReportDecoder::decode(const std::uint8_t *report, std::size_t length, double *out) const
{
    if (m_groups.empty())
        return Result::OtherReport;
    std::size_t key = NoIdGroup;
    if (m_usesReportIds) {
        if (length == 0)
            return Result::ShortReport;
        key = report[0];
    }
    const std::uint16_t groupIndex = m_groupFor[key];
    if (groupIndex == 0)
        return Result::OtherReport;
    const Group &group = m_groups[groupIndex - 1];
    // One length check covers every field of the group: no per-field bounds
    // checks on the hot path, and never a read past `length`.
    if (length < group.minimumLength)
        return Result::ShortReport;

    for (const Compiled &f : group.fields) {
        const std::uint8_t *p = report + f.byteOffset;
        std::uint64_t word = 0;
        if (f.bigEndian) {
            for (std::uint32_t b = 0; b < f.byteCount; ++b)
                word = (word << 8) | p[b];
        } else {
            for (std::uint32_t b = 0; b < f.byteCount; ++b)
                word |= std::uint64_t(p[b]) << (8 * b);
        }
        const std::uint64_t raw = (word >> f.shift) & f.mask;
        double value;
        if (f.isFloat) {
            value = double(std::bit_cast<float>(std::uint32_t(raw)));
        } else if (f.isSigned && (raw >> (f.bitSize - 1)) & 1) {
            value = double(std::int64_t(raw | ~f.mask));
        } else {
            value = double(raw);
        }
        out[f.channel] = value * f.scale + f.offset;
    }
    return Result::Decoded;
}

} // namespace motiondex
