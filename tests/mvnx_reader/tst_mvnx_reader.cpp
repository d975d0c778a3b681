// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "input_error.h"
#include "input_normalisation.h"
#include "mvnx_reader.h"
#include "reader_registry.h"

#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <QTest>

#include <cmath>
#include <optional>
#include <string>

using namespace motiondex;

namespace {

const std::string sample = MOTIONDEX_TEST_SAMPLES "/mvnx/test_mocap_10frames.mvnx";

// World positions in the Y-up frame, unnormalised.
ReadOptions rawOptions()
{
    ReadOptions options;
    options.rootRelative = false;
    options.alignHeading = false;
    options.scaleByHeight = false;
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

// A small MVNX document written from the format's description (not an Xsens
// export): two segments joined by one joint, an identity calibration frame on
// line 12 and normal frames on lines 13 and 14.
// (Plain literals: moc misreads a raw string literal holding this.)
const char *const smallMvnx =
    "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    "<mvnx xmlns=\"http://www.xsens.com/mvn/mvnx\" version=\"4\">\n"
    "<subject label=\"s\" frameRate=\"60\" segmentCount=\"2\">\n"
    "<segments>\n"
    "<segment label=\"Pelvis\" id=\"1\"/>\n"
    "<segment label=\"Head\" id=\"2\"/>\n"
    "</segments>\n"
    "<joints>\n"
    "<joint label=\"jNeck\"><connector1>Pelvis/jNeck</connector1><connector2>Head/jNeck</connector2></joint>\n"
    "</joints>\n"
    "<frames segmentCount=\"2\">\n"
    "<frame time=\"0\" type=\"identity\"><orientation>1 0 0 0 1 0 0 0</orientation><position>0 0 0 0 0 "
    "1</position></frame>\n"
    "<frame time=\"0\" index=\"0\" type=\"normal\"><orientation>1 0 0 0 1 0 0 0</orientation><position>0 0 1 0 0 "
    "1.6</position></frame>\n"
    "<frame time=\"17\" index=\"1\" type=\"normal\"><orientation>1 0 0 0 1 0 0 0</orientation><position>0.1 0 1 0.1 0 "
    "1.6</position></frame>\n"
    "</frames>\n"
    "</subject>\n"
    "</mvnx>\n";

std::string replaced(std::string text, const std::string &from, const std::string &to)
{
    const auto at = text.find(from);
    if (at == std::string::npos)
        qFatal("test template lacks '%s'", from.c_str());
    return text.replace(at, from.size(), to);
}

} // namespace

class MvnxReaderTest : public QObject
{
    Q_OBJECT

private slots:
    // Xsens MVN 2018 export (blender-mvnx-io's test_mocap.mvnx, cut to its
    // first 10 normal frames): 23 segments at 60 Hz after three calibration
    // frames.
    void xsensExportLoads()
    {
        const Take take = ReaderRegistry::instance().read(sample, rawOptions());
        QCOMPARE(take.frameCount(), 10);
        QCOMPARE(take.attributeCount(), 69);
        QCOMPARE(take.frameRate, 60.0);
        QCOMPARE(take.channelNames[0], std::string("Pelvis.x"));
        QCOMPARE(take.channelNames[3], std::string("L5.x"));
        QCOMPARE(take.channelNames[68], std::string("LeftToe.z"));
        // Frame index 0 gives Pelvis at (-0, 0, -0.000657), not the identity
        // frame's (0, 0, 0.865664): MVN z is the take's y.
        QCOMPARE(take.frames(0, 1), -0.000657);
        // L5 at MVN (-0.033633, -0.000382, 0.109272) -> (x, z, -y).
        QCOMPARE(take.frames(0, 3), -0.033633);
        QCOMPARE(take.frames(0, 4), 0.109272);
        QCOMPARE(take.frames(0, 5), 0.000382);
        // Frame index 1: L5 MVN y 0.001784.
        QCOMPARE(take.frames(1, 5), -0.001784);
    }

    // The defaults as for BVH: Pelvis-relative, heading-aligned and scaled by
    // the body size (about 1.6 m along the joints for an adult), so the Pelvis
    // is at the origin and nothing is far outside a unit body.
    void defaultsNormaliseLikeBvh()
    {
        const Take take = ReaderRegistry::instance().read(sample);
        QCOMPARE(take.frames.leftCols(3).cwiseAbs().maxCoeff(), 0.0);
        const double largest = take.frames.cwiseAbs().maxCoeff();
        QVERIFY2(largest > 0.2 && largest < 1.0, qPrintable(QString::number(largest)));
        // Scaling divides the Pelvis-relative positions by one positive number.
        ReadOptions unscaled;
        unscaled.scaleByHeight = false;
        const Take metres = ReaderRegistry::instance().read(sample, unscaled);
        const double size = metres.frames(0, 3 * 6 + 1) / take.frames(0, 3 * 6 + 1); // Head.y
        QVERIFY2(size > 1.2 && size < 2.5, qPrintable(QString::number(size)));
        QVERIFY((metres.frames / size - take.frames).cwiseAbs().maxCoeff() < 1e-12);
    }

