// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

// The report descriptor parser, the decoder and every shipped profile against
// recorded byte arrays; malformed descriptors and profiles.

#include <device_profile.h>
#include <input_error.h>
#include <input_limits.h>
#include <report_decoder.h>
#include <report_descriptor_parser.h>

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QRegularExpression>
#include <QSet>
#include <QTemporaryDir>
#include <QTest>

#include <vector>

using namespace motiondex;

namespace {

using Bytes = std::vector<std::uint8_t>;

// A DIY flex-sensor glove as an Arduino HID joystick: report id 3, five
// 10-bit bend axes (X Y Z Rx Ry, logical 0..1023) padded to 64 bits, then
// 4 buttons and 4 bits of padding.
const Bytes DiyGloveDescriptor = {
    0x05, 0x01, 0x09, 0x04, 0xA1, 0x01, // Generic Desktop / Joystick / Application
    0x85, 0x03,                         // Report ID 3
    0xA1, 0x00,                         // Physical
    0x05, 0x01, 0x09, 0x30, 0x09, 0x31, 0x09, 0x32, 0x09, 0x33, 0x09, 0x34, 0x15, 0x00, 0x26, 0xFF,
    0x03,                               // logical 0..1023
    0x75, 0x0A, 0x95, 0x05, 0x81, 0x02, // 5 x 10 bits, Input (Data,Var,Abs)
    0x75, 0x0E, 0x95, 0x01, 0x81, 0x03, // 14 bits padding (Cnst)
    0xC0,
    0xA4,                                                                                           // Push
    0x05, 0x09, 0x19, 0x01, 0x29, 0x04, 0x15, 0x00, 0x25, 0x01, 0x75, 0x01, 0x95, 0x04, 0x81, 0x02, // buttons 1-4
    0xB4,                                                                                           // Pop
    0x75, 0x04, 0x95, 0x01, 0x81, 0x03,                                                             // padding
    0x09, 0x01, 0x75, 0x08, 0x95, 0x02, 0xB1, 0x02, // a feature report (not channels)
    0xC0,
};

// A gamepad without report ids whose maximum is written the sloppy way
// (0x25 0xFF meaning 255), with signed 8-bit hat-less sticks.
const Bytes SloppyGamepadDescriptor = {
    0x05, 0x01, 0x09, 0x05, 0xA1, 0x01, 0x09, 0x30, 0x09, 0x31, 0x15, 0x00, 0x25, 0xFF, 0x75, 0x08, 0x95,
    0x02, 0x81, 0x02,                                                                   // X Y 0..255
    0x09, 0x32, 0x09, 0x35, 0x15, 0x81, 0x25, 0x7F, 0x75, 0x08, 0x95, 0x02, 0x81, 0x02, // Z Rz -127..127
    0x05, 0x09, 0x19, 0x01, 0x29, 0x08, 0x15, 0x00, 0x25, 0x01, 0x75, 0x01, 0x95, 0x08, 0x81, 0x02, 0xC0,
};

Bytes packLittle(const std::vector<std::pair<std::uint32_t, int>> &values, std::size_t bytes, std::uint8_t id)
{
    Bytes out(bytes, 0);
    std::size_t bit = 0;
    if (id) {
        out[0] = id;
        bit = 8;
    }
    for (const auto &[value, bits] : values) {
        for (int b = 0; b < bits; ++b, ++bit)
            if ((value >> b) & 1)
                out[bit / 8] |= std::uint8_t(1u << (bit % 8));
    }
    return out;
}

std::vector<double> decodeAll(const ReportDecoder &decoder, const Bytes &report,
                              ReportDecoder::Result expected = ReportDecoder::Result::Decoded)
{
    std::vector<double> out(decoder.channelCount(), -999);
    const auto result = decoder.decode(report.data(), report.size(), out.data());
    if (result != expected)
        qWarning("decode result %d, expected %d", int(result), int(expected));
    return out;
}

// libp5glove's own unpacking (ezrec/libp5glove p5glove.c, unpack_sample),
// transcribed as the reference the profile must agree with.
void p5Reference(const Bytes &d, int finger[5], int &buttons)
{
    finger[0] = d[1] >> 2;
    finger[1] = ((d[1] & 0x3) << 4) | (d[2] >> 4);
    finger[2] = ((d[2] & 0xF) << 2) | (d[3] >> 6);
    finger[3] = d[3] & 0x3F;
    finger[4] = d[4] >> 2;
    buttons = d[5] >> 4;
}

// A descriptor built by hand: `count` one-bit variable inputs, all Button 1.
ReportDescriptor buttonDescriptor(std::uint32_t count)
{
    ReportDescriptor d;
    ReportField field;
    field.bitSize = 1;
    field.count = count;
    field.usagePage = 0x09; // buttons
    field.usages.assign(field.count, 0x090001);
    field.logicalMaximum = 1;
    field.flags = 0x2;
    d.fields.push_back(field);
    return d;
}

} // namespace

