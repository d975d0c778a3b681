// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include "report_descriptor_parser.h"

#include <QString>
#include <QStringList>

#include <array>
#include <cstdint>
#include <vector>

namespace motiondex {

// Where one channel sits in an input report and how to turn its bits into a
// number: value = raw * scale + offset.
//
// Offsets count from the first byte that hid_read() returns, which is the
// report id when the device uses report ids. "little" endian is HID's own
// order (bit 0 = least significant bit of byte `byteOffset`). "big" endian
// numbers bits from the most significant bit of `byteOffset` onwards, the
// order firmwares get when they pack fields by hand (the P5 glove does).
struct ChannelLayout
{
    enum class Endian { Little, Big };
    enum class Type { Integer, Float32 };

    QString name;
    int reportId = -1; // -1: the only report the device sends
    std::uint32_t byteOffset = 0;
    std::uint32_t bitOffset = 0; // 0..7 within the first byte (larger values are folded into byteOffset)
    std::uint32_t bitSize = 8;   // 1..32
    bool isSigned = false;
    Endian endian = Endian::Little;
    Type type = Type::Integer;
    double scale = 1.0;
    double offset = 0.0;
    // Expected range of the scaled value, when known (HID logical range or a
    // profile's min/max): Calibration's starting point.
    double rangeMinimum = 0.0;
    double rangeMaximum = 0.0;
};

// Turns raw input reports into frames. Built from a profile's channel list or
// from a parsed report descriptor. Channels of several report ids are merged:
// a report updates its own channels and the frame carries the latest value of
// every channel. decode() is bounds-checked and allocation-free.
class ReportDecoder
{
public:
    enum class Result { Decoded, ShortReport, OtherReport };

    ReportDecoder() = default;
    // Throws InputError (origin, "channel N", reason) for impossible layouts:
    // more than limits::kMaxDeviceChannels channels, or a channel ending past
    // limits::kMaxReportBytes (what HidGloveSource reads at a time).
    explicit ReportDecoder(std::vector<ChannelLayout> channels, const QString &origin = QStringLiteral("layout"));

    struct DescriptorFilter
    {
        // Empty: every variable, non-constant input element becomes a channel.
        struct Range
        {
            std::uint16_t usagePage;
            std::uint32_t usageMinimum;
            std::uint32_t usageMaximum;
        };
        std::vector<Range> include;
    };
    // Throws InputError when the descriptor declares more input channels than
    // limits::kMaxDeviceChannels (counted before any is made).
    static ReportDecoder fromDescriptor(const ReportDescriptor &descriptor, const DescriptorFilter &filter = {});

    const std::vector<ChannelLayout> &channels() const { return m_channels; }
    QStringList channelNames() const;
    std::size_t channelCount() const { return m_channels.size(); }
    bool isEmpty() const { return m_channels.empty(); }
    // Bytes a report must have to carry every channel of `reportId`.
    std::size_t requiredLength(int reportId = -1) const;

    // `out` must hold channelCount() values; it keeps channels of other reports.
    Result decode(const std::uint8_t *report, std::size_t length, double *out) const;

private:
    struct Compiled
    {
        std::uint32_t byteOffset;
        std::uint32_t byteCount; // bytes the field touches
        std::uint32_t shift;     // little: from bit 0 of the word; big: from the word's top
        std::uint32_t bitSize;
        std::uint64_t mask;
        bool isSigned;
        bool bigEndian;
        bool isFloat;
        double scale;
        double offset;
        std::uint32_t channel;
    };
    struct Group
    {
        std::vector<Compiled> fields;
        std::size_t minimumLength = 0;
    };

    std::vector<ChannelLayout> m_channels;
    std::vector<Group> m_groups;
    // Report id byte -> group index + 1 (0 = none). Index 256 is the "no id" group.
    std::array<std::uint16_t, 257> m_groupFor{};
    bool m_usesReportIds = false;
};

} // namespace motiondex