    void registryAndNormalisationDefaults()
    {
        QCOMPARE(ReaderRegistry::instance().readerFor("take.MVNX")->formatName(), std::string("Xsens MVNX"));
        QVERIFY(isBodyCaptureSource("take.mvnx"));
        QCOMPARE(defaultNormalisationFor({"a.mvnx"}), Normalisation::None);
    }

    void smallDocumentReads()
    {
        const Take take = MvnxReader::parse(smallMvnx, "small.mvnx", rawOptions());
        QCOMPARE(take.frameCount(), 2);
        QCOMPARE(take.channelNames,
                 (std::vector<std::string>{"Pelvis.x", "Pelvis.y", "Pelvis.z", "Head.x", "Head.y", "Head.z"}));
        QCOMPARE(take.frames(1, 0), 0.1);
        QCOMPARE(take.frames(0, 4), 1.6);
        // Body size: Pelvis to Head, 0.6.
        ReadOptions scaled = rawOptions();
        scaled.scaleByHeight = true;
        QCOMPARE(MvnxReader::parse(smallMvnx, "small.mvnx", scaled).frames(0, 4), 1.6 / 0.6);
    }

    void jointAnglesAreRefused()
    {
        ReadOptions options;
        options.skeletal = SkeletalAttributes::JointAngles;
        const auto error = inputErrorFrom([&] { MvnxReader::parse(smallMvnx, "a.mvnx", options); });
        QVERIFY(error);
        QVERIFY(QString::fromStdString(error->reason()).contains(QLatin1String("joint angles")));
    }

    // Entity expansion ("billion laughs") stops at Qt's limit instead of
    // filling memory.
    void entityExpansionIsBounded()
    {
        std::string bomb = "<?xml version=\"1.0\"?>\n<!DOCTYPE mvnx [\n<!ENTITY a \"aaaaaaaaaaaaaaaaaaaa\">\n";
        for (int level = 1; level < 10; ++level) {
            bomb += "<!ENTITY " + std::string(1, char('a' + level)) + " \"";
            for (int i = 0; i < 10; ++i)
                bomb += "&" + std::string(1, char('a' + level - 1)) + ";";
            bomb += "\">\n";
        }
        bomb += "]>\n<mvnx><subject frameRate=\"60\">&j;</subject></mvnx>\n";
        QElapsedTimer timer;
        timer.start();
        const auto error = inputErrorFrom([&] { MvnxReader::parse(bomb, "bomb.mvnx", rawOptions()); });
        QVERIFY(error);
        QVERIFY2(timer.elapsed() < 5000, "expansion took too long");
        QCOMPARE(error->file(), std::string("bomb.mvnx"));
        QVERIFY(error->where().starts_with("line "));
    }

    void tooManySegmentsAreRefused()
    {
        std::string segments;
        for (int i = 0; i < 3400; ++i)
            segments += "<segment label=\"s" + std::to_string(i) + "\"/>\n";
        const std::string text = replaced(smallMvnx, "<segment label=\"Pelvis\" id=\"1\"/>", segments);
        const auto error = inputErrorFrom([&] { MvnxReader::parse(text, "many.mvnx", rawOptions()); });
        QVERIFY(error);
        QVERIFY2(error->where().starts_with("line 3338, column "),
                 error->what()); // segment 3334: the template has it from line 5
        QVERIFY(QString::fromStdString(error->reason()).contains(QLatin1String("limit")));
    }

