// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "input_error.h"
#include "input_normalisation.h"
#include "reader_registry.h"
#include "trc_reader.h"

#include <QFile>
#include <QObject>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <optional>
#include <string>
#include <vector>

using namespace motiondex;

namespace {

const std::string samples = MOTIONDEX_TEST_SAMPLES "/trc/";

// World coordinates as the file has them.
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

int column(const Take &take, const std::string &name)
{
    for (std::size_t c = 0; c < take.channelNames.size(); ++c)
        if (take.channelNames[c] == name)
            return int(c);
    return -1;
}

std::string joined(const std::vector<std::string> &lines)
{
    std::string text;
    for (const std::string &line : lines)
        text += line + "\n";
    return text;
}

// A small TRC file written from the format's description: two markers A and
// B, three frames; lines 1–5 are the header, frames start on line 6.
struct TrcText
{
    std::string first = "PathFileType\t4\t(X/Y/Z)\tsmall.trc";
    std::string keys =
        "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\tOrigNumFrames";
    std::string values = "100\t100\t3\t2\tmm\t100\t1\t3";
    std::string names = "Frame#\tTime\tA\t\t\tB\t\t";
    std::string axes = "\t\tX1\tY1\tZ1\tX2\tY2\tZ2";
    std::vector<std::string> frames = {"1\t0.00\t1\t2\t3\t4\t5\t6", "2\t0.01\t1.5\t2\t3\t4\t5\t7",
                                       "3\t0.02\t2\t2\t3\t4\t5\t8"};

    std::string text() const
    {
        std::vector<std::string> lines = {first, keys, values, names, axes};
        lines.insert(lines.end(), frames.begin(), frames.end());
        return joined(lines);
    }
};

std::string readAll(const std::string &path)
{
    QFile file(QString::fromStdString(path));
    if (!file.open(QIODevice::ReadOnly))
        return {};
    return file.readAll().toStdString();
}

} // namespace

class TrcReaderTest : public QObject
{
    Q_OBJECT

private slots:
    // OpenSim's example: marker1 is missing in frame 1 (empty fields),
    // marker2 in frame 3 ("Nan nan NAN"); 5 frames at 100 Hz, in metres.
    void openSimExampleLoadsWithGapsFilled()
    {
        const Take take = ReaderRegistry::instance().read(samples + "exampleFormat.trc", rawOptions());
        QCOMPARE(take.frameCount(), 5);
        QCOMPARE(take.attributeCount(), 9);
        QCOMPARE(take.frameRate, 100.0);
        QCOMPARE(take.channelNames.front(), std::string("marker1.x"));
        QCOMPARE(take.channelNames.back(), std::string("marker3.z"));
        // Frame 1's missing marker1 holds frame 2's -0.273 0.0745 -1.57.
        QCOMPARE(take.frames(0, column(take, "marker1.x")), -0.273);
        QCOMPARE(take.frames(0, column(take, "marker1.y")), 0.0745);
        // Frame 3's NaN marker2 lies between frames 2 and 4 (both -0.152 0.245 -1.71).
        QCOMPARE(take.frames(2, column(take, "marker2.y")), 0.245);
        QCOMPARE(take.frames(4, column(take, "marker3.z")), -1.7);
    }

    void gapsAreAnErrorWhenFillingIsOff()
    {
        ReadOptions options = rawOptions();
        options.fillGaps = false;
        const auto error = inputErrorFrom(
            [&] { TrcReader::parse(readAll(samples + "exampleFormat.trc"), "e.trc", options); });
        QVERIFY(error);
        QCOMPARE(error->where(), std::string("frame 1, point marker1"));
    }

    // gait10dof18musc walk: 10 frames of 41 markers at 60 Hz, values padded
    // with spaces ("       10").
    void openSimGaitLoads()
    {
        const Take take = ReaderRegistry::instance().read(samples + "gait10dof18musc_walk_CRLF_line_ending.trc",
                                                          rawOptions());
        QCOMPARE(take.frameCount(), 10);
        QCOMPARE(take.attributeCount(), 123);
        QCOMPARE(take.frameRate, 60.0);
        QCOMPARE(take.channelNames[0], std::string("R.ASIS.x"));
        QCOMPARE(take.channelNames[3], std::string("L.ASIS.x"));
        QCOMPARE(take.frames(0, 0), 617.247620);
        QCOMPARE(take.frames(0, 1), 1055.275020);
        QCOMPARE(take.frames(0, 2), 170.781980);
        QCOMPARE(take.frames(9, 0), 637.739260);
        QCOMPARE(take.frames(1, 4), 1042.278560);  // L.ASIS.y, frame 2
        QCOMPARE(take.frames(1, 120), 750.679810); // the 41st marker's x, frame 2
    }

    // The same file with CRLF line ends reads the same.
    void crlfLineEndsReadTheSame()
    {
        const std::string lf = readAll(samples + "gait10dof18musc_walk_CRLF_line_ending.trc");
        QVERIFY(!lf.empty());
        std::string crlf;
        for (char c : lf)
            crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
        const Take a = TrcReader::parse(lf, "lf.trc", rawOptions());
        const Take b = TrcReader::parse(crlf, "crlf.trc", rawOptions());
        QCOMPARE(b.channelNames, a.channelNames);
        QVERIFY(a.frames == b.frames);
    }