class TestReportParser : public QObject
{
    Q_OBJECT

private slots:
    void parsesJoystickDescriptor()
    {
        const ReportDescriptor d = ReportDescriptorParser::parse(DiyGloveDescriptor.data(), DiyGloveDescriptor.size());
        QVERIFY(d.usesReportIds);
        QCOMPARE(d.applicationUsagePage, 1);
        QCOMPARE(d.applicationUsage, 4);
        const std::vector<ReportField> inputs = d.inputFields();
        QCOMPARE(inputs.size(), std::size_t(4));
        QCOMPARE(inputs[0].reportId, 3);
        QCOMPARE(inputs[0].bitSize, 10u);
        QCOMPARE(inputs[0].count, 5u);
        QCOMPARE(inputs[0].logicalMaximum, 1023);
        QCOMPARE(inputs[0].usages, (std::vector<std::uint32_t>{0x30, 0x31, 0x32, 0x33, 0x34}));
        QVERIFY(inputs[1].isConstant());
        QCOMPARE(inputs[2].bitOffset, 64u);
        QCOMPARE(inputs[2].usagePage, 9);
        QCOMPARE(inputs[2].usages, (std::vector<std::uint32_t>{1, 2, 3, 4}));
        // Pop restored Report Size 14 / Count 1 from before the Push... then
        // the padding set its own size; the logical range went back to 0..1023.
        QCOMPARE(inputs[3].bitSize, 4u);
        QCOMPARE(inputs[3].logicalMaximum, 1023);
        QCOMPARE(d.inputReportBits.at(3), 72u);
        QCOMPARE(d.fields.back().kind, ReportField::Kind::Feature);
    }

    void decodesDescriptorChannels()
    {
        const ReportDescriptor d = ReportDescriptorParser::parse(DiyGloveDescriptor.data(), DiyGloveDescriptor.size());
        const ReportDecoder decoder = ReportDecoder::fromDescriptor(d);
        QCOMPARE(decoder.channelNames(),
                 (QStringList{"X", "Y", "Z", "Rx", "Ry", "Button 1", "Button 2", "Button 3", "Button 4"}));
        // Recorded report: bends 0, 512, 1023, 100, 777; buttons 1 and 3.
        const Bytes report = {0x03, 0x00, 0x00, 0xF8, 0x3F, 0x19, 0x09, 0x03, 0x00, 0x05};
        QCOMPARE(report,
                 packLittle({{0, 10}, {512, 10}, {1023, 10}, {100, 10}, {777, 10}, {0, 14}, {0b0101, 4}}, 10, 3));
        QCOMPARE(decodeAll(decoder, report), (std::vector<double>{0, 512, 1023, 100, 777, 1, 0, 1, 0}));
        QCOMPARE(decoder.channels()[0].rangeMaximum, 1023.0);
        QCOMPARE(decoder.requiredLength(3), std::size_t(10));
    }

    void shortAndForeignReportsAreRejectedSafely()
    {
        const ReportDecoder decoder = ReportDecoder::fromDescriptor(
            ReportDescriptorParser::parse(DiyGloveDescriptor.data(), DiyGloveDescriptor.size()));
        std::vector<double> out(decoder.channelCount(), 42.0);
        for (std::size_t n = 0; n < 10; ++n) {
            // Heap copies of exactly n bytes: ASan/valgrind would flag any overread.
            std::vector<std::uint8_t> shortReport(n, 0xFF);
            if (n > 0)
                shortReport[0] = 3;
            QCOMPARE(decoder.decode(shortReport.data(), n, out.data()), ReportDecoder::Result::ShortReport);
        }
        const Bytes other = {0x07, 1, 2, 3, 4, 5, 6, 7, 8, 9};
        QCOMPARE(decoder.decode(other.data(), other.size(), out.data()), ReportDecoder::Result::OtherReport);
        QCOMPARE(out, std::vector<double>(decoder.channelCount(), 42.0));
    }

    void sloppyLogicalMaximumAndSignedFields()
    {
        const ReportDescriptor d = ReportDescriptorParser::parse(SloppyGamepadDescriptor.data(),
                                                                 SloppyGamepadDescriptor.size());
        QVERIFY(!d.usesReportIds);
        QCOMPARE(d.inputFields()[0].logicalMaximum, 255);
        QCOMPARE(d.inputFields()[1].logicalMinimum, -127);
        const ReportDecoder decoder = ReportDecoder::fromDescriptor(d);
        const Bytes report = {0xFF, 0x80, 0x81, 0x7F, 0b10000001};
        const std::vector<double> v = decodeAll(decoder, report);
        QCOMPARE(v[0], 255.0);
        QCOMPARE(v[1], 128.0);
        QCOMPARE(v[2], -127.0);
        QCOMPARE(v[3], 127.0);
        QCOMPARE(v[4], 1.0);
        QCOMPARE(v[11], 1.0);
    }

    // Issue 13: a 30-byte descriptor declaring 32,768 inputs of one usage took
    // 104 s to name its channels (each name searched every earlier suffix).
    // Such a descriptor is now refused (below); names stay distinct and linear
    // up to the limit of channels.
    void manySameNamedInputsGetDistinctNames()
    {
        const ReportDescriptor d = buttonDescriptor(std::uint32_t(limits::kMaxDeviceChannels));
        const QStringList names = ReportDecoder::fromDescriptor(d).channelNames();
        QCOMPARE(names.size(), qsizetype(limits::kMaxDeviceChannels));
        QCOMPARE(QSet<QString>(names.begin(), names.end()).size(), names.size());
        QCOMPARE(names[1], names[0] + QStringLiteral(" (2)"));
        QCOMPARE(names.back(), names[0] + QStringLiteral(" (%1)").arg(limits::kMaxDeviceChannels));
    }

