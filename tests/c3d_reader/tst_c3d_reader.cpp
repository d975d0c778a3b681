// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "c3d_reader.h"
#include "input_error.h"
#include "input_limits.h"
#include "reader_registry.h"
#include "shared_data.h" // motiondex_add_test adds the suite's own common/, not tests/common

#include <QDirIterator>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QObject>
#include <QTemporaryDir>
#include <QTest>

#include <array>
#include <bit>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#ifdef Q_OS_LINUX
#include <sys/resource.h>
#endif

using namespace motiondex;

namespace {

// Raw coordinates: the defaults make them centroid-relative.
ReadOptions rawOptions()
{
    ReadOptions options;
    options.rootRelative = false;
    return options;
}

template<typename Function> std::optional<InputError> inputErrorFrom(Function &&function)
{
    try {
        function();
    } catch (const InputError &error) {
        return error;
    }
    return std::nullopt;
}

// Assembles a small C3D file byte by byte, in any processor encoding and
// either storage form, and remembers where the fields a test may damage are.
class C3dBuilder
{
public:
    enum Processor { Intel = 84, Dec = 85, Mips = 86 };
    using Sample = std::array<float, 4>; // x, y, z, residual (< 0: invalid)

    Processor processor = Intel;
    float scale = 0.5f; // > 0 scaled int16, < 0 float
    float headerRate = 100.0f;
    float parameterRate = 100.0f;
    int analogPerFrame = 0;
    std::optional<int> framesParameter; // default: the real frame count
    std::optional<int> headerLastFrame; // default: the real frame count
    std::vector<std::string> labels;
    std::vector<std::string> labels2;
    std::vector<std::vector<Sample>> frames; // frames × points

    // Filled by build().
    std::size_t firstEntry = 0;
    std::size_t labelsEntry = 0;
    std::size_t rateOffsetField = 0;
    std::size_t labelsOffsetField = 0;

    std::string build()
    {
        m_out.clear();
        const std::size_t pointCount = frames.empty() ? 0 : frames.front().size();
        const std::string parameters = parameterSection(pointCount);
        const std::size_t parameterBlocks = (parameters.size() + 511) / 512;
        const std::size_t dataBlock = 2 + parameterBlocks;

        m_out.clear();
        m_out.push_back(char(2));
        m_out.push_back(char(0x50));
        putU16(std::uint16_t(pointCount));
        putU16(std::uint16_t(analogPerFrame));
        putU16(1);
        putU16(std::uint16_t(headerLastFrame.value_or(int(frames.size()))));
        putU16(0);
        putF32(scale);
        putU16(std::uint16_t(dataBlock));
        putU16(analogPerFrame > 0 ? 1 : 0);
        putF32(headerRate);
        m_out.resize(512, '\0');

        std::string file = m_out + parameters;
        file[512 + 2] = char(parameterBlocks);
        file.resize((dataBlock - 1) * 512, '\0');
        m_out.clear();
        for (const auto &frame : frames) {
            for (const Sample &sample : frame)
                putSample(sample);
            for (int a = 0; a < analogPerFrame; ++a)
                scale > 0 ? putI16(std::int16_t(-12345)) : putF32(-7.25e9f); // must never show up in the take
        }
        return file + m_out;
    }

private:
    std::string parameterSection(std::size_t pointCount)
    {
        m_out.clear();
        m_out += std::string{char(1), char(0x50), char(0), char(processor)};
        firstEntry = 512 + m_out.size();
        group(1, "POINT");
        parameter(1, "USED", int16Body(std::int16_t(pointCount)));
        parameter(1, "FRAMES", int16Body(std::int16_t(framesParameter.value_or(int(frames.size())))));
        parameter(1, "SCALE", floatBody(scale));
        rateOffsetField = 512 + m_out.size() + 2 + 4;
        parameter(1, "RATE", floatBody(parameterRate));
        parameter(1, "DATA_START", int16Body(0)); // patched below once the size is known
        const std::size_t dataStartValue = 512 + m_out.size() - 2 - 1;
        labelsEntry = 512 + m_out.size();
        labelsOffsetField = labelsEntry + 2 + 6;
        parameter(1, "LABELS", stringsBody(labels));
        if (!labels2.empty())
            parameter(1, "LABELS2", stringsBody(labels2));
        if (analogPerFrame > 0) {
            group(2, "ANALOG");
            parameter(2, "USED", int16Body(std::int16_t(analogPerFrame)));
            parameter(2, "RATE", floatBody(parameterRate));
        }
        m_out += std::string(2, '\0'); // a zero name length ends the chain
        const std::size_t dataBlock = 2 + (m_out.size() + 511) / 512;
        std::string section = m_out;
        m_out.clear();
        putU16(std::uint16_t(dataBlock));
        section.replace(dataStartValue - 512, 2, m_out);
        return section;
    }

    void entry(int id, const std::string &name, const std::string &body)
    {
        m_out.push_back(char(name.size()));
        m_out.push_back(char(id));
        m_out += name;
        putI16(std::int16_t(2 + body.size() + 1)); // offset, body, empty description
        m_out += body;
        m_out.push_back('\0');
    }

    void group(int id, const std::string &name) { entry(-id, name, {}); }
    void parameter(int group, const std::string &name, const std::string &body) { entry(group, name, body); }

    std::string int16Body(std::int16_t value)
    {
        return std::string{char(2), char(0)} + encoded([&] { putI16(value); });
    }

    std::string floatBody(float value)
    {
        return std::string{char(4), char(0)} + encoded([&] { putF32(value); });
    }

    static std::string stringsBody(const std::vector<std::string> &strings)
    {
        std::size_t length = 1;
        for (const auto &s : strings)
            length = std::max(length, s.size());
        std::string body{char(-1), char(2), char(length), char(strings.size())};
        for (const auto &s : strings)
            body += s + std::string(length - s.size(), ' ');
        return body;
    }

    template<typename Function> std::string encoded(Function &&function)
    {
        const std::string saved = m_out;
        m_out.clear();
        function();
        std::string result = m_out;
        m_out = saved;
        return result;
    }

    void putSample(const Sample &sample)
    {
        if (scale > 0) {
            for (int axis = 0; axis < 3; ++axis)
                putI16(std::int16_t(std::lround(sample[axis] / scale)));
            putI16(sample[3] < 0 ? std::int16_t(-1) : std::int16_t(sample[3]));
        } else {
            for (float value : sample)
                putF32(value);
        }
    }

    void putU16(std::uint16_t value)
    {
        const char low = char(value & 0xff);
        const char high = char(value >> 8);
        if (processor == Mips) {
            m_out.push_back(high);
            m_out.push_back(low);
        } else {
            m_out.push_back(low);
            m_out.push_back(high);
        }
    }

    void putI16(std::int16_t value) { putU16(std::uint16_t(value)); }