    // Mokka's export: 464 frames of 40 markers at 250 Hz, frame 1 all empty,
    // every marker appearing late (LTH3 from frame 58, STRN only in 464).
    void mokkaExportWithLeadingGaps()
    {
        const Take take = ReaderRegistry::instance().read(samples + "dataWithBlanksForMissingMarkers.trc",
                                                          rawOptions());
        QCOMPARE(take.frameCount(), 464);
        QCOMPARE(take.attributeCount(), 120);
        QCOMPARE(take.frameRate, 250.0);
        QCOMPARE(take.channelNames[0], std::string("LTH3.x"));
        QCOMPARE(take.frames(0, 0), 4302.32861);  // held from frame 58
        QCOMPARE(take.frames(57, 0), 4302.32861); // frame 58 itself
        QCOMPARE(take.frames(99, 0), 4133.86084); // frame 100
        const int strn = column(take, "STRN.x");
        QVERIFY(strn >= 0);
        QCOMPARE(take.frames(0, strn), 1527.12109);
        QCOMPARE(take.frames(463, strn + 2), 1266.70435);
    }

    // Root-relative (the default) subtracts the centroid of the visible
    // markers: in the last frame all 40 are visible, so each axis sums to 0.
    void rootRelativeCentresOnVisibleMarkers()
    {
        const Take take = ReaderRegistry::instance().read(samples + "dataWithBlanksForMissingMarkers.trc");
        for (int axis = 0; axis < 3; ++axis) {
            double sum = 0.0;
            for (int marker = 0; marker < 40; ++marker)
                sum += take.frames(463, 3 * marker + axis);
            QVERIFY2(std::abs(sum) < 1e-6, qPrintable(QString::number(sum)));
        }
    }

    // A gap inside the take is interpolated linearly (as C3D's).
    void interiorGapIsInterpolated()
    {
        for (const char *missing : {"\t\t", "NaN\tNaN\tNaN"}) {
            TrcText trc;
            trc.frames[1] = std::string("2\t0.01\t") + missing + "\t4\t5\t7";
            const Take take = TrcReader::parse(trc.text(), "gap.trc", rawOptions());
            QCOMPARE(take.frames(1, 0), 1.5);
            QCOMPARE(take.frames(1, 1), 2.0);
            QCOMPARE(take.frames(1, 5), 7.0);
        }
    }

