// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "device_profile.h"
#include "fuzz_check.h"
#include "input_error.h"
#include "input_limits.h"
#include "report_decoder.h"
#include "report_descriptor_parser.h"

#include <QByteArray>
#include <QString>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <vector>

// A device profile is a user's JSON file (any *.json of a profile folder is
// read): any bytes either load or throw InputError, and a profile that loads
// makes a decoder that decodes any report without reading past it. Anything
// else (a crash, another exception, a sanitizer report, a broken invariant
// below) is a bug. Seeds: resources/devices/*.json and
// tests/fuzz/seeds/fuzz_device_profile; dictionary: dicts/fuzz_device_profile.dict.

using namespace motiondex;

namespace {

// A joystick (tests/devices_report_parser's DIY glove): report id 3, five
// 10-bit axes, padding, four buttons; what "layout": "descriptor" profiles
// are applied to.
const std::uint8_t JoystickDescriptor[] = {
    0x05, 0x01, 0x09, 0x04, 0xA1, 0x01, 0x85, 0x03, 0xA1, 0x00, 0x05, 0x01, 0x09, 0x30, 0x09, 0x31, 0x09, 0x32, 0x09,
    0x33, 0x09, 0x34, 0x15, 0x00, 0x26, 0xFF, 0x03, 0x75, 0x0A, 0x95, 0x05, 0x81, 0x02, 0x75, 0x0E, 0x95, 0x01, 0x81,
    0x03, 0xC0, 0xA4, 0x05, 0x09, 0x19, 0x01, 0x29, 0x04, 0x15, 0x00, 0x25, 0x01, 0x75, 0x01, 0x95, 0x04, 0x81, 0x02,
    0xB4, 0x75, 0x04, 0x95, 0x01, 0x81, 0x03, 0x09, 0x01, 0x75, 0x08, 0x95, 0x02, 0xB1, 0x02, 0xC0,
};

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    static const ReportDescriptor joystick = ReportDescriptorParser::parse(
        JoystickDescriptor, sizeof(JoystickDescriptor), QStringLiteral("joystick"));

    DeviceProfile profile;
    try {
        profile = DeviceProfile::fromJson(QByteArray(reinterpret_cast<const char *>(data), qsizetype(size)),
                                          QStringLiteral("fuzz-input"));
    } catch (const InputError &) {
        return 0;
    }
    check(profile.channels.size() <= limits::kMaxDeviceChannels, "more channels than the limit");
    check(profile.nominalRate >= 0 && profile.nominalRate <= 100000, "a nominal rate out of range");
    check(std::size_t(profile.name.toUtf8().size()) <= limits::kMaxNameLength, "a profile name past the limit");

    HidDeviceInfo info;
    info.vendorId = profile.vendorId.value_or(0x1234);
    info.productId = profile.productId.value_or(0x5678);
    info.usagePage = 0x01;
    info.usage = 0x04;
    const int score = profile.matchScore(info, &joystick);
    check(score >= 0 && score <= 2, "a match score outside 0..2");
    (void)profile.matchScore(info, nullptr);

    ReportDecoder decoder;
    if (profile.layout == DeviceProfile::Layout::Descriptor) {
        try {
            (void)profile.makeDecoder(nullptr);
            check(false, "a descriptor profile made a decoder without a descriptor");
        } catch (const InputError &) {
        }
        decoder = profile.makeDecoder(&joystick); // filters a valid descriptor: must not throw
    } else {
        // fromJson() built this decoder once already to check the layout.
        decoder = profile.makeDecoder(nullptr);
    }
    check(decoder.channelCount() <= limits::kMaxDeviceChannels, "a decoder with more channels than the limit");

    std::set<int> ids;
    for (const ChannelLayout &c : decoder.channels())
        ids.insert(c.reportId);
    std::vector<double> out(decoder.channelCount(), 0.0);
    for (int id : ids) {
        const std::size_t length = decoder.requiredLength(id);
        check(length >= 1 && length <= limits::kMaxReportBytes, "a report length outside 1..kMaxReportBytes");
        // The input's bytes as report contents, in heap blocks of exactly
        // the report's length (ASan sees any read past them).
        std::vector<std::uint8_t> report(length);
        for (std::size_t i = 0; i < length; ++i)
            report[i] = size ? data[i % size] : std::uint8_t(0);
        if (id >= 0)
            report[0] = std::uint8_t(id);
        check(decoder.decode(report.data(), report.size(), out.data()) == ReportDecoder::Result::Decoded,
              "a report of the required length did not decode");
        std::vector<std::uint8_t> shortReport(report.begin(), report.end() - 1);
        check(decoder.decode(shortReport.data(), shortReport.size(), out.data()) != ReportDecoder::Result::Decoded,
              "a report one byte short decoded");
    }
    for (std::size_t i = 0; i < out.size(); ++i) {
        if (decoder.channels()[i].type == ChannelLayout::Type::Integer)
            check(std::isfinite(out[i]), "an integer channel decoded to a non-finite value");
    }
    return 0;
}
