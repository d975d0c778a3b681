// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

// Benchmark of the devices library (not a timed test): report parsing
// throughput and the latency from a report arriving to the framesAvailable()
// signal at 200 Hz. Prints a table; --json FILE writes the figures.

#include "device_profile.h"
#include "hid_glove_source.h"
#include "report_decoder.h"
#include "report_descriptor_parser.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTimer>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <thread>
#include <vector>

using namespace motiondex;

namespace {

// A joystick-style glove: report id 1, 8 axes of 16 bits, 16 buttons.
const std::vector<std::uint8_t> JoystickDescriptor = {
    0x05, 0x01, 0x09, 0x04, 0xA1, 0x01, 0x85, 0x01,       // Generic Desktop, Joystick, Application, Report ID 1
    0x05, 0x01, 0x09, 0x30, 0x09, 0x31, 0x09, 0x32, 0x09, 0x33,
    0x09, 0x34, 0x09, 0x35, 0x09, 0x36, 0x09, 0x37,       // X Y Z Rx Ry Rz Slider Dial
    0x16, 0x00, 0x80, 0x26, 0xFF, 0x7F,                   // logical -32768..32767
    0x75, 0x10, 0x95, 0x08, 0x81, 0x02,                   // 8 x 16 bits, Input (Data,Var,Abs)
    0x05, 0x09, 0x19, 0x01, 0x29, 0x10, 0x15, 0x00, 0x25, 0x01,
    0x75, 0x01, 0x95, 0x10, 0x81, 0x02,                   // 16 buttons
    0xC0,
};

struct Row
{
    QString name;
    double value;
    QString unit;
    QString target;
    bool pass;
};

double parseRate(const ReportDecoder &decoder, const std::vector<std::vector<std::uint8_t>> &reports,
                 std::size_t iterations)
{
    std::vector<double> out(decoder.channelCount());
    double checksum = 0;
    const auto begin = std::chrono::steady_clock::now();
    for (std::size_t i = 0; i < iterations; ++i) {
        const auto &r = reports[i % reports.size()];
        decoder.decode(r.data(), r.size(), out.data());
        checksum += out[i % out.size()];
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    if (checksum == -1.0)
        std::puts(""); // keeps the loop from being optimised away
    return double(iterations) / seconds;
}

// Produces a report every 5 ms and remembers when, so that the consumer can
// measure report -> signal latency from the sequence number in the report.
class PacedTransport final : public HidTransport
{
public:
    PacedTransport(std::size_t reports, std::vector<qint64> *sentAt) : m_total(reports), m_sentAt(sentAt) {}

    bool open(const HidDeviceAddress &) override { m_open = true; return true; }
    void close() override { m_open = false; }
    bool isOpen() const override { return m_open; }
    int readTimeout(std::uint8_t *buffer, std::size_t size, int timeoutMs) override
    {
        using Clock = std::chrono::steady_clock;
        if (m_sequence >= m_total) {
            std::this_thread::sleep_for(std::chrono::milliseconds(timeoutMs));
            return 0;
        }
        if (m_sequence == 0)
            m_start = Clock::now();
        const auto due = m_start + std::chrono::microseconds(5000) * m_sequence;
        if (Clock::now() < due)
            std::this_thread::sleep_until(due);
        const std::uint32_t seq = std::uint32_t(m_sequence);
        std::fill(buffer, buffer + std::min<std::size_t>(size, 19), 0);
        buffer[0] = 1;
        buffer[1] = std::uint8_t(seq & 0xFF); // X carries the sequence number
        buffer[2] = std::uint8_t(seq >> 8);
        (*m_sentAt)[m_sequence] = monotonicNowNs();
        ++m_sequence;
        return 19;
    }
    QByteArray reportDescriptor() override
    {
        return QByteArray(reinterpret_cast<const char *>(JoystickDescriptor.data()), qsizetype(JoystickDescriptor.size()));
    }
    QString path() const override { return QStringLiteral("bench"); }
    HidDeviceInfo deviceInfo() const override
    {
        HidDeviceInfo info;
        info.path = path();
        info.vendorId = 0x1209;
        info.productId = 0x4d44;
        info.product = QStringLiteral("paced bench transport");
        return info;
    }
    QString errorString() const override { return {}; }

private:
    std::size_t m_total;
    std::vector<qint64> *m_sentAt;
    std::size_t m_sequence = 0;
    std::chrono::steady_clock::time_point m_start;
    bool m_open = false;
};

} // namespace

int main(int argc, char **argv)
{
    QCoreApplication app(argc, argv);
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("MotionDex devices benchmark"));
    parser.addHelpOption();
    QCommandLineOption jsonOption(QStringLiteral("json"), QStringLiteral("Write the results as JSON to FILE."), QStringLiteral("FILE"));
    QCommandLineOption reportsOption(QStringLiteral("latency-reports"), QStringLiteral("Reports in the 200 Hz latency run (default 1000)."),
                                     QStringLiteral("N"), QStringLiteral("1000"));
    QCommandLineOption parseOption(QStringLiteral("parse-reports"), QStringLiteral("Reports per parse run (default 5000000)."),
                                   QStringLiteral("N"), QStringLiteral("5000000"));
    parser.addOptions({jsonOption, reportsOption, parseOption});
    parser.process(app);
    const std::size_t parseCount = parser.value(parseOption).toULongLong();
    const std::size_t latencyCount = std::max<qulonglong>(10, parser.value(reportsOption).toULongLong());