    void registryFindsTrcByContentAndCountsItAsBodyCapture()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("markers.data"));
        QFile file(path);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write(QByteArray::fromStdString(TrcText().text()));
        file.close();
        const TakeReader *reader = ReaderRegistry::instance().readerFor(path.toStdString());
        QVERIFY(reader);
        QCOMPARE(reader->formatName(), std::string("TRC"));
        QCOMPARE(ReaderRegistry::instance().readerFor("walk.TRC")->formatName(), std::string("TRC"));
        QVERIFY(isBodyCaptureSource("walk.trc"));
        QCOMPARE(defaultNormalisationFor({"a.trc", "b.trc", "c.csv"}), Normalisation::None);
    }

    void fileWithNulByteIsRefusedNamingTheFile()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("nul.trc"));
        QFile file(path);
        QVERIFY(file.open(QIODevice::WriteOnly));
        std::string text = TrcText().text();
        text[text.size() / 2] = '\0';
        file.write(text.data(), qint64(text.size()));
        file.close();
        const auto error = inputErrorFrom([&] { ReaderRegistry::instance().read(path.toStdString()); });
        QVERIFY(error);
        QCOMPARE(error->file(), path.toStdString());
        QVERIFY(!error->where().empty());
    }

    void malformedInputNamesThePlace_data()
    {
        QTest::addColumn<QString>("text");
        QTest::addColumn<QString>("where");
        QTest::addColumn<QString>("reason");
        const auto add = [](const char *name, const TrcText &trc, const char *where, const char *reason) {
            QTest::newRow(name) << QString::fromStdString(trc.text()) << where << reason;
        };
        TrcText trc;
        QTest::newRow("empty file") << QString() << ""
                                    << "empty";
        QTest::newRow("truncated header") << QString::fromStdString(joined({trc.first, trc.keys})) << "line 3"
                                          << "ends inside the header";
        QTest::newRow("header without the marker lines")
            << QString::fromStdString(joined({trc.first, trc.keys, trc.values})) << "line 4"
            << "ends inside the header";
        trc.first = "PathFile 4";
        add("not a TRC file", trc, "line 1", "PathFileType");
        trc = {};
        trc.keys = "Rate\tFrames";
        add("wrong header keys", trc, "line 2", "DataRate");
        trc = {};
        for (int i = 0; i < 65; ++i)
            trc.keys += "\tExtra";
        add("too many header keys", trc, "line 2", "more than 64 header keys");
        trc = {};
        trc.values = "100\t100\t3\t2\tmm\t100\t1";
        add("header values missing", trc, "line 3", "7 header values");
        trc = {};
        trc.values = "fast\t100\t3\t2\tmm\t100\t1\t3";
        add("rate not a number", trc, "line 3, column 1", "not a number");
        trc.values = "nan\t100\t3\t2\tmm\t100\t1\t3";
        add("rate NaN", trc, "line 3, column 1", "outside");
        trc.values = "inf\t100\t3\t2\tmm\t100\t1\t3";
        add("rate infinite", trc, "line 3, column 1", "outside");
        trc.values = "100\t100\t3.5\t2\tmm\t100\t1\t3";
        add("frame count not whole", trc, "line 3, column 3", "whole number");
        trc.values = "100\t100\t1000000000\t2\tmm\t100\t1\t3";
        add("huge frame count", trc, "line 3, column 3", "can hold at most");
        trc.values = "100\t100\t1\t2\tmm\t100\t1\t3";
        add("one frame", trc, "line 3, column 3", "at least two");
        trc.values = "100\t100\t3\t0\tmm\t100\t1\t3";
        add("no markers", trc, "line 3, column 4", "no markers");
        trc.values = "100\t100\t3\t9999999\tmm\t100\t1\t3";
        add("huge marker count", trc, "line 3, column 4", "limit");
        trc.values = "100\t100\t3\t3\tmm\t100\t1\t3";
        add("more markers declared than named", trc, "line 4", "2 marker names but NumMarkers declares 3");
        trc = {};
        trc.values = "100\t100\t3\t1\tmm\t100\t1\t3";
        add("more markers named than declared", trc, "line 4, column 6", "more marker names");
        trc = {};
        trc.names = "Frame#\tTime\tA\t\t\tA\t\t";
        add("marker named twice", trc, "line 4, column 6", "named twice");
        trc = {};
        trc.names = "Time\tFrame#\tA\t\t\tB\t\t";
        add("no Frame# column", trc, "line 4", "Frame#");
        trc = {};
        trc.axes = "\t\tX1\tY1\tZ1\tX2\tY2";
        add("coordinate names missing", trc, "line 5", "5 coordinate names");
        trc = {};
        trc.frames[0] = "1\t0.00\t1\t2\t3\t4\t5";
        add("frame with too few columns", trc, "line 6", "has 7 columns but 2 markers need 8");
        trc.frames[0] = "1\t0.00\t1\t2\t3\t4\t5\t6\t7";
        add("frame with too many columns", trc, "line 6", "has 9 columns");
        trc.frames[0] = "1\t0.00\t1\t2\t3\t4\t5\t6" + std::string(100000, '\t') + "9";
        add("frame with a value after a flood of tabs", trc, "line 6", "has 100008 columns");
        trc.frames[0] = "1\t0.00\t1\t2\tthree\t4\t5\t6";
        add("non-numeric coordinate", trc, "line 6, column 5", "not a number: 'three'");
        trc.frames[0] = "1\t0.00\t1\t2\t3\t4\tinf\t6";
        add("infinite coordinate", trc, "line 6, column 7", "not finite");
        trc.frames[0] = "1\t0.00\t1\t2\t3\t-Infinity\t5\t6";
        add("negative infinite coordinate", trc, "line 6, column 6", "not finite");
        trc.frames[0] = "1\t0.00\t1\t\t3\t4\t5\t6";
        add("partly missing marker", trc, "line 6, column 4", "some of its coordinates");
        trc.frames[0] = "1\t0.00\t1\tNaN\t3\t4\t5\t6";
        add("partly NaN marker", trc, "line 6, column 4", "some of its coordinates");
        trc.frames[0] = "one\t0.00\t1\t2\t3\t4\t5\t6";
        add("frame number not a number", trc, "line 6, column 1", "frame number");
        trc.frames[0] = "1\tnan\t1\t2\t3\t4\t5\t6";
        add("time NaN", trc, "line 6, column 2", "time");
        trc = {};
        trc.frames.push_back("4\t0.03\t1\t2\t3\t4\t5\t6");
        add("more frames than declared", trc, "line 9", "more frame lines than the 3");
        trc = {};
        trc.frames.pop_back();
        add("fewer frames than declared", trc, "line 8", "ends after 2 of the 3 frames");
        trc = {};
        trc.frames = {"1\t0\t\t\t\t\t\t", "2\t0.01\tnan\tnan\tnan\t\t\t", "3\t0.02\t\t\t\tNaN\tNaN\tNaN"};
        add("no marker ever visible", trc, "", "no marker is valid in any frame");
    }

    void malformedInputNamesThePlace()
    {
        QFETCH(QString, text);
        QFETCH(QString, where);
        QFETCH(QString, reason);
        const std::string input = text.toStdString();
        const auto error = inputErrorFrom([&] { TrcReader::parse(input, "bad.trc", rawOptions()); });
        QVERIFY2(error, "the input was accepted");
        QCOMPARE(error->file(), std::string("bad.trc"));
        QCOMPARE(QString::fromStdString(error->where()), where);
        QVERIFY2(QString::fromStdString(error->reason()).contains(reason), error->what());
    }
};

QTEST_GUILESS_MAIN(TrcReaderTest)
#include "tst_trc_reader.moc"
