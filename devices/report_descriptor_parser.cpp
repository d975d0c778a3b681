// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "report_descriptor_parser.h"

#include "input_error.h"
#include "input_limits.h"

#include <algorithm>
#include <string>

namespace motiondex {

namespace {

struct GlobalState
{
    std::uint16_t usagePage = 0;
    std::int32_t logicalMinimum = 0;
    std::int32_t logicalMaximum = 0;
    std::uint32_t logicalMaximumRaw = 0; // as encoded, zero-extended
    std::uint32_t reportSize = 0;
    std::uint32_t reportCount = 0;
    std::uint8_t reportId = 0;
};

struct LocalState
{
    std::vector<std::uint32_t> usages;
    bool haveMinimum = false;
    bool haveMaximum = false;
    std::uint32_t usageMinimum = 0;
    std::uint32_t usageMaximum = 0;
    void clear() { *this = LocalState(); }
};

// Report counts beyond this are not devices but corrupted descriptors; the
// cap also bounds the usage vectors we build from them.
constexpr std::uint32_t MaxReportCount = 4096;
// Output and feature reports are not read, but their layout is still parsed:
// their payload is bounded like an input report's.
constexpr std::uint64_t MaxReportBits = std::uint64_t(limits::kMaxReportBytes) * 8;
// A HID class descriptor gives the report descriptor's length in 16 bits
// (wDescriptorLength; Linux stops at 4,096), so nothing longer is one. Each
// byte can be a main item, i.e. a ReportField: without this the fields grew
// with whatever a caller passed.
constexpr std::size_t MaxDescriptorBytes = 65535;
// Real descriptors nest collections a handful deep (application, physical,
// logical) and push the globals once or twice.
constexpr int MaxCollectionDepth = 64;
constexpr std::size_t MaxPushDepth = 64;
// Usages stored over all fields, 4 bytes each (512 KiB): 32 reports of 4,096
// one-byte elements, beyond any real device. Each (kind, report id) has its
// own report-length budget, so without this six descriptor bytes per extra
// report id (Report ID, Usage, Feature) added 4,096 more: a million from
// 1.5 KB.
constexpr std::size_t MaxStoredUsages = std::size_t(1) << 17;

const char *kindName(ReportField::Kind kind)
{
    switch (kind) {
    case ReportField::Kind::Input: return "input";
    case ReportField::Kind::Output: return "output";
    case ReportField::Kind::Feature: return "feature";
    }
    return "";
}

[[noreturn]] void fail(const QString &origin, std::size_t offset, const std::string &reason)
{
    throw InputError(origin.toStdString(), "byte " + std::to_string(offset), reason);
}

} // namespace

std::vector<ReportField> ReportDescriptor::inputFields() const
{
    std::vector<ReportField> out;
    for (const ReportField &field : fields) {
        if (field.kind == ReportField::Kind::Input)
            out.push_back(field);
    }
    return out;
}

ReportDescriptor ReportDescriptorParser::parse(const std::uint8_t *data, std::size_t size, const QString &origin)
{
    if (size > MaxDescriptorBytes)
        fail(origin, MaxDescriptorBytes,
             "the descriptor is " + std::to_string(size) + " bytes, more than the limit of "
                 + std::to_string(MaxDescriptorBytes) + " a HID report descriptor can have");
    ReportDescriptor result;
    GlobalState global;
    std::vector<GlobalState> stack;
    LocalState local;
    int collectionDepth = 0;
    bool sawApplication = false;
    // Every variable data input element becomes a channel
    // (ReportDecoder::fromDescriptor), so they are counted as they are
    // declared and refused past the limit before anything is built for them.
    std::size_t inputChannels = 0;
    std::size_t storedUsages = 0;
    // Bit positions per (kind, report id); kept separately because an id's
    // input and feature reports are laid out independently.
    std::map<std::pair<int, std::uint8_t>, std::uint32_t> offsets;

    std::size_t pos = 0;
    while (pos < size) {
        const std::size_t itemStart = pos;
        const std::uint8_t prefix = data[pos++];

        if (prefix == 0xFE) { // long item: size byte, tag byte, data
            if (pos + 2 > size)
                fail(origin, itemStart, "long item header runs past the end of the descriptor");
            const std::size_t length = data[pos];
            pos += 2;
            if (pos + length > size)
                fail(origin, itemStart, "long item data runs past the end of the descriptor");
            pos += length;
            continue;
        }

        static constexpr std::size_t sizes[4] = {0, 1, 2, 4};
        const std::size_t length = sizes[prefix & 0x3];
        const int type = (prefix >> 2) & 0x3;
        const int tag = prefix >> 4;
        if (pos + length > size)
            fail(origin, itemStart,
                 "item 0x" + QString::number(prefix, 16).toStdString() + " needs " + std::to_string(length)
                     + " data bytes but the descriptor ends");
        std::uint32_t value = 0;
        for (std::size_t i = 0; i < length; ++i)
            value |= std::uint32_t(data[pos + i]) << (8 * i);
        std::int32_t signedValue = std::int32_t(value);
        if (length == 1)
            signedValue = std::int8_t(value);
        else if (length == 2)
            signedValue = std::int16_t(value);
        pos += length;

        switch (type) {
        case 0: // main
            switch (tag) {
            case 0x8:   // Input
            case 0x9:   // Output
            case 0xB: { // Feature
                const ReportField::Kind kind = tag == 0x8   ? ReportField::Kind::Input
                                               : tag == 0x9 ? ReportField::Kind::Output
                                                            : ReportField::Kind::Feature;
                if (global.reportSize == 0 && global.reportCount != 0)
                    fail(origin, itemStart, "main item with Report Size 0");
                if (global.reportCount > MaxReportCount)
                    fail(origin, itemStart,
                         "Report Count " + std::to_string(global.reportCount) + " is more than the limit of "
                             + std::to_string(MaxReportCount) + " elements of one item");
                if (global.reportSize > 32 && !(value & 0x1))
                    fail(origin, itemStart,
                         "Report Size " + std::to_string(global.reportSize)
                             + " bits for a data field; at most 32 are supported");
                if (kind == ReportField::Kind::Input && !(value & 0x1) && (value & 0x2)) {
                    inputChannels += global.reportCount;
                    if (inputChannels > limits::kMaxDeviceChannels)
                        fail(origin, itemStart,
                             "this Input item of " + std::to_string(global.reportCount)
                                 + " elements brings the input channels to " + std::to_string(inputChannels)
                                 + ", more than the limit of " + std::to_string(limits::kMaxDeviceChannels));
                }
                ReportField field;
                field.kind = kind;
                field.reportId = global.reportId;
                field.bitSize = global.reportSize;
                field.count = global.reportCount;
                field.usagePage = global.usagePage;
                field.logicalMinimum = global.logicalMinimum;
                field.logicalMaximum = global.logicalMaximum;
                // Many firmwares write Logical Maximum 255 as the one byte
                // 0xFF; with a non-negative minimum that can only mean 255.
                if (global.logicalMinimum >= 0 && global.logicalMaximum < 0)
                    field.logicalMaximum = std::int32_t(std::min<std::uint32_t>(global.logicalMaximumRaw, 0x7FFFFFFF));
                field.flags = value;
                std::uint32_t &offset = offsets[{int(kind), global.reportId}];
                field.bitOffset = offset;
                // Report Size is any 32-bit value for padding and Report Count
                // at most MaxReportCount: the product and the sum fit 64 bits.
                const std::uint64_t bits = std::uint64_t(field.bitSize) * field.count;
                const std::uint64_t end = std::uint64_t(offset) + bits;
                if (kind == ReportField::Kind::Input) {
                    // What hid_read() returns: the id byte, then the payload.
                    // HidGloveSource reads kMaxReportBytes at a time, so a
                    // longer report could only ever come back short.
                    const std::uint64_t bytes = (global.reportId ? 1 : 0) + (end + 7) / 8;
                    if (bytes > limits::kMaxReportBytes)
                        fail(origin, itemStart,
                             "input report " + std::to_string(global.reportId) + " would be " + std::to_string(bytes)
                                 + " bytes" + (global.reportId ? " with its id byte" : "") + ", more than the limit of "
                                 + std::to_string(limits::kMaxReportBytes));
                } else if (end > MaxReportBits) {
                    fail(origin, itemStart,
                         std::string(kindName(kind)) + " report " + std::to_string(global.reportId) + " would have "
                             + std::to_string((end + 7) / 8) + " payload bytes, more than the limit of "
                             + std::to_string(MaxReportBits / 8));
                }
                offset = std::uint32_t(end);

                if (!field.isConstant()) {
                    if (local.haveMinimum != local.haveMaximum)
                        fail(origin, itemStart, "Usage Minimum without Usage Maximum (or the reverse)");
                    std::vector<std::uint32_t> usages = local.usages;
                    if (local.haveMinimum) {
                        if (local.usageMaximum < local.usageMinimum)
                            fail(origin, itemStart, "Usage Maximum is below Usage Minimum");
                        for (std::uint64_t u = local.usageMinimum;
                             u <= local.usageMaximum && usages.size() < field.count; ++u)
                            usages.push_back(std::uint32_t(u));
                    }
                    // HID 1.11 6.2.2.8: the last usage applies to the remaining elements.
                    if (!usages.empty())
                        while (usages.size() < field.count)
                            usages.push_back(usages.back());
                    if (field.isVariable())
                        usages.resize(field.count);
                    for (std::uint32_t &u : usages) {
                        if ((u >> 16) == field.usagePage)
                            u &= 0xFFFF;
                    }
                    // At most MaxReportCount were built for this item (the
                    // local usages are capped at it, the range and the
                    // padding stop at the count); what all items keep is
                    // bounded here.
                    storedUsages += usages.size();
                    if (storedUsages > MaxStoredUsages)
                        fail(origin, itemStart,
                             "the descriptor's fields declare more than the limit of " + std::to_string(MaxStoredUsages)
                                 + " data elements");
                    field.usages = std::move(usages);
                }
                if (kind == ReportField::Kind::Input)
                    result.inputReportBits[global.reportId] = offset;
                result.fields.push_back(std::move(field));
                local.clear();
                break;
            }
            case 0xA: // Collection
                if (collectionDepth == 0 && !sawApplication) {
                    sawApplication = true;
                    result.applicationUsagePage = global.usagePage;
                    const std::uint32_t usage = local.usages.empty() ? local.usageMinimum : local.usages.front();
                    result.applicationUsage = std::uint16_t(usage & 0xFFFF);
                    if (usage >> 16)
                        result.applicationUsagePage = std::uint16_t(usage >> 16);
                }
                if (collectionDepth >= MaxCollectionDepth)
                    fail(origin, itemStart,
                         "Collection nested deeper than the limit of " + std::to_string(MaxCollectionDepth));
                ++collectionDepth;
                local.clear();
                break;
            case 0xC: // End Collection
                if (collectionDepth == 0)
                    fail(origin, itemStart, "End Collection without a matching Collection");
                --collectionDepth;
                local.clear();
                break;
            default: fail(origin, itemStart, "unknown main item tag 0x" + QString::number(tag, 16).toStdString());
            }
            break;

        case 1: // global
            switch (tag) {
            case 0x0: global.usagePage = std::uint16_t(value); break;
            case 0x1: global.logicalMinimum = signedValue; break;
            case 0x2:
                global.logicalMaximum = signedValue;
                global.logicalMaximumRaw = value;
                break;
            case 0x3:
            case 0x4:
            case 0x5:
            case 0x6: break; // physical range, unit exponent, unit
            case 0x7: global.reportSize = value; break;
            case 0x8:
                if (value == 0 || value > 255)
                    fail(origin, itemStart, "Report ID " + std::to_string(value) + " is outside 1..255");
                global.reportId = std::uint8_t(value);
                result.usesReportIds = true;
                break;
            case 0x9: global.reportCount = value; break;
            case 0xA: // Push
                if (stack.size() >= MaxPushDepth)
                    fail(origin, itemStart, "Push nested deeper than the limit of " + std::to_string(MaxPushDepth));
                stack.push_back(global);
                break;
            case 0xB: // Pop
                if (stack.empty())
                    fail(origin, itemStart, "Pop without a matching Push");
                global = stack.back();
                stack.pop_back();
                break;
            default: fail(origin, itemStart, "unknown global item tag 0x" + QString::number(tag, 16).toStdString());
            }
            break;

        case 2: { // local
            // A 4-byte usage carries its own page (an "extended usage").
            const std::uint32_t usage = length == 4 ? value : (std::uint32_t(global.usagePage) << 16) | value;
            switch (tag) {
            case 0x0:
                if (local.usages.size() < MaxReportCount)
                    local.usages.push_back(usage);
                break;
            case 0x1:
                local.usageMinimum = usage;
                local.haveMinimum = true;
                break;
            case 0x2:
                local.usageMaximum = usage;
                local.haveMaximum = true;
                break;
            default: break; // designators, strings, delimiters: not needed for channels
            }
            break;
        }

        default: fail(origin, itemStart, "reserved item type in prefix 0x" + QString::number(prefix, 16).toStdString());
        }
    }
    if (collectionDepth != 0)
        fail(origin, size, std::to_string(collectionDepth) + " collection(s) not closed at the end of the descriptor");
    return result;
}

QString hidUsageName(std::uint16_t usagePage, std::uint32_t usage)
{
    usage &= 0xFFFF;
    if (usagePage == 0x01) {
        static const char *const names[] = {"X", "Y", "Z", "Rx", "Ry", "Rz", "Slider", "Dial", "Wheel", "Hat switch"};
        if (usage >= 0x30 && usage <= 0x39)
            return QString::fromLatin1(names[usage - 0x30]);
        if (usage >= 0x40 && usage <= 0x48) {
            static const char *const vnames[] = {
                "Vx", "Vy", "Vz", "Vbrx", "Vbry", "Vbrz", "Vno", "Feature notification", "Resolution multiplier"};
            return QString::fromLatin1(vnames[usage - 0x40]);
        }
    }
    if (usagePage == 0x02) {
        if (usage == 0xBA)
            return QStringLiteral("Rudder");
        if (usage == 0xBB)
            return QStringLiteral("Throttle");
        if (usage == 0xC4)
            return QStringLiteral("Accelerator");
        if (usage == 0xC5)
            return QStringLiteral("Brake");
        if (usage == 0xC8)
            return QStringLiteral("Steering");
    }
    if (usagePage == 0x09)
        return QStringLiteral("Button %1").arg(usage);
    return QStringLiteral("Page 0x%1 usage 0x%2")
        .arg(usagePage, 4, 16, QLatin1Char('0'))
        .arg(usage, 4, 16, QLatin1Char('0'));
}

} // namespace motiondex