    void putF32(float value)
    {
        if (processor == Dec) {
            // VAX F: the IEEE bits of 4 × value, most significant 16-bit word first.
            const std::uint32_t bits = value == 0 ? 0 : std::bit_cast<std::uint32_t>(value * 4.0f);
            putU16(std::uint16_t(bits >> 16));
            putU16(std::uint16_t(bits & 0xffff));
            return;
        }
        const std::uint32_t bits = std::bit_cast<std::uint32_t>(value);
        if (processor == Mips) {
            putU16(std::uint16_t(bits >> 16));
            putU16(std::uint16_t(bits & 0xffff));
        } else {
            putU16(std::uint16_t(bits & 0xffff));
            putU16(std::uint16_t(bits >> 16));
        }
    }

    std::string m_out;
};

// Values that the int form (scale 0.5) holds exactly.
C3dBuilder::Sample knownSample(int frame, int point)
{
    return {10.0f + float(frame) + 100.0f * float(point), -20.5f - float(frame), 1000.5f + 2.0f * float(frame), 1.0f};
}

C3dBuilder smallTake(int frameCount, const std::vector<std::string> &labels)
{
    C3dBuilder builder;
    builder.labels = labels;
    for (int f = 0; f < frameCount; ++f) {
        std::vector<C3dBuilder::Sample> frame;
        for (int p = 0; p < int(labels.size()); ++p)
            frame.push_back(knownSample(f, p));
        builder.frames.push_back(frame);
    }
    return builder;
}

void putI16At(std::string &bytes, std::size_t at, std::int16_t value)
{
    bytes[at] = char(std::uint16_t(value) & 0xff);
    bytes[at + 1] = char(std::uint16_t(value) >> 8);
}

// What the equivalence tests know of the shared files.
struct KnownFile
{
    const char *path;
    int frames;
    int points; // points with at least one valid frame
    double rate;
};

constexpr std::array knownFiles{
    KnownFile{"c3d/c3d.org/sample01/Eb015pi.c3d", 450, 26, 50.0},
    KnownFile{"c3d/c3d.org/sample02/pc_int.c3d", 89, 36, 50.0},
    KnownFile{"c3d/c3d.org/sample08/TESTBPI.c3d", 450, 26, 50.0},
    KnownFile{"c3d/c3d.org/sample10/TYPE-2.C3D", 199, 13, 60.0},
    // PhoeniX: POINT:FRAMES says 500 but the data holds the header's 499.
    KnownFile{"c3d/c3d.org/sample13/Dance.c3d", 499, 40, 65.0533447265625},
    KnownFile{"c3d/c3d.org/sample13/golfswing.c3d", 514, 29, 107.5268783569336},
    // BTS: no POINT:RATE/SCALE/FRAMES/DATA_START; the header alone places the data.
    KnownFile{"c3d/c3d.org/sample28/standing.C3D", 200, 32, 100.0},
    KnownFile{"c3d/others/Gait.c3d", 487, 33, 100.0},
};

double scaleOf(const QString &relative)
{
    // |POINT:SCALE| of each set, as its files give it (header words 7-8 and the parameter agree).
    return relative.contains(QLatin1String("sample01")) ? 0.0833333358168602 : 0.28118187189102173;
}

} // namespace

class TestC3dReader : public QObject
{
    Q_OBJECT

private slots:
    void foreignFileRefusedFromItsHeader(); // first: it watches the peak memory
    void recognises();
    void rejectsEmptyAndForeignInput();

    void decodesKnownValues_data();
    void decodesKnownValues();
    void fillsGapsAndDropsInvisibleMarkers_data();
    void fillsGapsAndDropsInvisibleMarkers();
    void rejectsTakeWithoutVisibleMarkers();
    void reportsGapsWhenFillingIsOff();
    void parametersOverrideHeader();
    void fallsBackToHeaderFrameCount();
    void zeroOffsetEndsParameterChain();
    void labelsAreTrimmedContinuedAndUnique();
    void rootRelativeSubtractsVisibleCentroid();
    void resamplesLinearly();

    void rejectsTruncatedData();
    void rejectsDeclaredSizeFarBeyondFile();
    void rejectsParameterPastSectionEnd();
    void rejectsParameterChainLoop();

    void readsSharedFiles_data();
    void readsSharedFiles();
    void rejectsBadSharedFiles_data();
    void rejectsBadSharedFiles();
    void knownSharedFiles_data();
    void knownSharedFiles();
    void encodingsAgree_data();
    void encodingsAgree();

    void frameRateRefusalNamesTheRange();
    void pointCountDisagreement();
    void pointScaleMustBeUsable_data();
    void pointScaleMustBeUsable();
    void zeroRatesAreRefused();
    void readsAnalogChannels_data();
    void readsAnalogChannels();
    void analogLabelsAreUnique();
    void readsAnalogOnlyFile();
    void analogLimits();
};

void TestC3dReader::recognises()
{
    const C3dReader reader;
    QVERIFY(reader.recognises(std::string_view("\x02\x50\x1a\x00", 4)));
    QVERIFY(!reader.recognises(std::string_view("HIERARCHY\n", 10)));
    QVERIFY(!reader.recognises(std::string_view("\x02", 1)));
    QCOMPARE(reader.extensions(), std::vector<std::string>{".c3d"});
}

void TestC3dReader::rejectsEmptyAndForeignInput()
{
    auto error = inputErrorFrom([] { C3dReader::parse({}, "empty.c3d", rawOptions()); });
    QVERIFY(error);
    QCOMPARE(error->file(), std::string("empty.c3d"));
    QCOMPARE(error->reason(), std::string("the file is empty"));

    error = inputErrorFrom([] { C3dReader::parse(std::string(600, 'a'), "text.c3d", rawOptions()); });
    QVERIFY(error);
    QCOMPARE(error->where(), std::string("byte 1"));
    QVERIFY(QString::fromStdString(error->reason()).contains(QLatin1String("not a C3D file")));

    std::string unknownProcessor = smallTake(3, {"A"}).build();
    unknownProcessor[512 + 3] = char(99);
    error = inputErrorFrom([&] { C3dReader::parse(unknownProcessor, "cpu.c3d", rawOptions()); });
    QVERIFY(error);
    QCOMPARE(error->where(), std::string("byte 515"));
}

void TestC3dReader::decodesKnownValues_data()
{
    QTest::addColumn<int>("processor");
    QTest::addColumn<float>("scale");
    QTest::addColumn<int>("analogPerFrame");
    for (auto [name, processor] : {std::pair{"Intel", C3dBuilder::Intel}, std::pair{"DEC", C3dBuilder::Dec},
                                   std::pair{"MIPS", C3dBuilder::Mips}}) {
        QTest::addRow("%s int", name) << int(processor) << 0.5f << 0;
        QTest::addRow("%s float", name) << int(processor) << -0.5f << 0;
        QTest::addRow("%s int + analog", name) << int(processor) << 0.5f << 3;
        QTest::addRow("%s float + analog", name) << int(processor) << -0.5f << 5;
    }
}