    // Hostile-input issue: a descriptor built by hand (not by the parser) with
    // 32,768 inputs made 32,768 channels; the decoder counts them before
    // allocating any.
    void decoderRefusesMoreChannelsThanTheLimit()
    {
        try {
            ReportDecoder::fromDescriptor(buttonDescriptor(32768));
            QFAIL("no error");
        } catch (const InputError &e) {
            QVERIFY2(QString::fromStdString(e.reason()).contains(QLatin1String("32768")), e.what());
            QVERIFY2(QString::fromStdString(e.reason()).contains(QLatin1String("1024")), e.what());
        }
        std::vector<ChannelLayout> layouts(limits::kMaxDeviceChannels + 1);
        for (std::size_t i = 0; i < layouts.size(); ++i)
            layouts[i].name = QString::number(i);
        QVERIFY_THROWS_EXCEPTION(InputError, (void)ReportDecoder(layouts));
        layouts.pop_back();
        QCOMPARE(ReportDecoder(layouts).channelCount(), limits::kMaxDeviceChannels);
    }

    // Hostile-input issue: a channel past the bytes HidGloveSource reads could
    // never be decoded, and a byte offset near 2^32 plus a bit offset of 8 or
    // more wrapped round to byte 0 and was accepted.
    void decoderRefusesChannelsPastTheReport()
    {
        ChannelLayout c;
        c.name = QStringLiteral("a");
        c.byteOffset = std::uint32_t(limits::kMaxReportBytes) - 1;
        c.bitSize = 16;
        QVERIFY_THROWS_EXCEPTION(InputError, (void)ReportDecoder({c}));
        c.bitSize = 8;
        QCOMPARE(ReportDecoder({c}).requiredLength(), limits::kMaxReportBytes);
        c.byteOffset = 0xFFFFFFFFu;
        c.bitOffset = 8;
        QVERIFY_THROWS_EXCEPTION(InputError, (void)ReportDecoder({c}));
    }

    // Hostile-input issue: 29 bytes declaring 8 Input items of 4,096 one-bit
    // buttons (32,768 channels in a 4,096-byte report) parsed, and the decoder
    // then made 32,768 channels. Refused at the first Input item that passes
    // the limit, before any channel exists.
    void tinyDescriptorWithThousandsOfInputsIsRefused()
    {
        const Bytes d = {
            0x05, 0x09,                                     // Usage Page (Button)
            0x09, 0x01,                                     // Usage (Button 1)
            0x15, 0x00,                                     // Logical Minimum 0
            0x25, 0x01,                                     // Logical Maximum 1
            0x75, 0x01,                                     // Report Size 1
            0x96, 0x00, 0x10,                               // Report Count 4096
            0x81, 0x02, 0x81, 0x02, 0x81, 0x02, 0x81, 0x02, // 8 x Input (Data,Var,Abs)
            0x81, 0x02, 0x81, 0x02, 0x81, 0x02, 0x81, 0x02,
        };
        QCOMPARE(d.size(), std::size_t(29));
        QElapsedTimer timer;
        timer.start();
        try {
            ReportDescriptorParser::parse(d.data(), d.size(),
                                          QStringLiteral("/sys/class/hidraw/hidraw9/device/report_descriptor"));
            QFAIL("no error");
        } catch (const InputError &e) {
            QCOMPARE(QString::fromStdString(e.file()),
                     QStringLiteral("/sys/class/hidraw/hidraw9/device/report_descriptor"));
            QCOMPARE(QString::fromStdString(e.where()), QStringLiteral("byte 13"));
            QVERIFY2(QString::fromStdString(e.reason()).contains(QLatin1String("4096")), e.what());
            QVERIFY2(QString::fromStdString(e.reason()).contains(QLatin1String("limit of 1024")), e.what());
        }
        QVERIFY(timer.elapsed() < 1000);
    }