    std::vector<Row> rows;

    // Parsing: the P5 profile (bit-packed, big-endian fields) and a
    // descriptor-driven 16-bit joystick, on varied recorded-style reports.
    const DeviceProfileLibrary library = DeviceProfileLibrary::standard();
    const DeviceProfile *p5 = library.find(QStringLiteral("Essential Reality P5 Glove"));
    if (!p5) {
        std::fprintf(stderr, "P5 profile not found\n");
        return 1;
    }
    std::vector<std::vector<std::uint8_t>> p5Reports;
    std::vector<std::vector<std::uint8_t>> joyReports;
    for (int i = 0; i < 64; ++i) {
        std::vector<std::uint8_t> r(24);
        r[0] = 1;
        for (int b = 1; b < 24; ++b)
            r[b] = std::uint8_t(i * 37 + b * 11);
        p5Reports.push_back(r);
        std::vector<std::uint8_t> j(19);
        j[0] = 1;
        for (int b = 1; b < 19; ++b)
            j[b] = std::uint8_t(i * 53 + b * 7);
        joyReports.push_back(j);
    }
    const ReportDecoder p5Decoder = p5->makeDecoder(nullptr);
    const ReportDescriptor joyDescriptor = ReportDescriptorParser::parse(JoystickDescriptor.data(), JoystickDescriptor.size());
    const ReportDecoder joyDecoder = ReportDecoder::fromDescriptor(joyDescriptor);

    const double p5Rate = parseRate(p5Decoder, p5Reports, parseCount);
    rows.push_back({QStringLiteral("parse P5 glove reports (8 channels)"), p5Rate / 1e6, QStringLiteral("M reports/s"),
                    QStringLiteral(">= 1"), p5Rate >= 1e6});
    const double joyRate = parseRate(joyDecoder, joyReports, parseCount);
    rows.push_back({QStringLiteral("parse joystick reports (24 channels)"), joyRate / 1e6, QStringLiteral("M reports/s"),
                    QStringLiteral(">= 1"), joyRate >= 1e6});

    {
        const auto begin = std::chrono::steady_clock::now();
        const int n = 200000;
        std::size_t fields = 0;
        for (int i = 0; i < n; ++i)
            fields += ReportDescriptorParser::parse(JoystickDescriptor.data(), JoystickDescriptor.size()).fields.size();
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
        rows.push_back({QStringLiteral("parse report descriptors"), n / s / 1e3, QStringLiteral("k descriptors/s"),
                        QStringLiteral("-"), fields > 0});
    }

