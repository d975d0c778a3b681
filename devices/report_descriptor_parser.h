// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include <QByteArray>
#include <QString>

#include <cstdint>
#include <map>
#include <vector>

namespace motiondex {

// One Input, Output or Feature main item: `count` elements of `bitSize` bits.
struct ReportField
{
    enum class Kind { Input, Output, Feature };

    Kind kind = Kind::Input;
    std::uint8_t reportId = 0;   // 0 when the device uses no report ids
    std::uint32_t bitOffset = 0; // from the start of the report payload (after the id byte)
    std::uint32_t bitSize = 0;   // Report Size
    std::uint32_t count = 0;     // Report Count
    std::uint16_t usagePage = 0;
    // One usage per element (extended usages folded to their low 16 bits when
    // their page equals usagePage); empty for padding.
    std::vector<std::uint32_t> usages;
    std::int32_t logicalMinimum = 0;
    std::int32_t logicalMaximum = 0;
    std::uint32_t flags = 0; // the main item's data: bit 0 constant, 1 variable, 2 relative

    bool isConstant() const { return flags & 0x1; }
    bool isVariable() const { return flags & 0x2; }
    bool isRelative() const { return flags & 0x4; }
};

struct ReportDescriptor
{
    std::vector<ReportField> fields;
    bool usesReportIds = false;
    // Usage page and usage of the first top-level (application) collection:
    // what kind of device this is (Generic Desktop 4 = joystick, 5 = gamepad).
    std::uint16_t applicationUsagePage = 0;
    std::uint16_t applicationUsage = 0;
    // Payload bits of each input report, by report id.
    std::map<std::uint8_t, std::uint32_t> inputReportBits;

    std::vector<ReportField> inputFields() const;
};

// Parses a HID report descriptor (HID 1.11, section 6.2.2): main items Input,
// Output, Feature, Collection, End Collection; global items usage page,
// logical min/max, report size/count/id, push/pop (others are skipped);
// local items usage, usage min/max. Throws InputError naming `origin` and the
// byte offset of the offending item.
//
// A descriptor comes from a device, so it is bounded before anything is built
// for it: more than limits::kMaxDeviceChannels variable data inputs over all
// reports, an input report longer than limits::kMaxReportBytes (with its id
// byte), more than 4,096 elements in one item, more than 131,072 usages kept
// over all fields, Collection or Push nested deeper than 64, and descriptors
// longer than 65,535 bytes are refused; the error names the value and the
// limit.
class ReportDescriptorParser
{
public:
    static ReportDescriptor parse(const std::uint8_t *data, std::size_t size,
                                  const QString &origin = QStringLiteral("report descriptor"));
    static ReportDescriptor parse(const QByteArray &data, const QString &origin = QStringLiteral("report descriptor"))
    {
        return parse(reinterpret_cast<const std::uint8_t *>(data.constData()), std::size_t(data.size()), origin);
    }
};

// "X", "Rz", "Button 3", "Page 0xff00 usage 0x0001".
QString hidUsageName(std::uint16_t usagePage, std::uint32_t usage);

} // namespace motiondex
