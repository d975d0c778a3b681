// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "fuzz_check.h"
#include "input_error.h"
#include "input_limits.h"
#include "report_decoder.h"
#include "report_descriptor_parser.h"

#include <QSet>
#include <QString>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <vector>

// A HID report descriptor from a device (or a file, or a fake transport) is
// untrusted: any bytes either parse or throw InputError, and a decoder built
// from what parses decodes any report without reading past it. Anything else
// (a crash, another exception, a sanitizer report, a broken invariant below,
// an allocation past -rss_limit_mb) is a bug.
//
// The input is used twice. First whole, as a descriptor, so the seeds (raw
// descriptors, tests/fuzz/seeds/fuzz_hid_descriptor) reach the parser as they
// are; its decoders then get reports synthesised from the input. Then split:
// the last byte L says how many bytes before it are reports (up to 255), the
// bytes before those are the descriptor, so mutations also choose the
// reports' contents.

using namespace motiondex;

namespace {

// `length` bytes copied into a heap block of exactly that size: ASan reports
// any read past the report, which a pointer into the fuzzer's input (or a
// longer buffer) would hide.
void decodeCopy(const ReportDecoder &decoder, const std::uint8_t *bytes, std::size_t length, std::vector<double> &out)
{
    std::vector<std::uint8_t> report(bytes, bytes + length);
    const ReportDecoder::Result result = decoder.decode(report.data(), report.size(), out.data());
    if (result == ReportDecoder::Result::Decoded) {
        const bool ids = !decoder.channels().empty() && decoder.channels().front().reportId >= 0;
        check(!ids || length > 0, "decoded an empty report of a device with report ids");
        const int id = ids ? report[0] : -1;
        check(length >= decoder.requiredLength(id), "decoded a report shorter than its layout");
    }
    for (double v : out)
        check(std::isfinite(v), "an integer channel decoded to a non-finite value");
}

void exercise(const std::uint8_t *descriptor, std::size_t descriptorSize, const std::uint8_t *reports,
              std::size_t reportsSize)
{
    ReportDescriptor parsed;
    try {
        parsed = ReportDescriptorParser::parse(descriptor, descriptorSize, QStringLiteral("fuzz-input"));
    } catch (const InputError &) {
        return;
    }

    // What the parser promises (report_descriptor_parser.cpp).
    std::size_t channels = 0;
    for (const ReportField &field : parsed.fields) {
        if (field.kind == ReportField::Kind::Input && !field.isConstant() && field.isVariable())
            channels += field.count;
        check(field.isConstant() || field.bitSize <= 32 || field.count == 0, "a data field wider than 32 bits");
    }
    check(channels <= limits::kMaxDeviceChannels, "more input channels than the limit");
    for (const auto &[id, bits] : parsed.inputReportBits)
        check((id ? 1u : 0u) + (std::uint64_t(bits) + 7) / 8 <= limits::kMaxReportBytes,
              "an input report longer than the limit");

    // Every channel, and only the generic joystick profile's axes (its filter).
    ReportDecoder::DescriptorFilter axes;
    axes.include = {{0x01, 0x30, 0x38}, {0x02, 0xBA, 0xC8}};
    for (const ReportDecoder::DescriptorFilter &filter : {ReportDecoder::DescriptorFilter{}, axes}) {
        ReportDecoder decoder;
        try {
            decoder = ReportDecoder::fromDescriptor(parsed, filter);
        } catch (const InputError &) {
            continue;
        }
        check(decoder.channelCount() <= limits::kMaxDeviceChannels, "a decoder with more channels than the limit");
        const QStringList names = decoder.channelNames();
        check(QSet<QString>(names.begin(), names.end()).size() == names.size(), "two channels of one name");

        std::vector<double> out(decoder.channelCount(), 0.0);
        std::set<int> ids;
        for (const ChannelLayout &c : decoder.channels())
            ids.insert(c.reportId);
        // Synthesised: for each report, exactly its length, one byte short,
        // and one longer, filled with the reports bytes (or the descriptor).
        const std::uint8_t *fill = reportsSize ? reports : descriptor;
        const std::size_t fillSize = reportsSize ? reportsSize : descriptorSize;
        for (int id : ids) {
            const std::size_t length = decoder.requiredLength(id);
            check(length <= limits::kMaxReportBytes, "a report longer than the limit");
            std::vector<std::uint8_t> report(length + 1);
            for (std::size_t i = 0; i < report.size(); ++i)
                report[i] = fillSize ? fill[i % fillSize] : std::uint8_t(0xFF);
            if (id >= 0 && !report.empty())
                report[0] = std::uint8_t(id);
            if (length > 0) {
                std::vector<std::uint8_t> shortReport(report.begin(), report.begin() + std::ptrdiff_t(length - 1));
                const auto r = decoder.decode(shortReport.data(), shortReport.size(), out.data());
                check(r != ReportDecoder::Result::Decoded, "decoded a report one byte short");
            }
            decodeCopy(decoder, report.data(), length, out);
            decodeCopy(decoder, report.data(), report.size(), out);
        }
        // From the input: the reports bytes whole, then as a sequence of
        // reports each preceded by its length.
        decodeCopy(decoder, reports, reportsSize, out);
        for (std::size_t pos = 0; pos < reportsSize;) {
            const std::size_t length = std::min<std::size_t>(reports[pos], reportsSize - pos - 1);
            decodeCopy(decoder, reports + pos + 1, length, out);
            pos += 1 + length;
        }
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    exercise(data, size, nullptr, 0);
    if (size >= 2) {
        const std::size_t reports = std::min<std::size_t>(data[size - 1], size - 1);
        const std::size_t descriptor = size - 1 - reports;
        exercise(data, descriptor, data + descriptor, reports);
    }
    return 0;
}