    // The boundary: 1024 inputs are a device; one more is refused, naming the
    // item that made it 1025.
    void inputChannelLimitBoundary()
    {
        // Buttons 1..1024 as 1024 one-bit inputs (128 bytes, no report id).
        Bytes d = {0x05, 0x09, 0x19, 0x01, 0x2A, 0x00, 0x04, 0x15, 0x00,
                   0x25, 0x01, 0x75, 0x01, 0x96, 0x00, 0x04, 0x81, 0x02};
        const ReportDescriptor accepted = ReportDescriptorParser::parse(d.data(), d.size());
        const ReportDecoder decoder = ReportDecoder::fromDescriptor(accepted);
        QCOMPARE(decoder.channelCount(), std::size_t(1024));
        QCOMPARE(decoder.channelNames().back(), QStringLiteral("Button 1024"));
        QCOMPARE(decoder.requiredLength(), std::size_t(128));
        Bytes report(128, 0);
        report[127] = 0x80;
        const std::vector<double> v = decodeAll(decoder, report);
        QCOMPARE(v[1023], 1.0);
        QCOMPARE(v[1022], 0.0);

        const std::size_t second = d.size();
        d.insert(d.end(), {0x95, 0x01, 0x81, 0x02}); // one more button
        try {
            ReportDescriptorParser::parse(d.data(), d.size());
            QFAIL("no error");
        } catch (const InputError &e) {
            QCOMPARE(QString::fromStdString(e.where()), QStringLiteral("byte %1").arg(second + 2));
            QVERIFY2(QString::fromStdString(e.reason()).contains(QLatin1String("1025")), e.what());
            QVERIFY2(QString::fromStdString(e.reason()).contains(QLatin1String("limit of 1024")), e.what());
        }
        // Constant (padding) and array inputs are not channels.
        const Bytes padded = {0x75, 0x01, 0x96, 0x00, 0x10, 0x81, 0x03, 0x05, 0x07, 0x19,
                              0x00, 0x29, 0xFF, 0x75, 0x08, 0x95, 0x06, 0x81, 0x00};
        QCOMPARE(ReportDescriptorParser::parse(padded.data(), padded.size()).fields.size(), std::size_t(2));
    }

    // Hostile-input issue: an input report of 4,096 payload bytes plus its id
    // byte was accepted, but HidGloveSource reads at most kMaxReportBytes, so
    // every report came back short.
    void inputReportsLongerThanTheReadAreRefused()
    {
        // Report ID 1, 4096 constant bytes: 4097 bytes with the id.
        const Bytes withId = {0x85, 0x01, 0x75, 0x08, 0x96, 0x00, 0x10, 0x81, 0x03};
        try {
            ReportDescriptorParser::parse(withId.data(), withId.size(), QStringLiteral("fake"));
            QFAIL("no error");
        } catch (const InputError &e) {
            QCOMPARE(QString::fromStdString(e.where()), QStringLiteral("byte 7"));
            QVERIFY2(QString::fromStdString(e.reason()).contains(QLatin1String("4097")), e.what());
            QVERIFY2(QString::fromStdString(e.reason()).contains(QLatin1String("limit of 4096")), e.what());
        }
        // Without an id, 4096 bytes is exactly the limit.
        const Bytes noId(withId.begin() + 2, withId.end());
        QCOMPARE(ReportDescriptorParser::parse(noId.data(), noId.size()).inputReportBits.at(0), 4096u * 8);
        // With an id, 4095 payload bytes are.
        const Bytes id4095 = {0x85, 0x01, 0x75, 0x08, 0x96, 0xFF, 0x0F, 0x81, 0x03};
        QCOMPARE(ReportDescriptorParser::parse(id4095.data(), id4095.size()).inputReportBits.at(1), 4095u * 8);
    }

    // Hostile-input issue: nesting cost nothing to declare and was unbounded;
    // real descriptors nest a handful deep.
    void deepCollectionsAreRefused()
    {
        Bytes d;
        for (int i = 0; i < 64; ++i)
            d.insert(d.end(), {0xA1, 0x00});
        for (int i = 0; i < 64; ++i)
            d.push_back(0xC0);
        QCOMPARE(ReportDescriptorParser::parse(d.data(), d.size()).fields.size(), std::size_t(0));
        d.insert(d.begin(), {0xA1, 0x00});
        d.push_back(0xC0);
        try {
            ReportDescriptorParser::parse(d.data(), d.size());
            QFAIL("no error");
        } catch (const InputError &e) {
            QCOMPARE(QString::fromStdString(e.where()), QStringLiteral("byte 128"));
            QVERIFY2(QString::fromStdString(e.reason()).contains(QLatin1String("64")), e.what());
        }
    }

    // Hostile-input issue: every (kind, report id) had its own 4,096-byte
    // budget, so 2 bytes per extra report id added 4,095 stored usages (255 ids
    // of feature reports: a million usages from ~600 bytes). All fields share
    // one budget of elements.
    void storedUsagesAreBoundedAcrossReports()
    {
        Bytes d = {0x06, 0x00, 0xFF, 0x75, 0x08, 0x96, 0xFF, 0x0F}; // vendor page, 4095 x 8 bits
        for (std::uint8_t id = 1; id <= 64; ++id)
            d.insert(d.end(), {0x85, id, 0x09, 0x01, 0xB1, 0x02}); // Report ID n, Usage 1, Feature (Data,Var)
        try {
            ReportDescriptorParser::parse(d.data(), d.size());
            QFAIL("no error");
        } catch (const InputError &e) {
            QVERIFY2(QString::fromStdString(e.reason()).contains(QLatin1String("elements")), e.what());
        }
    }

    // Hostile-input issue: every byte can be a main item (one ReportField), so
    // memory grew with the descriptor whatever its length; HID descriptors are
    // at most 65,535 bytes (their length is a 16-bit field).
    void oversizedDescriptorsAreRefused()
    {
        Bytes d;
        while (d.size() <= 65535) { // long items of 255 ignored bytes
            d.insert(d.end(), {0xFE, 0xFF, 0x00});
            d.insert(d.end(), 255, 0x00);
        }
        try {
            ReportDescriptorParser::parse(d.data(), d.size());
            QFAIL("no error");
        } catch (const InputError &e) {
            QVERIFY2(QString::fromStdString(e.reason()).contains(QLatin1String("65535")), e.what());
        }
    }