void TestC3dReader::decodesKnownValues()
{
    QFETCH(int, processor);
    QFETCH(float, scale);
    QFETCH(int, analogPerFrame);
    C3dBuilder builder = smallTake(4, {"LASI", "RASI"});
    builder.processor = C3dBuilder::Processor(processor);
    builder.scale = scale;
    builder.analogPerFrame = analogPerFrame;

    const Take take = C3dReader::parse(builder.build(), "known.c3d", rawOptions());
    QCOMPARE(take.frameCount(), Eigen::Index(4));
    QCOMPARE(take.attributeCount(), Eigen::Index(6));
    QCOMPARE(take.frameRate, 100.0);
    QCOMPARE(take.source, std::string("known.c3d"));
    QVERIFY(take.performer.empty());
    QCOMPARE(take.channelNames, (std::vector<std::string>{"LASI.x", "LASI.y", "LASI.z", "RASI.x", "RASI.y", "RASI.z"}));
    for (int f = 0; f < 4; ++f) {
        for (int p = 0; p < 2; ++p) {
            const auto expected = knownSample(f, p);
            for (int axis = 0; axis < 3; ++axis)
                QCOMPARE(take.frames(f, 3 * p + axis), double(expected[axis])); // exact: all are multiples of 0.5
        }
    }
}

void TestC3dReader::fillsGapsAndDropsInvisibleMarkers_data()
{
    QTest::addColumn<float>("scale");
    QTest::newRow("int") << 0.5f;
    QTest::newRow("float") << -0.5f;
}

void TestC3dReader::fillsGapsAndDropsInvisibleMarkers()
{
    QFETCH(float, scale);
    C3dBuilder builder = smallTake(5, {"A", "B", "C"});
    builder.scale = scale;
    for (int f : {0, 2, 4})
        builder.frames[f][1][3] = -1.0f; // B: leading, inner and trailing gaps
    for (auto &frame : builder.frames)
        frame[2][3] = -1.0f; // C is never seen

    const Take take = C3dReader::parse(builder.build(), "gaps.c3d", rawOptions());
    QCOMPARE(take.channelNames, (std::vector<std::string>{"A.x", "A.y", "A.z", "B.x", "B.y", "B.z"}));
    for (int axis = 0; axis < 3; ++axis) {
        const double b1 = knownSample(1, 1)[axis];
        const double b3 = knownSample(3, 1)[axis];
        QCOMPARE(take.frames(0, 3 + axis), b1);
        QCOMPARE(take.frames(1, 3 + axis), b1);
        QCOMPARE(take.frames(2, 3 + axis), (b1 + b3) / 2);
        QCOMPARE(take.frames(3, 3 + axis), b3);
        QCOMPARE(take.frames(4, 3 + axis), b3);
        QCOMPARE(take.frames(2, axis), double(knownSample(2, 0)[axis])); // A untouched
    }
}

void TestC3dReader::rejectsTakeWithoutVisibleMarkers()
{
    C3dBuilder builder = smallTake(3, {"A", "B"});
    for (auto &frame : builder.frames)
        for (auto &sample : frame)
            sample[3] = -1.0f;
    const auto error = inputErrorFrom([&] { C3dReader::parse(builder.build(), "blind.c3d", rawOptions()); });
    QVERIFY(error);
    QVERIFY(QString::fromStdString(error->reason()).contains(QLatin1String("no marker is valid")));
}

void TestC3dReader::reportsGapsWhenFillingIsOff()
{
    C3dBuilder builder = smallTake(4, {"A", "B"});
    builder.frames[2][1][3] = -1.0f;
    ReadOptions options = rawOptions();
    options.fillGaps = false;
    const auto error = inputErrorFrom([&] { C3dReader::parse(builder.build(), "gap.c3d", options); });
    QVERIFY(error);
    QCOMPARE(error->where(), std::string("frame 3, point B"));
}

void TestC3dReader::parametersOverrideHeader()
{
    C3dBuilder builder = smallTake(3, {"A"});
    builder.headerRate = 50.0f;
    builder.parameterRate = 120.0f;
    QCOMPARE(C3dReader::parse(builder.build(), "rate.c3d", rawOptions()).frameRate, 120.0);
}

void TestC3dReader::fallsBackToHeaderFrameCount()
{
    // PhoeniX files (sample13) declare one frame more than they hold.
    C3dBuilder builder = smallTake(6, {"A"});
    builder.framesParameter = 7;
    QCOMPARE(C3dReader::parse(builder.build(), "phoenix.c3d", rawOptions()).frameCount(), Eigen::Index(6));
}

void TestC3dReader::zeroOffsetEndsParameterChain()
{
    // A zero offset marks the last entry: DATA_START and LABELS after it are not
    // read, so the header places the data and the points get generated names.
    C3dBuilder builder = smallTake(3, {"A"});
    std::string bytes = builder.build();
    putI16At(bytes, builder.rateOffsetField, 0);
    const Take take = C3dReader::parse(bytes, "short-chain.c3d", rawOptions());
    QCOMPARE(take.channelNames.front(), std::string("POINT1.x"));
    QCOMPARE(take.frames(2, 0), double(knownSample(2, 0)[0]));
}

void TestC3dReader::labelsAreTrimmedContinuedAndUnique()
{
    C3dBuilder builder = smallTake(3, {"  LHEE", "LHEE", "", "RTOE"});
    builder.labels = {"  LHEE", "LHEE", ""};
    builder.labels2 = {"RTOE "};
    const Take take = C3dReader::parse(builder.build(), "labels.c3d", rawOptions());
    QCOMPARE(take.channelNames.size(), std::size_t(12));
    QCOMPARE(take.channelNames[0], std::string("LHEE.x"));
    QCOMPARE(take.channelNames[3], std::string("LHEE_2.x"));
    QCOMPARE(take.channelNames[6], std::string("POINT3.x"));
    QCOMPARE(take.channelNames[9], std::string("RTOE.x"));
}

void TestC3dReader::rootRelativeSubtractsVisibleCentroid()
{
    C3dBuilder builder = smallTake(4, {"A", "B"});
    builder.frames[2][1][3] = -1.0f; // B hidden in frame 2: the centroid is A alone there
    ReadOptions options;
    options.rootRelative = true;
    const Take take = C3dReader::parse(builder.build(), "centroid.c3d", options);
    for (int axis = 0; axis < 3; ++axis) {
        QCOMPARE(take.frames(0, axis) + take.frames(0, 3 + axis), 0.0);
        QCOMPARE(take.frames(2, axis), 0.0);
    }
    QCOMPARE(take.frames(1, 0), -50.0); // A.x is 100 left of B.x
}