    // Latency: report returned by the transport -> framesAvailable() handler
    // in the main thread, through the real read loop, buffer and signal.
    std::vector<qint64> sentAt(latencyCount, 0);
    std::vector<double> latencyMs;
    latencyMs.reserve(latencyCount);
    HidDeviceAddress address;
    address.path = QStringLiteral("bench");
    HidGloveSource source(std::make_unique<PacedTransport>(latencyCount, &sentAt), address);
    source.setProfileLibrary(DeviceProfileLibrary());
    QObject::connect(&source, &MotionSource::framesAvailable, &app, [&] {
        const qint64 now = monotonicNowNs();
        for (const TimedFrame &frame : source.drain()) {
            // X is signed 16-bit in the descriptor: undo the sign for the sequence.
            const auto seq = std::size_t(std::uint16_t(std::int16_t(frame.values[0])));
            if (seq < sentAt.size())
                latencyMs.push_back(double(now - sentAt[seq]) / 1e6);
        }
        if (latencyMs.size() >= latencyCount)
            app.quit();
    });
    QTimer::singleShot(int(latencyCount * 5 + 5000), &app, &QCoreApplication::quit);
    if (!source.start()) {
        std::fprintf(stderr, "bench source failed: %s\n", qPrintable(source.errorString()));
        return 1;
    }
    app.exec();
    const double measuredRate = source.measuredRate();
    source.stop();

    std::sort(latencyMs.begin(), latencyMs.end());
    const auto pct = [&](double p) {
        return latencyMs.empty() ? -1.0 : latencyMs[std::min(latencyMs.size() - 1, std::size_t(p * double(latencyMs.size())))];
    };
    double mean = 0;
    for (double v : latencyMs)
        mean += v;
    mean = latencyMs.empty() ? -1 : mean / double(latencyMs.size());
    const bool complete = latencyMs.size() == latencyCount;
    rows.push_back({QStringLiteral("200 Hz report -> frame signal, median"), pct(0.5), QStringLiteral("ms"), QStringLiteral("< 2"), complete && pct(0.5) < 2});
    rows.push_back({QStringLiteral("200 Hz report -> frame signal, mean"), mean, QStringLiteral("ms"), QStringLiteral("< 2"), complete && mean < 2});
    rows.push_back({QStringLiteral("200 Hz report -> frame signal, p99"), pct(0.99), QStringLiteral("ms"), QStringLiteral("< 2"), complete && pct(0.99) < 2});
    rows.push_back({QStringLiteral("200 Hz report -> frame signal, max"), latencyMs.empty() ? -1 : latencyMs.back(), QStringLiteral("ms"), QStringLiteral("-"), complete});
    rows.push_back({QStringLiteral("measured rate at 200 Hz"), measuredRate, QStringLiteral("Hz"), QStringLiteral("~200"), measuredRate > 190 && measuredRate < 210});
    rows.push_back({QStringLiteral("frames received / dropped"), double(latencyMs.size()), QStringLiteral("frames"),
                    QStringLiteral("%1 / 0").arg(latencyCount), complete && source.droppedFrames() == 0});

    std::printf("%-42s %12s  %-16s %-10s %s\n", "measure", "value", "unit", "target", "ok");
    std::printf("%s\n", QByteArray(90, '-').constData());
    for (const Row &r : rows)
        std::printf("%-42s %12.3f  %-16s %-10s %s\n", qPrintable(r.name), r.value, qPrintable(r.unit),
                    qPrintable(r.target), r.pass ? "yes" : "NO");

    if (parser.isSet(jsonOption)) {
        QJsonArray results;
        for (const Row &r : rows)
            results.append(QJsonObject{{QStringLiteral("measure"), r.name}, {QStringLiteral("value"), r.value},
                                       {QStringLiteral("unit"), r.unit}, {QStringLiteral("target"), r.target},
                                       {QStringLiteral("pass"), r.pass}});
        QFile out(parser.value(jsonOption));
        if (!out.open(QIODevice::WriteOnly)) {
            std::fprintf(stderr, "cannot write %s\n", qPrintable(out.fileName()));
            return 1;
        }
        out.write(QJsonDocument(QJsonObject{{QStringLiteral("benchmark"), QStringLiteral("motiondex-devices")},
                                            {QStringLiteral("parseReports"), double(parseCount)},
                                            {QStringLiteral("latencyReports"), double(latencyCount)},
                                            {QStringLiteral("results"), results}})
                      .toJson());
    }
    return std::all_of(rows.begin(), rows.end(), [](const Row &r) { return r.pass; }) ? 0 : 2;
}