    // Usage Minimum 0 .. Maximum 2^32 - 1 gives one usage per element, never
    // 2^32 of them.
    void hugeUsageRangesStayBounded()
    {
        const Bytes d = {0x1B, 0x00, 0x00, 0x00, 0x00, 0x2B, 0xFF, 0xFF, 0xFF,
                         0xFF, 0x75, 0x01, 0x96, 0x00, 0x04, 0x81, 0x02, // 1024 variable inputs
                         0x1B, 0x00, 0x00, 0x00, 0x00, 0x2B, 0xFF, 0xFF, 0xFF,
                         0xFF, 0x75, 0x08, 0x95, 0x01, 0x81, 0x00}; // one array input
        const ReportDescriptor r = ReportDescriptorParser::parse(d.data(), d.size());
        QCOMPARE(r.fields.size(), std::size_t(2));
        QCOMPARE(r.fields[0].usages.size(), std::size_t(1024));
        QVERIFY(r.fields[1].usages.size() <= 4096);
    }

    void malformedDescriptorsNameTheByte_data()
    {
        QTest::addColumn<QByteArray>("descriptor");
        QTest::addColumn<QString>("where");
        QTest::addColumn<QString>("reason");
        QTest::newRow("truncated item") << QByteArray("\x05\x01\x09\x04\xA1\x01\x26\xFF", 8) << "byte 6"
                                        << "data bytes";
        QTest::newRow("unclosed collection") << QByteArray("\x05\x01\xA1\x01", 4) << "byte 4"
                                             << "not closed";
        QTest::newRow("stray end collection") << QByteArray("\x05\x01\xC0", 3) << "byte 2"
                                              << "End Collection";
        QTest::newRow("pop without push") << QByteArray("\x05\x01\xB4", 3) << "byte 2"
                                          << "Pop";
        QTest::newRow("report id 0") << QByteArray("\x85\x00", 2) << "byte 0"
                                     << "Report ID";
        QTest::newRow("huge count") << QByteArray("\x75\x08\x96\xFF\xFF\x81\x02", 7) << "byte 5"
                                    << "Report Count";
        QTest::newRow("count 2^32 - 1") << QByteArray("\x75\x01\x97\xFF\xFF\xFF\xFF\x81\x02", 9) << "byte 7"
                                        << "Report Count";
        QTest::newRow("size 2^32 - 1 padding") << QByteArray("\x77\xFF\xFF\xFF\xFF\x96\x00\x10\x81\x03", 10) << "byte 8"
                                               << "limit of 4096";
        QTest::newRow("push too deep") << QByteArray(65, '\xA4') << "byte 64"
                                       << "Push";
        QTest::newRow("usage max below min") << QByteArray("\x19\x05\x29\x01\x75\x01\x95\x01\x81\x02", 10) << "byte 8"
                                             << "Usage Maximum";
        QTest::newRow("long item cut") << QByteArray("\xFE\x10\x00\x01", 4) << "byte 0"
                                       << "long item";
        QTest::newRow("reserved type") << QByteArray("\x0C", 1) << "byte 0"
                                       << "reserved";
    }

    void malformedDescriptorsNameTheByte()
    {
        QFETCH(QByteArray, descriptor);
        QFETCH(QString, where);
        QFETCH(QString, reason);
        try {
            ReportDescriptorParser::parse(descriptor,
                                          QStringLiteral("/sys/class/hidraw/hidraw9/device/report_descriptor"));
            QFAIL("no error");
        } catch (const InputError &e) {
            QCOMPARE(QString::fromStdString(e.where()), where);
            QVERIFY2(QString::fromStdString(e.reason()).contains(reason), e.what());
            QVERIFY(QString::fromStdString(e.what()).startsWith(QLatin1String("/sys/class/hidraw/hidraw9")));
        }
    }