void TestC3dReader::resamplesLinearly()
{
    C3dBuilder builder = smallTake(5, {"A"});
    ReadOptions options = rawOptions();
    options.resampleRate = 50.0;
    Take take = C3dReader::parse(builder.build(), "half.c3d", options);
    QCOMPARE(take.frameRate, 50.0);
    QCOMPARE(take.frameCount(), Eigen::Index(3));
    QCOMPARE(take.frames(1, 0), double(knownSample(2, 0)[0]));
    QCOMPARE(take.frames(2, 2), double(knownSample(4, 0)[2]));

    options.resampleRate = 200.0;
    take = C3dReader::parse(builder.build(), "double.c3d", options);
    QCOMPARE(take.frameCount(), Eigen::Index(9));
    QCOMPARE(take.frames(3, 0), (knownSample(1, 0)[0] + knownSample(2, 0)[0]) / 2.0);
    QCOMPARE(take.frames(8, 1), double(knownSample(4, 0)[1]));
}

void TestC3dReader::rejectsTruncatedData()
{
    C3dBuilder builder = smallTake(10, {"A", "B"});
    std::string bytes = builder.build();
    bytes.resize(bytes.size() - 5);
    const auto error = inputErrorFrom([&] { C3dReader::parse(bytes, "cut.c3d", rawOptions()); });
    QVERIFY(error);
    QCOMPARE(error->where(), std::string("parameter POINT:FRAMES"));
    const QString reason = QString::fromStdString(error->reason());
    QVERIFY2(reason.contains(QStringLiteral("declares 10 frames × 2 points")), qPrintable(reason));
    QVERIFY2(reason.contains(QStringLiteral("only %1 bytes").arg(bytes.size())), qPrintable(reason));
}

void TestC3dReader::rejectsDeclaredSizeFarBeyondFile()
{
    // 65535 frames × 255 points would be ~130 MB of doubles: refused before allocating.
    C3dBuilder builder = smallTake(3, std::vector<std::string>(255, "M"));
    builder.framesParameter = -1; // 0xffff, read as 65535
    builder.headerLastFrame = 65535;
    const auto error = inputErrorFrom([&] { C3dReader::parse(builder.build(), "huge.c3d", rawOptions()); });
    QVERIFY(error);
    QVERIFY2(QString::fromStdString(error->reason()).contains(QStringLiteral("65535 frames × 255 points")),
             error->what());
}

void TestC3dReader::rejectsParameterPastSectionEnd()
{
    C3dBuilder builder = smallTake(3, {"A"});
    std::string bytes = builder.build();
    // LABELS: 255 × 255 characters cannot fit in the section.
    const std::size_t dimensions = builder.labelsEntry + 2 + 6 + 2 + 2;
    bytes[dimensions] = char(255);
    bytes[dimensions + 1] = char(255);
    auto error = inputErrorFrom([&] { C3dReader::parse(bytes, "long-labels.c3d", rawOptions()); });
    QVERIFY(error);
    QCOMPARE(error->where(), "byte " + std::to_string(builder.labelsEntry));
    QVERIFY(QString::fromStdString(error->reason()).contains(QLatin1String("past the end of the parameter section")));

    // A file cut inside its parameter section.
    bytes = builder.build().substr(0, builder.labelsEntry + 12);
    error = inputErrorFrom([&] { C3dReader::parse(bytes, "cut-params.c3d", rawOptions()); });
    QVERIFY(error);
    QCOMPARE(error->where(), "byte " + std::to_string(builder.labelsEntry));
}

void TestC3dReader::rejectsParameterChainLoop()
{
    C3dBuilder builder = smallTake(3, {"A"});
    std::string bytes = builder.build();
    // The LABELS offset points back to the first entry: following it would loop forever.
    putI16At(bytes, builder.labelsOffsetField,
             std::int16_t(std::ptrdiff_t(builder.firstEntry) - std::ptrdiff_t(builder.labelsOffsetField)));
    auto error = inputErrorFrom([&] { C3dReader::parse(bytes, "loop.c3d", rawOptions()); });
    QVERIFY(error);
    QCOMPARE(error->where(), "byte " + std::to_string(builder.labelsOffsetField));
    QVERIFY(QString::fromStdString(error->reason()).contains(QLatin1String("points back")));

    // An offset of 1 would make the next entry start inside this one's offset field.
    putI16At(bytes, builder.labelsOffsetField, 1);
    error = inputErrorFrom([&] { C3dReader::parse(bytes, "self.c3d", rawOptions()); });
    QVERIFY(error);
    QCOMPARE(error->where(), "byte " + std::to_string(builder.labelsOffsetField));
}

namespace {

QStringList sharedC3dFiles()
{
    QStringList files;
    QDirIterator it(sharedDataPath(QStringLiteral("c3d")), {QStringLiteral("*.c3d"), QStringLiteral("*.C3D")},
                    QDir::Files, QDirIterator::Subdirectories);
    while (it.hasNext())
        files << it.next();
    files.sort();
    return files;
}

bool isKnownBad(const QString &file)
{
    return file.endsWith(QLatin1String("bad_parameter_section.c3d")) || file.endsWith(QLatin1String("Empty.c3d"));
}

} // namespace