    void malformedInputNamesThePlace_data()
    {
        QTest::addColumn<QString>("text");
        QTest::addColumn<QString>("where"); // the error's place starts with this
        QTest::addColumn<QString>("reason");
        const std::string doc = smallMvnx;
        const auto add = [](const char *name, const std::string &text, const char *where, const char *reason) {
            QTest::newRow(name) << QString::fromStdString(text) << where << reason;
        };
        add("empty file", "", "", "empty");
        add("not XML", "hello\n", "line 1, column ", "not well-formed");
        add("not well-formed", replaced(doc, "</frames>", ""), "line 16, column ", "not well-formed");
        add("truncated", doc.substr(0, doc.find("<frame time=\"17\"") + 30), "line 14, column ", "not well-formed");
        add("not MVNX", "<?xml version=\"1.0\"?>\n<svg/>\n", "line 3, column ", "no <subject>");
        add("no frames element",
            replaced(doc, doc.substr(doc.find("<frames"), doc.find("</frames>") + 10 - doc.find("<frames")), ""),
            "line 3, column ", "no <frames>");
        add("no frame rate", replaced(doc, " frameRate=\"60\"", ""), "line 3, column ", "no frameRate");
        add("frame rate not a number", replaced(doc, "frameRate=\"60\"", "frameRate=\"fast\""), "line 3, column ",
            "not a number");
        add("frame rate zero", replaced(doc, "frameRate=\"60\"", "frameRate=\"0\""), "line 3, column ", "outside");
        add("frame rate NaN", replaced(doc, "frameRate=\"60\"", "frameRate=\"nan\""), "line 3, column ", "outside");
        add("one normal frame", replaced(doc, "type=\"normal\"", "type=\"tpose\""), "line 3, column ",
            "1 frames of type 'normal'");
        add("position count wrong", replaced(doc, "0 0 1 0 0 1.6", "0 0 1 0 0"), "line 13, column ",
            "5 numbers but its segments need 6");
        add("position too long", replaced(doc, "0 0 1 0 0 1.6", "0 0 1 0 0 1.6 7"), "line 13, column ",
            "more than the 6 numbers");
        add("position not a number", replaced(doc, "0 0 1 0 0 1.6", "0 0 x 0 0 1.6"), "line 13, column ",
            "number 3 of <position> is not a number: 'x'");
        add("position padded past reason", replaced(doc, "0 0 1 0 0 1.6", "0 0 1 0 0 1.6" + std::string(9000, ' ')),
            "line 13, column ", "far more than 6 numbers take");
        add("position NaN", replaced(doc, "0 0 1 0 0 1.6", "0 0 1 NaN 0 1.6"), "line 13, column ",
            "number 4 of <position> is not finite");
        add("position infinite", replaced(doc, "0.1 0 1 0.1 0 1.6", "0.1 0 1 0.1 0 inf"), "line 14, column ",
            "not finite");
        add("normal frame without position", replaced(doc, "<position>0.1 0 1 0.1 0 1.6</position>", ""),
            "line 14, column ", "without <position>");
        add("two positions",
            replaced(doc, "<position>0.1 0 1 0.1 0 1.6</position>",
                     "<position>0.1 0 1 0.1 0 1.6</position><position>0 0 0 0 0 0</position>"),
            "line 14, column ", "a second <position>");
        add("zero root orientation",
            replaced(doc, "type=\"normal\"><orientation>1 0 0 0", "type=\"normal\"><orientation>0 0 0 0"),
            "line 13, column ", "zero quaternion");
        add("segment label twice", replaced(doc, "label=\"Head\"", "label=\"Pelvis\""), "line 6, column ",
            "used twice");
        add("segment without label", replaced(doc, "label=\"Head\" ", ""), "line 6, column ", "without a label");
        add("joint to an unknown segment", replaced(doc, "Head/jNeck", "Neck/jNeck"), "line 9, column ",
            "not both segments");
        add("joint without connectors", replaced(doc, "<connector2>Head/jNeck</connector2>", ""), "line 9, column ",
            "without <connector1> and <connector2>");
        add("segments not joined",
            replaced(doc, doc.substr(doc.find("<joint "), doc.find("</joint>") + 8 - doc.find("<joint ")), ""),
            "line 3, column ", "do not connect");
        add("frames before segments", replaced(doc, "<segments>", "<frames/><segments>"), "line 4, column ",
            "before any <segment>");
        // Found by fuzz_mvnx_reader: <frames> outside <subject> (not checked for segments), no
        // segments, an empty orientation: the root segment's quaternion was read from nothing.
        const std::string noSegments = replaced(
            doc, doc.substr(doc.find("<segments>"), doc.find("</segments>") + 11 - doc.find("<segments>")), "");
        add("frames outside the subject, no segment, empty orientation",
            replaced(replaced(replaced(noSegments, "<frames ", "<x><frames "), "</frames>", "</frames></x>"),
                     "type=\"normal\"><orientation>1 0 0 0 1 0 0 0</orientation>",
                     "type=\"normal\"><orientation></orientation>"),
            "line ", "an <orientation> before any <segment>");
        add("two subjects", replaced(doc, "</subject>", "</subject><subject frameRate=\"60\"></subject>"),
            "line 16, column ", "a second <subject>");
        std::string deep;
        for (int i = 0; i < 40; ++i)
            deep += "<a>";
        add("nested too deep", replaced(doc, "<segments>", deep), "line 4, column ", "nested more than 32");
    }

    // Heading alignment, scaling and root-relative positions are on, as by default.
    void malformedInputNamesThePlace()
    {
        QFETCH(QString, text);
        QFETCH(QString, where);
        QFETCH(QString, reason);
        const std::string input = text.toStdString();
        const auto error = inputErrorFrom([&] { MvnxReader::parse(input, "bad.mvnx", ReadOptions{}); });
        QVERIFY2(error, "the input was accepted");
        QCOMPARE(error->file(), std::string("bad.mvnx"));
        if (where.isEmpty())
            QCOMPARE(QString::fromStdString(error->where()), where);
        else
            QVERIFY2(QString::fromStdString(error->where()).startsWith(where), error->what());
        QVERIFY2(QString::fromStdString(error->reason()).contains(reason), error->what());
    }
};

QTEST_GUILESS_MAIN(MvnxReaderTest)
#include "tst_mvnx_reader.moc"