    void p5ProfileAgreesWithLibp5glove()
    {
        const DeviceProfile profile = DeviceProfile::load(QStringLiteral(":/motiondex/devices/p5-glove.json"));
        QCOMPARE(profile.vendorId.value(), 0x0d7f);
        QCOMPARE(profile.productId.value(), 0x0100);
        QVERIFY(profile.documentation.contains(QLatin1String("libp5glove")));
        const ReportDecoder decoder = profile.makeDecoder(nullptr);
        QCOMPARE(decoder.channelCount(), std::size_t(8));
        // Recorded-style 24-byte reports: id 1, fingers, buttons, IR slots.
        const std::vector<Bytes> reports = {
            {0x01, 0x29, 0x47, 0xA3, 0xFC, 0x5F, 0xF8, 0x12, 0x34, 0x56, 0x78, 0x9A,
             0xBC, 0xDE, 0xF0, 0x11, 0x22, 0x33, 0x44, 0x55, 0x66, 0x77, 0x88, 0x99},
            {0x01, 0x00, 0x00, 0x00, 0x00, 0x0F, 0xFF, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0},
            {0x01, 0xFF, 0xFF, 0xFF, 0xFC, 0xAF, 0xFF, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17},
        };
        for (const Bytes &r : reports) {
            int finger[5];
            int buttons;
            p5Reference(r, finger, buttons);
            const std::vector<double> v = decodeAll(decoder, r);
            for (int i = 0; i < 5; ++i)
                QCOMPARE(v[i], double(finger[i]));
            QCOMPARE(v[5], double((buttons >> 0) & 1));
            QCOMPARE(v[6], double((buttons >> 1) & 1));
            QCOMPARE(v[7], double((buttons >> 2) & 1));
        }
        // First report by hand: 0x29 0x47 0xA3 0xFC = 001010 010100 011110 100011 111111..,
        // buttons 0x5F >> 4 = A|C.
        QCOMPARE(decodeAll(decoder, reports[0]), (std::vector<double>{10, 20, 30, 35, 63, 1, 0, 1}));
        const Bytes wrongId = {0x0C, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23};
        std::vector<double> out(8);
        QCOMPARE(decoder.decode(wrongId.data(), wrongId.size(), out.data()), ReportDecoder::Result::OtherReport);
        QCOMPARE(decoder.decode(reports[0].data(), 5, out.data()), ReportDecoder::Result::ShortReport);
    }

    void genericJoystickProfileTakesAxesOnly()
    {
        const DeviceProfileLibrary library = DeviceProfileLibrary::standard();
        QVERIFY2(library.errors().isEmpty(), qPrintable(library.errors().join('\n')));
        const ReportDescriptor d = ReportDescriptorParser::parse(DiyGloveDescriptor.data(), DiyGloveDescriptor.size());
        HidDeviceInfo info;
        info.vendorId = 0x2341;
        info.productId = 0x8036;
        const DeviceProfile *profile = library.bestMatch(info, &d);
        QVERIFY(profile);
        QCOMPARE(profile->name, QStringLiteral("Generic HID joystick / gamepad"));
        const ReportDecoder decoder = profile->makeDecoder(&d);
        QCOMPARE(decoder.channelNames(), (QStringList{"X", "Y", "Z", "Rx", "Ry"}));
        const Bytes report = packLittle({{1, 10}, {2, 10}, {3, 10}, {4, 10}, {1000, 10}, {0, 14}, {0xF, 4}}, 10, 3);
        QCOMPARE(decodeAll(decoder, report), (std::vector<double>{1, 2, 3, 4, 1000}));

        // A VID:PID profile beats the generic one; a vendor-defined device
        // matches nothing (and is then decoded from its descriptor).
        info.vendorId = 0x0d7f;
        info.productId = 0x0100;
        QCOMPARE(library.bestMatch(info, &d)->name, QStringLiteral("Essential Reality P5 Glove"));
        info.vendorId = 0x1234;
        ReportDescriptor vendor = d;
        vendor.applicationUsagePage = 0xFF00;
        QVERIFY(!library.bestMatch(info, &vendor));
    }