namespace {

QByteArray sharedFileBytes(const QString &relative)
{
    QFile file(sharedDataPath(relative));
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

std::string sharedBytes(const QString &relative)
{
    const QByteArray bytes = sharedFileBytes(relative);
    return std::string(bytes.constData(), std::size_t(bytes.size()));
}

// A parameter as the test finds it, independently of the reader: enough to
// damage a real file's parameter in place. Intel and DEC (little-endian) files.
struct RawParameter
{
    int type = 0;
    std::size_t dimensionsAt = 0; // the first dimension's byte
    std::vector<int> dimensions;
    std::size_t dataAt = 0;
};

std::uint16_t le16(const std::string &bytes, std::size_t at)
{
    return std::uint16_t(std::uint8_t(bytes[at]) | (std::uint8_t(bytes[at + 1]) << 8));
}

std::map<std::string, RawParameter> rawParameters(const std::string &bytes)
{
    std::map<std::string, RawParameter> found;
    std::map<int, std::string> groups;
    std::vector<std::pair<int, std::pair<std::string, RawParameter>>> pending;
    std::size_t at = (std::size_t{std::uint8_t(bytes[0])} - 1) * 512 + 4;
    while (at + 2 < bytes.size()) {
        const int nameLength = std::abs(int(std::int8_t(bytes[at])));
        const int id = std::int8_t(bytes[at + 1]);
        if (nameLength == 0)
            break;
        const std::string name = bytes.substr(at + 2, std::size_t(nameLength));
        const std::size_t offsetAt = at + 2 + std::size_t(nameLength);
        const int offset = std::int16_t(le16(bytes, offsetAt));
        if (id < 0) {
            groups[-id] = name;
        } else {
            RawParameter p;
            p.type = std::int8_t(bytes[offsetAt + 2]);
            const int count = std::uint8_t(bytes[offsetAt + 3]);
            p.dimensionsAt = offsetAt + 4;
            for (int d = 0; d < count; ++d)
                p.dimensions.push_back(std::uint8_t(bytes[p.dimensionsAt + std::size_t(d)]));
            p.dataAt = p.dimensionsAt + std::size_t(count);
            pending.push_back({id, {name, p}});
        }
        if (offset == 0)
            break;
        at = offsetAt + std::size_t(offset);
    }
    for (const auto &[id, entry] : pending)
        found[groups[id] + ":" + entry.first] = entry.second;
    return found;
}

void putF32At(std::string &bytes, std::size_t at, float value)
{
    const std::uint32_t bits = std::bit_cast<std::uint32_t>(value);
    for (int i = 0; i < 4; ++i)
        bytes[at + std::size_t(i)] = char((bits >> (8 * i)) & 0xff);
}

float intelF32(const std::string &bytes, std::size_t at)
{
    std::uint32_t bits = 0;
    for (int i = 3; i >= 0; --i)
        bits = (bits << 8) | std::uint8_t(bytes[at + std::size_t(i)]);
    return std::bit_cast<float>(bits);
}

// VAX F: 16-bit little-endian words, the high word first; the IEEE reading of
// those bits is 4 times the value.
double vaxF32(const std::string &bytes, std::size_t at)
{
    const std::uint32_t bits = (std::uint32_t(le16(bytes, at)) << 16) | le16(bytes, at + 2);
    return bits == 0 ? 0.0 : double(std::bit_cast<float>(bits)) / 4.0;
}

ReadOptions analogOptions()
{
    ReadOptions options = rawOptions();
    options.c3dContent = C3dContent::Analog;
    return options;
}

bool sameTake(const Take &a, const Take &b)
{
    return a.frames.rows() == b.frames.rows() && a.frames.cols() == b.frames.cols()
           && (a.frames.array() == b.frames.array()).all() && a.channelNames == b.channelNames
           && a.frameRate == b.frameRate;
}

} // namespace

void TestC3dReader::readsSharedFiles_data()
{
    QTest::addColumn<QString>("file");
    const QStringList files = sharedC3dFiles();
    if (files.isEmpty())
        QTest::newRow("missing") << QString();
    for (const QString &file : files) {
        if (!isKnownBad(file))
            QTest::newRow(qPrintable(QDir(sharedDataPath()).relativeFilePath(file))) << file;
    }
}

void TestC3dReader::readsSharedFiles()
{
    MOTIONDEX_REQUIRE_SHARED_DATA("c3d");
    QFETCH(QString, file);
    QVERIFY(!file.isEmpty());
    if (file.endsWith(QLatin1String("MyCube.c3d"))) {
        // One frame of a static cube: well formed, but a take needs two frames.
        const auto error = inputErrorFrom([&] { C3dReader().read(file.toStdString(), rawOptions()); });
        QVERIFY(error);
        QVERIFY2(QString::fromStdString(error->reason()).contains(QLatin1String("single frame")), error->what());
        return;
    }
    for (const ReadOptions &options : {rawOptions(), ReadOptions()}) {
        const Take take = C3dReader().read(file.toStdString(), options);
        QVERIFY(take.frameCount() >= 2);
        QVERIFY(take.attributeCount() > 0);
        QCOMPARE(take.attributeCount() % 3, Eigen::Index(0));
        QCOMPARE(take.channelNames.size(), std::size_t(take.attributeCount()));
        QVERIFY(take.frameRate > 0);
        QCOMPARE(take.source, file.toStdString());
        QVERIFY(take.performer.empty());
        QVERIFY(take.frames.allFinite());
        for (Eigen::Index c = 0; c < take.attributeCount(); ++c)
            QVERIFY(take.channelNames[std::size_t(c)].ends_with(std::array{".x", ".y", ".z"}[c % 3]));
    }
}

void TestC3dReader::rejectsBadSharedFiles_data()
{
    QTest::addColumn<QString>("relative");
    QTest::addColumn<QString>("where");
    QTest::addColumn<QString>("reason");
    QTest::newRow("empty") << "c3d/others/Empty.c3d" << QString() << "the file is empty";
    // The entry at 5771 is a "group" named with NUL bytes whose offset (-1) points back into itself.
    QTest::newRow("bad parameter section") << "c3d/c3d.org/sample18/bad_parameter_section.c3d"
                                           << "byte 5771"
                                           << "parameter section is damaged";
}

void TestC3dReader::rejectsBadSharedFiles()
{
    QFETCH(QString, relative);
    QFETCH(QString, where);
    QFETCH(QString, reason);
    MOTIONDEX_REQUIRE_SHARED_DATA(relative);
    const std::string file = sharedDataPath(relative).toStdString();
    const auto error = inputErrorFrom([&] { C3dReader().read(file, ReadOptions()); });
    QVERIFY(error);
    QCOMPARE(error->file(), file);
    QCOMPARE(QString::fromStdString(error->where()), where);
    QVERIFY2(QString::fromStdString(error->reason()).contains(reason), error->what());
    QVERIFY(QString::fromUtf8(error->what()).contains(QFileInfo(relative).fileName()));
}

void TestC3dReader::knownSharedFiles_data()
{
    QTest::addColumn<QString>("relative");
    QTest::addColumn<int>("frames");
    QTest::addColumn<int>("points");
    QTest::addColumn<double>("rate");
    for (const KnownFile &known : knownFiles)
        QTest::newRow(known.path) << QString::fromLatin1(known.path) << known.frames << known.points << known.rate;
}

void TestC3dReader::knownSharedFiles()
{
    QFETCH(QString, relative);
    QFETCH(int, frames);
    QFETCH(int, points);
    QFETCH(double, rate);
    MOTIONDEX_REQUIRE_SHARED_DATA(relative);
    const Take take = C3dReader().read(sharedDataPath(relative).toStdString(), rawOptions());
    QCOMPARE(take.frameCount(), Eigen::Index(frames));
    QCOMPARE(take.attributeCount(), Eigen::Index(3 * points));
    QCOMPARE(take.frameRate, rate);
}

void TestC3dReader::encodingsAgree_data()
{
    QTest::addColumn<QString>("reference");
    QTest::addColumn<QString>("other");
    // Exact: both hold the same numbers, only the encoding differs (byte order, VAX
    // floats). Otherwise one is int: C3D does not say whether writers round or
    // truncate to the |scale| grid, so an int file is only within one step of the data.
    QTest::addColumn<bool>("exact");
    QTest::addColumn<bool>("analog");
    const QString one = QStringLiteral("c3d/c3d.org/sample01/");
    for (const char *name : {"Eb015si", "Eb015vi"})
        QTest::newRow(name) << one + "Eb015pi.c3d" << one + name + ".c3d" << true << false;
    for (const char *name : {"Eb015sr", "Eb015vr"})
        QTest::newRow(name) << one + "Eb015pr.c3d" << one + name + ".c3d" << true << false;
    for (const char *name : {"Eb015pi", "Eb015si", "Eb015vi"})
        QTest::addRow("Eb015pr vs %s", name) << one + "Eb015pr.c3d" << one + name + ".c3d" << false << false;

    const QString two = QStringLiteral("c3d/c3d.org/sample02/");
    QTest::newRow("sgi_int.c3d") << two + "pc_int.c3d" << two + "sgi_int.c3d" << true << false;
    for (const char *name : {"sgi_real.c3d", "Dec_real.c3d"})
        QTest::newRow(name) << two + "pc_real.c3d" << two + name << true << false;
    // pc_int and sgi_int truncate where DEC_INT rounds (1845.9999 steps -> 1845 vs 1846).
    for (const char *name : {"pc_int.c3d", "sgi_int.c3d", "DEC_INT.C3D"})
        QTest::addRow("pc_real vs %s", name) << two + "pc_real.c3d" << two + name << false << false;

    // DEC_INT against its Intel twin: one int step apart where they round differently.
    QTest::newRow("pc_int vs DEC_INT.C3D") << two + "pc_int.c3d" << two + "DEC_INT.C3D" << false << false;

    // The analog channels, in every encoding, against the Intel file.
    for (const char *name : {"Eb015si", "Eb015vi"})
        QTest::addRow("analog %s", name) << one + "Eb015pi.c3d" << one + name + ".c3d" << true << true;
    for (const char *name : {"Eb015sr", "Eb015vr"})
        QTest::addRow("analog %s", name) << one + "Eb015pr.c3d" << one + name + ".c3d" << true << true;
    for (const char *name : {"sgi_int.c3d", "DEC_INT.C3D"})
        QTest::addRow("analog %s", name) << two + "pc_int.c3d" << two + name << true << true;
    for (const char *name : {"sgi_real.c3d", "Dec_real.c3d"})
        QTest::addRow("analog %s", name) << two + "pc_real.c3d" << two + name << true << true;

    // sample08: the same 3D data as Eb015pi, with sections moved around.
    const QString eight = QStringLiteral("c3d/c3d.org/sample08/");
    for (const char *name : {"TESTAPI.c3d", "TESTBPI.c3d", "TESTCPI.c3d", "TESTDPI.c3d"})
        QTest::newRow(name) << one + "Eb015pi.c3d" << eight + name << true << false;
}

void TestC3dReader::encodingsAgree()
{
    QFETCH(QString, reference);
    QFETCH(QString, other);
    QFETCH(bool, exact);
    QFETCH(bool, analog);
    MOTIONDEX_REQUIRE_SHARED_DATA(reference);
    MOTIONDEX_REQUIRE_SHARED_DATA(other);
    const ReadOptions options = analog ? analogOptions() : rawOptions();
    const Take a = C3dReader().read(sharedDataPath(reference).toStdString(), options);
    const Take b = C3dReader().read(sharedDataPath(other).toStdString(), options);
    QCOMPARE(b.frameCount(), a.frameCount());
    QCOMPARE(b.channelNames, a.channelNames);
    QCOMPARE(b.frameRate, a.frameRate);
    if (exact) {
        QVERIFY((a.frames.array() == b.frames.array()).all());
        return;
    }
    // One grid step, plus the float file's own float32 rounding of int × scale.
    const double step = scaleOf(reference);
    double worst = 0;
    for (Eigen::Index r = 0; r < a.frames.rows(); ++r) {
        for (Eigen::Index c = 0; c < a.frames.cols(); ++c) {
            const double x = a.frames(r, c);
            const double y = b.frames(r, c);
            worst = std::max(worst, std::abs(x - y) - (step + FLT_EPSILON * std::max(std::abs(x), std::abs(y))));
        }
    }
    QVERIFY2(worst <= 0, qPrintable(QStringLiteral("exceeds one scale step by %1").arg(worst)));
}

void TestC3dReader::frameRateRefusalNamesTheRange()
{
    QVERIFY(limits::frameRateRefusal(100.0).empty());
    QVERIFY(limits::frameRateRefusal(limits::kMinFrameRate).empty());
    for (double bad : {0.0, -50.0, 1e-3, 2e6, std::nan(""), double(INFINITY)})
        QVERIFY2(!limits::frameRateRefusal(bad).empty(), qPrintable(QString::number(bad)));
    QVERIFY(QString::fromStdString(limits::frameRateRefusal(0)).contains(QLatin1String("outside")));
}

// Issue: "the C3D reader trusts POINT:USED (say 12) over the header and
// POINT:LABELS (11)". The frames are laid out with the header's count; the
// file size decides when the two disagree, and labels that are missing get
// generated names.
void TestC3dReader::pointCountDisagreement()
{
    const QString relative = QStringLiteral("c3d/c3d.org/sample01/Eb015pi.c3d");
    MOTIONDEX_REQUIRE_SHARED_DATA(relative);
    const std::string original = sharedBytes(relative);
    const auto parameters = rawParameters(original);
    const Take reference = C3dReader::parse(original, "Eb015pi.c3d", rawOptions());
    QCOMPARE(reference.attributeCount(), Eigen::Index(78));
    const std::size_t used = parameters.at("POINT:USED").dataAt;

    std::string bytes = original;
    putI16At(bytes, used, 27); // one more than the header's 26 (and than the data hold)
    QVERIFY(sameTake(C3dReader::parse(bytes, "used27.c3d", rawOptions()), reference));

    bytes = original;
    putI16At(bytes, 2, 27); // the header says one more than POINT:USED: the frames do not fit it
    QVERIFY(sameTake(C3dReader::parse(bytes, "header27.c3d", rawOptions()), reference));

    bytes = original;
    bytes[parameters.at("POINT:LABELS").dimensionsAt + 1] = char(25); // 25 labels for 26 points
    Take take = C3dReader::parse(bytes, "labels25.c3d", rawOptions());
    QCOMPARE(take.channelNames[75], std::string("POINT26.x"));
    QCOMPARE(take.channelNames[72], reference.channelNames[72]);
    QVERIFY((take.frames.array() == reference.frames.array()).all());

    // Neither count fits the data: refused, naming both.
    bytes = original;
    putI16At(bytes, used, 27);
    putI16At(bytes, 2, 28);
    const auto error = inputErrorFrom([&] { C3dReader::parse(bytes, "neither.c3d", rawOptions()); });
    QVERIFY(error);
    QCOMPARE(error->file(), std::string("neither.c3d"));
    QCOMPARE(error->where(), std::string("parameter POINT:FRAMES"));
    QVERIFY2(QString::fromStdString(error->reason()).contains(QLatin1String("byte 2")), error->what());
    QVERIFY2(QString::fromStdString(error->reason()).contains(QLatin1String("POINT:USED: 27")), error->what());
}

// POINT:SCALE that is NaN, infinite or zero is refused, naming the parameter,
// instead of silently replaced by the header's copy; float data only use its sign.
void TestC3dReader::pointScaleMustBeUsable_data()
{
    QTest::addColumn<QString>("relative");
    QTest::addColumn<float>("scale");
    QTest::addColumn<bool>("refused");
    const QString intFile = QStringLiteral("c3d/c3d.org/sample02/pc_int.c3d");
    const QString floatFile = QStringLiteral("c3d/c3d.org/sample02/pc_real.c3d");
    QTest::newRow("int NaN") << intFile << std::nanf("") << true;
    QTest::newRow("int +Inf") << intFile << float(INFINITY) << true;
    QTest::newRow("int zero") << intFile << 0.0f << true;
    QTest::newRow("float NaN") << floatFile << std::nanf("") << true;
    QTest::newRow("float zero") << floatFile << -0.0f << true;
    QTest::newRow("float -Inf") << floatFile << -float(INFINITY) << false;
    QTest::newRow("float -1000") << floatFile << -1000.0f << false;
}

void TestC3dReader::pointScaleMustBeUsable()
{
    QFETCH(QString, relative);
    QFETCH(float, scale);
    QFETCH(bool, refused);
    MOTIONDEX_REQUIRE_SHARED_DATA(relative);
    const std::string original = sharedBytes(relative);
    std::string bytes = original;
    putF32At(bytes, rawParameters(bytes).at("POINT:SCALE").dataAt, scale);
    if (!refused) {
        QVERIFY(sameTake(C3dReader::parse(bytes, "scale.c3d", rawOptions()),
                         C3dReader::parse(original, "scale.c3d", rawOptions())));
        return;
    }
    const auto error = inputErrorFrom([&] { C3dReader::parse(bytes, "scale.c3d", rawOptions()); });
    QVERIFY(error);
    QCOMPARE(error->file(), std::string("scale.c3d"));
    QCOMPARE(error->where(), std::string("parameter POINT:SCALE"));
}

void TestC3dReader::zeroRatesAreRefused()
{
    const QString relative = QStringLiteral("c3d/c3d.org/sample01/Eb015pi.c3d");
    MOTIONDEX_REQUIRE_SHARED_DATA(relative);
    const std::string original = sharedBytes(relative);
    const auto parameters = rawParameters(original);
    std::string bytes = original;
    putF32At(bytes, parameters.at("POINT:RATE").dataAt, 0.0f);
    for (const ReadOptions &options : {rawOptions(), analogOptions()}) {
        const auto error = inputErrorFrom([&] { C3dReader::parse(bytes, "rate0.c3d", options); });
        QVERIFY(error);
        QCOMPARE(error->where(), std::string("parameter POINT:RATE"));
        QVERIFY2(QString::fromStdString(error->reason()).contains(QLatin1String("outside")), error->what());
    }
    bytes = original;
    putF32At(bytes, parameters.at("ANALOG:RATE").dataAt, 0.0f);
    const auto error = inputErrorFrom([&] { C3dReader::parse(bytes, "analog0.c3d", analogOptions()); });
    QVERIFY(error);
    QCOMPARE(error->where(), std::string("parameter ANALOG:RATE"));
    QVERIFY(C3dReader::parse(bytes, "analog0.c3d", rawOptions()).frameCount() == 450); // the points need no analog rate
}

// Analog channels of a real file against a decode of the raw bytes done here:
// value = (raw − ANALOG:OFFSET[c]) × ANALOG:SCALE[c] × ANALOG:GEN_SCALE.
void TestC3dReader::readsAnalogChannels_data()
{
    QTest::addColumn<QString>("relative");
    QTest::addColumn<int>("points");
    QTest::addColumn<int>("channels");
    QTest::addColumn<int>("perFrame");
    QTest::addColumn<int>("frames");
    QTest::addColumn<double>("rate");
    QTest::addColumn<QString>("firstLabel");
    QTest::newRow("Eb015pi (Intel int)") << "c3d/c3d.org/sample01/Eb015pi.c3d" << 26 << 16 << 4 << 450 << 200.0
                                         << "FX1";
    QTest::newRow("Gait (DEC int)") << "c3d/others/Gait.c3d" << 33 << 28 << 10 << 487 << 1000.0 << "F1X";
}

void TestC3dReader::readsAnalogChannels()
{
    QFETCH(QString, relative);
    QFETCH(int, points);
    QFETCH(int, channels);
    QFETCH(int, perFrame);
    QFETCH(int, frames);
    QFETCH(double, rate);
    QFETCH(QString, firstLabel);
    MOTIONDEX_REQUIRE_SHARED_DATA(relative);
    const std::string bytes = sharedBytes(relative);
    const auto parameters = rawParameters(bytes);
    const bool dec = std::uint8_t(bytes[512 + 3]) == 85;
    const auto f32 = [&](std::size_t at) { return dec ? vaxF32(bytes, at) : double(intelF32(bytes, at)); };

    const Take take = C3dReader().read(sharedDataPath(relative).toStdString(), analogOptions());
    QCOMPARE(take.attributeCount(), Eigen::Index(channels));
    QCOMPARE(take.frameCount(), Eigen::Index(frames * perFrame));
    QCOMPARE(take.frameRate, rate);
    QCOMPARE(take.channelNames.size(), std::size_t(channels));
    QCOMPARE(QString::fromStdString(take.channelNames.front()), firstLabel);
    QVERIFY(take.frames.allFinite());

    const std::size_t dataStart = (std::size_t(le16(bytes, parameters.at("POINT:DATA_START").dataAt)) - 1) * 512;
    const std::size_t frameBytes = std::size_t(points * 4 + channels * perFrame) * 2;
    const double general = f32(parameters.at("ANALOG:GEN_SCALE").dataAt);
    for (int row : {0, 1, perFrame + 3, frames * perFrame - 1}) {
        for (int c : {0, 2, channels - 1}) {
            const int frame = row / perFrame;
            const int sample = row % perFrame;
            const std::size_t at = dataStart + std::size_t(frame) * frameBytes + std::size_t(points) * 8
                                   + std::size_t(sample * channels + c) * 2;
            const double raw = std::int16_t(le16(bytes, at));
            const double offset = std::int16_t(le16(bytes, parameters.at("ANALOG:OFFSET").dataAt + 2 * std::size_t(c)));
            const double scale = f32(parameters.at("ANALOG:SCALE").dataAt + 4 * std::size_t(c));
            QCOMPARE(take.frames(row, c), (raw - offset) * scale * general);
        }
    }
}

// Labels: repeats made unique, blanks generated.
void TestC3dReader::analogLabelsAreUnique()
{
    const QString relative = QStringLiteral("c3d/c3d.org/sample01/Eb015pi.c3d");
    MOTIONDEX_REQUIRE_SHARED_DATA(relative);
    std::string bytes = sharedBytes(relative);
    const std::size_t labels = rawParameters(bytes).at("ANALOG:LABELS").dataAt; // 4 characters each
    bytes.replace(labels, 8, "FY1 FY1 ");
    bytes.replace(labels + 8, 4, "    ");
    const Take take = C3dReader::parse(bytes, "labels.c3d", analogOptions());
    QCOMPARE(take.channelNames[0], std::string("FY1"));
    QCOMPARE(take.channelNames[1], std::string("FY1_2"));
    QCOMPARE(take.channelNames[2], std::string("ANALOG3"));
    QCOMPARE(take.channelNames[3], std::string("MX1"));
}

namespace {

// Eb015pi without its 3D points: POINT:USED and header word 2 are 0 and each
// frame holds only its 64 analog words.
std::string analogOnly(const std::string &original)
{
    const auto parameters = rawParameters(original);
    std::string bytes = original.substr(0, 5120);
    putI16At(bytes, parameters.at("POINT:USED").dataAt, 0);
    putI16At(bytes, 2, 0);
    for (std::size_t frame = 0; frame < 450; ++frame)
        bytes += original.substr(5120 + frame * 336 + 26 * 8, 128);
    bytes.resize((bytes.size() + 511) / 512 * 512, '\0');
    return bytes;
}

} // namespace

void TestC3dReader::readsAnalogOnlyFile()
{
    const QString relative = QStringLiteral("c3d/c3d.org/sample01/Eb015pi.c3d");
    MOTIONDEX_REQUIRE_SHARED_DATA(relative);
    const std::string original = sharedBytes(relative);
    const std::string bytes = analogOnly(original);
    QVERIFY(sameTake(C3dReader::parse(bytes, "analog-only.c3d", analogOptions()),
                     C3dReader::parse(original, "analog-only.c3d", analogOptions())));

    const auto error = inputErrorFrom([&] { C3dReader::parse(bytes, "analog-only.c3d", rawOptions()); });
    QVERIFY(error);
    QCOMPARE(error->file(), std::string("analog-only.c3d"));
    QCOMPARE(error->where(), std::string("parameter POINT:USED"));
    const QString reason = QString::fromStdString(error->reason());
    QVERIFY2(reason.contains(QLatin1String("only 16 analog channels")), error->what());
    QVERIFY2(reason.contains(QLatin1String("--c3d analog")), error->what());

    // A file with points and no analog channels says so when analog is asked for.
    C3dBuilder builder = smallTake(3, {"A"});
    const auto none = inputErrorFrom([&] { C3dReader::parse(builder.build(), "points.c3d", analogOptions()); });
    QVERIFY(none);
    QVERIFY2(QString::fromStdString(none->reason()).contains(QLatin1String("no analog channels")), none->what());
}

// The limits hold for analog takes and are checked before the samples are allocated.
void TestC3dReader::analogLimits()
{
    const QString relative = QStringLiteral("c3d/c3d.org/sample01/Eb015pi.c3d");
    MOTIONDEX_REQUIRE_SHARED_DATA(relative);
    const std::string original = analogOnly(sharedBytes(relative));
    const auto parameters = rawParameters(original);

    ReadOptions options = analogOptions();
    options.resampleRate = 1e6; // 1800 samples at 200 Hz become 9 million rows of 16 channels
    auto error = inputErrorFrom([&] { C3dReader::parse(original, "fast.c3d", options); });
    QVERIFY(error);
    QCOMPARE(error->where(), std::string("parameter ANALOG:RATE"));
    QVERIFY2(QString::fromStdString(error->reason()).contains(QLatin1String("values per take")), error->what());

    // 10001 channels of one sample a frame, in 2 frames: fits the file, not the channel limit.
    std::string bytes = original;
    putI16At(bytes, parameters.at("ANALOG:USED").dataAt, 10001);
    putF32At(bytes, parameters.at("ANALOG:RATE").dataAt, 50.0f);
    putI16At(bytes, parameters.at("POINT:FRAMES").dataAt, 2);
    putI16At(bytes, 8, 2);
    error = inputErrorFrom([&] { C3dReader::parse(bytes, "wide.c3d", analogOptions()); });
    QVERIFY(error);
    QCOMPARE(error->where(), std::string("parameter ANALOG:USED"));
    QVERIFY2(QString::fromStdString(error->reason()).contains(QLatin1String("limit of 10000 channels")), error->what());
}

// Issue: "check the magic first". A 64 MiB file named .c3d that is not C3D is
// refused from its header: the reader must not read (and hold) the whole file.
void TestC3dReader::foreignFileRefusedFromItsHeader()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString path = dir.filePath(QStringLiteral("x.c3d"));
    {
        QFile file(path);
        QVERIFY(file.open(QIODevice::WriteOnly));
        QVERIFY(file.write("HIERARCHY\nROOT hips\n") > 0);
        QVERIFY(file.resize(qint64(64) << 20)); // sparse: no disk used
    }
#ifdef Q_OS_LINUX
    rusage before{};
    getrusage(RUSAGE_SELF, &before);
#endif
    QElapsedTimer timer;
    timer.start();
    const auto error = inputErrorFrom([&] { ReaderRegistry::instance().read(path.toStdString(), rawOptions()); });
    const qint64 elapsed = timer.elapsed();
    QVERIFY(error);
    QCOMPARE(error->file(), path.toStdString());
    QCOMPARE(error->where(), std::string("byte 1")); // offsets count from 0: the second byte
    QVERIFY2(QString::fromStdString(error->reason()).contains(QLatin1String("the second byte is 73")), error->what());
#ifdef Q_OS_LINUX
    rusage after{};
    getrusage(RUSAGE_SELF, &after);
    // Reading the whole file would raise the peak by its 64 MiB (ru_maxrss is in KiB).
    QVERIFY2(after.ru_maxrss - before.ru_maxrss < 16 * 1024,
             qPrintable(QStringLiteral("peak memory grew by %1 KiB").arg(after.ru_maxrss - before.ru_maxrss)));
#endif
    QVERIFY2(elapsed < 2000, qPrintable(QStringLiteral("%1 ms").arg(elapsed)));
}

QTEST_GUILESS_MAIN(TestC3dReader)
#include "tst_c3d_reader.moc"