    void profileFieldTypes()
    {
        const QByteArray json = R"({
            "name": "test", "match": {"vendorId": 4660, "productId": "0x5678"}, "reportId": 2,
            "channels": [
                {"name": "s12", "byte": 1, "bit": 4, "bits": 12, "signed": true},
                {"name": "be16", "byte": 3, "bits": 16, "endian": "big", "scale": 0.5, "offset": -10},
                {"name": "f", "byte": 5, "bits": 32, "type": "float32"}
            ]})";
        const DeviceProfile p = DeviceProfile::fromJson(json, QStringLiteral("test.json"));
        const ReportDecoder decoder = p.makeDecoder(nullptr);
        Bytes r = {0x02, 0x0A, 0x80, 0x01, 0x02, 0, 0, 0, 0};
        const float f = -2.5f;
        std::memcpy(r.data() + 5, &f, 4);
        // s12 = bits 12..23 little-endian = 0x800 -> -2048; be16 = 0x0102 = 258 -> 119.
        QCOMPARE(decodeAll(decoder, r), (std::vector<double>{-2048, 119, -2.5}));
        QCOMPARE(p.channels[0].rangeMinimum, -2048.0);
    }

    void badProfilesNameFileAndField_data()
    {
        QTest::addColumn<QByteArray>("json");
        QTest::addColumn<QString>("where");
        const QByteArray head = R"("name": "x", "match": {"vendorId": 1, "productId": 2})";
        QTest::newRow("syntax") << QByteArray("{\"name\": }") << "byte 10";
        QTest::newRow("no name") << QByteArray(R"({"match": {"vendorId": 1, "productId": 2}, "channels": []})")
                                 << "field name";
        QTest::newRow("no match") << QByteArray(R"({"name": "x", "channels": [{"name": "a", "byte": 0, "bits": 8}]})")
                                  << "field match";
        QTest::newRow("half match") << QByteArray(R"({"name": "x", "match": {"vendorId": 1}})") << "field match";
        QTest::newRow("no channels") << "{" + head + "}"
                                     << "field channels";
        QTest::newRow("bits")
            << "{" + head
                   + R"(, "channels": [{"name": "a", "byte": 0, "bits": 8}, {"name": "b", "byte": 1, "bits": 33}]})"
            << "field channels[1].bits";
        QTest::newRow("endian") << "{" + head
                                       + R"(, "channels": [{"name": "a", "byte": 0, "bits": 8, "endian": "middle"}]})"
                                << "field channels[0].endian";
        QTest::newRow("byte type") << "{" + head + R"(, "channels": [{"name": "a", "byte": "zero", "bits": 8}]})"
                                   << "field channels[0].byte";
        QTest::newRow("vid range") << QByteArray(R"({"name": "x", "match": {"vendorId": 70000, "productId": 2}})")
                                   << "field match.vendorId";
        // Issue 13: these loaded. A channel ending past the 4,096 bytes read,
        // a scale that overflows, two channels of one name, 200,000 channels.
        QTest::newRow("past the report") << "{" + head + R"(, "channels": [{"name": "a", "byte": 4095, "bits": 16}]})"
                                         << "field channels[0].byte";
        QTest::newRow("scale overflows")
            << "{" + head + R"(, "channels": [{"name": "a", "byte": 0, "bits": 8, "scale": 1e308}]})"
            << "field channels[0].scale";
        QTest::newRow("duplicate name")
            << "{" + head
                   + R"(, "channels": [{"name": "a", "byte": 0, "bits": 8}, {"name": "a", "byte": 1, "bits": 8}]})"
            << "field channels[1].name";
        // (2,000 channels: 200,000 would now be refused by size, 7 MB.)
        QByteArray many = "{" + head + R"(, "channels": [)";
        for (int i = 0; i < 2000; ++i)
            many += QByteArray(i ? "," : "") + "{\"name\": \"c" + QByteArray::number(i)
                    + "\", \"byte\": 0, \"bits\": 8}";
        QTest::newRow("2000 channels") << many + "]}"
                                       << "field channels";
        // Issue 13: 1e30 was cast to qint64 (undefined) before the range check.
        QTest::newRow("vid beyond qint64")
            << QByteArray(R"({"name": "x", "match": {"vendorId": 1e30, "productId": 2}})") << "field match.vendorId";
        // Hostile-input issue: the usage and include lists were unbounded (the
        // include list is searched for every channel of a descriptor), and
        // names of any length became channel and take attribute names.
        QByteArray usages = R"({"name": "x", "match": {"usagePage": 1, "usages": [4)";
        for (int i = 0; i < 1000; ++i)
            usages += ",5";
        QTest::newRow("1000 usages") << usages + "]}}"
                                     << "field match.usages";
        QByteArray include =
            R"({"name": "x", "match": {"usagePage": 1, "usages": [4]}, "layout": "descriptor", "include": [)";
        for (int i = 0; i < 1000; ++i)
            include += QByteArray(i ? "," : "") + R"({"usagePage": 1, "usageMin": 48, "usageMax": 56})";
        QTest::newRow("1000 includes") << include + "]}"
                                       << "field include";
        const QByteArray longName(2000, 'n');
        // (Built by replace(): moc misreads a raw string that ends in a quote.)
        QTest::newRow("long channel name")
            << QByteArray("{" + head + R"(, "channels": [{"name": "NAME", "byte": 0, "bits": 8}]})")
                   .replace("NAME", longName)
            << "field channels[0].name";
        QTest::newRow("long profile name")
            << QByteArray(R"({"name": "NAME", "match": {"vendorId": 1, "productId": 2}})").replace("NAME", longName)
            << "field name";
        QTest::newRow("layout") << "{" + head + R"(, "layout": "magic"})"
                                << "field layout";
        QTest::newRow("float bits")
            << "{" + head + R"(, "channels": [{"name": "a", "byte": 0, "bits": 16, "type": "float32"}]})"
            << "field channels[0].bits";
    }

    void badProfilesNameFileAndField()
    {
        QFETCH(QByteArray, json);
        QFETCH(QString, where);
        try {
            DeviceProfile::fromJson(json, QStringLiteral("/home/u/.local/share/MotionDex/devices/mine.json"));
            QFAIL("no error");
        } catch (const InputError &e) {
            QCOMPARE(QString::fromStdString(e.where()), where);
            QCOMPARE(QString::fromStdString(e.file()),
                     QStringLiteral("/home/u/.local/share/MotionDex/devices/mine.json"));
        }
    }

    // Hostile-input issue: load() read a profile file whole, whatever its
    // size (a profile folder is the user's, and any *.json in it is read).
    void oversizedProfileFilesAreRefused()
    {
        QTemporaryDir dir;
        QFile big(dir.filePath(QStringLiteral("big.json")));
        QVERIFY(big.open(QIODevice::WriteOnly));
        big.write(
            R"({"name": "big", "match": {"vendorId": 1, "productId": 2}, "channels": [{"name": "a", "byte": 0, "bits": 8}]})");
        big.write(QByteArray(2 << 20, ' '));
        big.close();
        try {
            DeviceProfile::load(big.fileName());
            QFAIL("no error");
        } catch (const InputError &e) {
            QCOMPARE(QString::fromStdString(e.file()), big.fileName());
            QVERIFY2(QString::fromStdString(e.reason()).contains(QLatin1String("limit")), e.what());
        }
        // From bytes too: issue 13's 200,000 channels are 7 MB.
        QByteArray many = R"({"name": "x", "match": {"vendorId": 1, "productId": 2}, "channels": [)";
        for (int i = 0; i < 200000; ++i)
            many += QByteArray(i ? "," : "") + "{\"name\": \"c" + QByteArray::number(i)
                    + "\", \"byte\": 0, \"bits\": 8}";
        try {
            DeviceProfile::fromJson(many + "]}", QStringLiteral("many.json"));
            QFAIL("no error");
        } catch (const InputError &e) {
            QCOMPARE(QString::fromStdString(e.where()), QStringLiteral("size"));
        }
    }

    // Issue 13: the rule granted every hidraw node of five hobbyist vendors,
    // keyboards included. Every rule names a vendor and a product, and each
    // pair is a shipped profile's or the uhid test device's (1209:4d44).
    void udevRuleGrantsOnlyProfiledDevices()
    {
        QFile rules(QStringLiteral(MOTIONDEX_UDEV_RULES));
        QVERIFY2(rules.open(QIODevice::ReadOnly | QIODevice::Text), MOTIONDEX_UDEV_RULES);
        QSet<QString> known{QStringLiteral("1209:4d44")};
        for (const QString &name : QDir(QStringLiteral(":/motiondex/devices")).entryList({QStringLiteral("*.json")})) {
            const DeviceProfile p = DeviceProfile::load(QStringLiteral(":/motiondex/devices/") + name);
            if (p.vendorId && p.productId)
                known.insert(QStringLiteral("%1:%2")
                                 .arg(*p.vendorId, 4, 16, QLatin1Char('0'))
                                 .arg(*p.productId, 4, 16, QLatin1Char('0')));
        }
        const QRegularExpression vendor(QStringLiteral(R"re(ATTRS\{idVendor\}=="([0-9a-f]{4})")re"));
        const QRegularExpression product(QStringLiteral(R"re(ATTRS\{idProduct\}=="([0-9a-f]{4})")re"));
        int ruleLines = 0;
        for (const QString &line : QString::fromUtf8(rules.readAll()).split(QLatin1Char('\n'))) {
            if (line.trimmed().isEmpty() || line.trimmed().startsWith(QLatin1Char('#')))
                continue;
            ++ruleLines;
            const auto v = vendor.match(line);
            const auto p = product.match(line);
            QVERIFY2(v.hasMatch() && p.hasMatch(), qPrintable(QStringLiteral("no vendor and product id: ") + line));
            const QString pair = v.captured(1) + QLatin1Char(':') + p.captured(1);
            QVERIFY2(known.contains(pair), qPrintable(QStringLiteral("no profile names ") + pair));
        }
        QVERIFY(ruleLines >= 2);
    }

    void userFolderOverridesAndReportsBadFiles()
    {
        QTemporaryDir dir;
        QFile good(dir.filePath(QStringLiteral("a-p5.json")));
        QVERIFY(good.open(QIODevice::WriteOnly));
        good.write(R"({"name": "My P5", "match": {"vendorId": "0x0d7f", "productId": "0x0100"},
                       "channels": [{"name": "index", "byte": 1, "bits": 6, "endian": "big"}], "reportId": 1})");
        good.close();
        QFile bad(dir.filePath(QStringLiteral("b-bad.json")));
        QVERIFY(bad.open(QIODevice::WriteOnly));
        bad.write("{\"name\": \"bad\"}");
        bad.close();
        qputenv("MOTIONDEX_DEVICE_PROFILES", dir.path().toLocal8Bit());
        const DeviceProfileLibrary library = DeviceProfileLibrary::standard();
        qunsetenv("MOTIONDEX_DEVICE_PROFILES");
        QCOMPARE(library.errors().size(), 1);
        QVERIFY(library.errors().first().contains(QLatin1String("b-bad.json")));
        QVERIFY(library.errors().first().contains(QLatin1String("field match")));
        HidDeviceInfo info;
        info.vendorId = 0x0d7f;
        info.productId = 0x0100;
        QCOMPARE(library.bestMatch(info, nullptr)->name, QStringLiteral("My P5"));
    }

    void deviceAddresses()
    {
        QCOMPARE(HidDeviceAddress::parse(QStringLiteral("/dev/hidraw2"))->path, QStringLiteral("/dev/hidraw2"));
        const auto a = HidDeviceAddress::parse(QStringLiteral("0d7f:0100:AB12"));
        QVERIFY(a);
        QCOMPARE(a->vendorId, 0x0d7f);
        QCOMPARE(a->productId, 0x0100);
        QCOMPARE(a->serialNumber, QStringLiteral("AB12"));
        QCOMPARE(a->toString(), QStringLiteral("0d7f:0100:AB12"));
        QVERIFY(!HidDeviceAddress::parse(QStringLiteral("nonsense")));
        QVERIFY(!HidDeviceAddress::parse(QStringLiteral("12345:1")));
    }
};

QTEST_GUILESS_MAIN(TestReportParser)
#include "tst_report_parser.moc"
