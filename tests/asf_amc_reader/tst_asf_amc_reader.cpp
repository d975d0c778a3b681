// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "asf_amc_reader.h"
#include "input_error.h"
#include "reader_registry.h"
#include "shared_data.h"

#include <QDirIterator>
#include <QFile>
#include <QObject>
#include <QTemporaryDir>
#include <QTest>

#include <Eigen/Geometry>

#include <numbers>
#include <sstream>

using namespace motiondex;

namespace {

ReadOptions rawPositions()
{
    ReadOptions options;
    options.rootRelative = false;
    options.alignHeading = false;
    options.scaleByHeight = false;
    return options;
}

// A two-bone chain. The upper bone's axis frame is turned 90 degrees about Z,
// so its rx is a rotation about the world Y axis (C·Rx·C⁻¹): a reader that
// ignores C gets different positions.
const char *const chainAsf = R"(# hand-made
:version 1.10
:name chain
:units
  mass 1.0
  length 1.0
  angle deg
:documentation
  two bones
:root
   order TX TY TZ RZ RX RY
   axis XYZ
   position 0 0 0
   orientation 0 0 0
:bonedata
  begin
     id 1
     name upper
     direction 0 0 1
     length 10
     axis 0 0 90  XYZ
    dof rx ry
    limits (-180.0 180.0)
           (-180.0 180.0)
  end
  begin
     id 2
     name lower
     direction 0 0 1
     length 5
     axis 0 0 0 XYZ
    dof rx
    limits (-10.0 170.0)
  end
:hierarchy
  begin
    root upper
    upper lower
  end
)";

const char *const chainAmc = R"(#!OML:ASF chain.asf
:FULLY-SPECIFIED
:DEGREES
1
root 1 2 3 0 0 0
upper 0 0
lower 0
2
root 1 2 3 0 0 0
upper 90 0
lower 90
)";

// A body that branches at the root; root rotations listed RZ RX RY, so with
// Acclaim's fixed-axes order M = Ry·Rx·Rz and adding to RY turns the body
// about the vertical.
std::string bodyAsf(double scale)
{
    std::ostringstream out;
    out << ":version 1.10\n:name body\n:units\n  mass 1.0\n  length 0.45\n  angle deg\n:root\n"
           "  order TX TY TZ RZ RX RY\n  axis XYZ\n  position 0 0 0\n  orientation 0 0 0\n:bonedata\n";
    const auto bone = [&](int id, const char *name, const char *direction, double length, const char *axis) {
        out << "  begin\n    id " << id << "\n    name " << name << "\n    direction " << direction << "\n    length "
            << length * scale << "\n    axis " << axis << " XYZ\n    dof rx ry rz\n  end\n";
    };
    bone(1, "lfemur", "0.342 -0.940 0", 7, "0 0 20");
    bone(2, "ltibia", "0 -1 0", 7, "0 0 0");
    bone(3, "rfemur", "-0.342 -0.940 0", 7, "0 0 -20");
    bone(4, "rtibia", "0 -1 0", 7, "0 0 0");
    bone(5, "spine", "0 1 0", 9, "10 0 0");
    out << ":hierarchy\n  begin\n    root lfemur rfemur spine\n    lfemur ltibia\n    rfemur rtibia\n  end\n";
    return out.str();
}

std::string bodyAmc(double yawDegrees, const Eigen::Vector3d &shift, double scale, bool radians = false)
{
    const Eigen::Matrix3d turn =
        Eigen::AngleAxisd(yawDegrees * std::numbers::pi / 180.0, Eigen::Vector3d::UnitY()).toRotationMatrix();
    const double unit = radians ? std::numbers::pi / 180.0 : 1.0;
    std::ostringstream out;
    out.precision(17);
    out << ":FULLY-SPECIFIED\n" << (radians ? ":RADIANS\n" : ":DEGREES\n");
    for (int f = 0; f < 5; ++f) {
        const Eigen::Vector3d root = turn * (scale * Eigen::Vector3d(-2.0 + f, 16.0 - 0.3 * f, 5.0 + f)) + shift;
        out << f + 1 << "\nroot " << root.x() << ' ' << root.y() << ' ' << root.z() << ' ' << (12.0 - f) * unit << ' '
            << (-8.0 + 2 * f) * unit << ' ' << (40.0 + 5 * f + yawDegrees) * unit << '\n';
        const char *names[] = {"lfemur", "ltibia", "rfemur", "rtibia", "spine"};
        for (int b = 0; b < 5; ++b)
            out << names[b] << ' ' << (10.0 * b - 3 * f) * unit << ' ' << (4.0 - b + f) * unit << ' '
                << (-6.0 + 2 * b * f) * unit << '\n';
    }
    return out.str();
}

void writeFile(const QString &path, const std::string &text)
{
    QFile file(path);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write(text.data(), qint64(text.size()));
}

} // namespace

class TestAsfAmcReader : public QObject
{
    Q_OBJECT

private slots:
    void forwardKinematics()
    {
        const Take take = AsfAmcReader::parse(chainAsf, "chain.asf", chainAmc, "chain.amc", rawPositions());
        QCOMPARE(take.frameRate, 120.0);
        QCOMPARE(take.frameCount(), Eigen::Index(2));
        QCOMPARE(take.attributeCount(), Eigen::Index(9)); // root and two bone ends
        QCOMPARE(take.channelNames[3], std::string("upper.x"));
        Eigen::MatrixXd expected(2, 9);
        expected.row(0) << 1, 2, 3, 1, 2, 13, 1, 2, 18;
        // upper: C·Rx(90)·C⁻¹ with C = Rz(90) is Ry(90): (0,0,10) -> (10,0,0).
        // lower: Ry(90)·Rx(90)·(0,0,5) = Ry(90)·(0,-5,0) = (0,-5,0).
        expected.row(1) << 1, 2, 3, 11, 2, 3, 11, -3, 3;
        QVERIFY2((take.frames - expected).cwiseAbs().maxCoeff() < 1e-12, "forward kinematics differ");
    }

    void radiansGiveTheSamePositions()
    {
        std::string amc(chainAmc);
        amc.replace(amc.find(":DEGREES"), 8, ":RADIANS");
        const std::string half = std::to_string(std::numbers::pi / 2);
        amc.replace(amc.find("upper 90"), 8, "upper " + half);
        amc.replace(amc.find("lower 90"), 8, "lower " + half);
        const Take degrees = AsfAmcReader::parse(chainAsf, "chain.asf", chainAmc, "chain.amc", rawPositions());
        const Take radians = AsfAmcReader::parse(chainAsf, "chain.asf", amc, "chain.amc", rawPositions());
        QVERIFY((degrees.frames - radians.frames).cwiseAbs().maxCoeff() < 1e-5);

        const Take body = AsfAmcReader::parse(bodyAsf(1), "b.asf", bodyAmc(0, Eigen::Vector3d::Zero(), 1), "b.amc", {});
        const Take bodyRad = AsfAmcReader::parse(bodyAsf(1), "b.asf", bodyAmc(0, Eigen::Vector3d::Zero(), 1, true),
                                                 "b.amc", {});
        QVERIFY((body.frames - bodyRad.frames).cwiseAbs().maxCoeff() < 1e-9);
    }

    void jointAngles()
    {
        ReadOptions options;
        options.skeletal = SkeletalAttributes::JointAngles;
        const Take take = AsfAmcReader::parse(chainAsf, "chain.asf", chainAmc, "chain.amc", options);
        const std::vector<std::string> names{"root.rz", "root.rx", "root.ry", "upper.rx", "upper.ry", "lower.rx"};
        QCOMPARE(take.channelNames, names);
        QCOMPARE(take.frames(1, 3), 90.0);
        QCOMPARE(take.frames(1, 5), 90.0);
    }

    void sameMotionElsewhereGivesSameMatrix_data()
    {
        QTest::addColumn<double>("yaw");
        QTest::addColumn<double>("dx");
        QTest::addColumn<double>("dz");
        QTest::addColumn<double>("scale");
        QTest::newRow("turned") << 75.0 << 0.0 << 0.0 << 1.0;
        QTest::newRow("moved") << 0.0 << -40.0 << 300.0 << 1.0;
        QTest::newRow("turned, moved") << -160.0 << 12.0 << 5.0 << 1.0;
        QTest::newRow("taller, turned, moved") << 33.0 << 1.0 << -2.0 << 1.3;
    }
    void sameMotionElsewhereGivesSameMatrix()
    {
        QFETCH(double, yaw);
        QFETCH(double, dx);
        QFETCH(double, dz);
        QFETCH(double, scale);
        const Take reference = AsfAmcReader::parse(bodyAsf(1), "a.asf", bodyAmc(0, Eigen::Vector3d::Zero(), 1), "a.amc",
                                                   {});
        const Take other = AsfAmcReader::parse(bodyAsf(scale), "b.asf", bodyAmc(yaw, {dx, 0, dz}, scale), "b.amc", {});
        QVERIFY((reference.frames - other.frames).cwiseAbs().maxCoeff() < 1e-9);
        const Take rawA = AsfAmcReader::parse(bodyAsf(1), "a.asf", bodyAmc(0, Eigen::Vector3d::Zero(), 1), "a.amc",
                                              rawPositions());
        const Take rawB = AsfAmcReader::parse(bodyAsf(scale), "b.asf", bodyAmc(yaw, {dx, 0, dz}, scale), "b.amc",
                                              rawPositions());
        QVERIFY((rawA.frames - rawB.frames).cwiseAbs().maxCoeff() > 0.5);
    }

    void heightIsLongestPath()
    {
        // Chain: no branch, so the root is the body root; its longest path is 15.
        ReadOptions scaleOnly = rawPositions();
        scaleOnly.scaleByHeight = true;
        const Take raw = AsfAmcReader::parse(chainAsf, "chain.asf", chainAmc, "chain.amc", rawPositions());
        const Take scaled = AsfAmcReader::parse(chainAsf, "chain.asf", chainAmc, "chain.amc", scaleOnly);
        QVERIFY((scaled.frames * 15.0 - raw.frames).cwiseAbs().maxCoeff() < 1e-12);
    }

    void findsTheSkeleton_data()
    {
        QTest::addColumn<QStringList>("asfFiles");
        QTest::addColumn<QString>("amcFile");
        QTest::addColumn<QString>("expected"); // empty: no skeleton is found
        QTest::addColumn<double>("rate");
        QTest::newRow("same stem") << QStringList{"walk.asf", "other.asf"} << "walk.amc"
                                   << "walk.asf" << 120.0;
        QTest::newRow("upper-case .AMC") << QStringList{"walk.asf", "other.asf"} << "walk.AMC"
                                         << "walk.asf" << 120.0;
        QTest::newRow("HDM05 actor") << QStringList{"HDM_bd.asf", "HDM_bk.asf"} << "HDM_bd_kickLFront1Reps_001_120.amc"
                                     << "HDM_bd.asf" << 120.0;
        QTest::newRow("HDM05 rate from the name") << QStringList{"HDM_bk.asf"} << "HDM_bk_squat_002_60.amc"
                                                  << "HDM_bk.asf" << 60.0;
        QTest::newRow("CMU subject") << QStringList{"01.asf", "02.asf"} << "01_09.amc"
                                     << "01.asf" << 120.0;
        QTest::newRow("only one") << QStringList{"skeleton.asf"} << "take.amc"
                                  << "skeleton.asf" << 120.0;
        QTest::newRow("none") << QStringList{} << "take.amc" << QString() << 120.0;
        QTest::newRow("ambiguous") << QStringList{"a.asf", "b.asf"} << "take.amc" << QString() << 120.0;
    }
    void findsTheSkeleton()
    {
        QFETCH(QStringList, asfFiles);
        QFETCH(QString, amcFile);
        QFETCH(QString, expected);
        QFETCH(double, rate);
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        for (const QString &asf : asfFiles)
            writeFile(dir.filePath(asf), chainAsf);
        writeFile(dir.filePath(amcFile), chainAmc);
        const std::filesystem::path amc = dir.filePath(amcFile).toStdString();
        QCOMPARE(AsfAmcReader::frameRateFor(amc), rate);
        try {
            const Take take = ReaderRegistry::instance().read(amc);
            QVERIFY2(!expected.isEmpty(), "a skeleton was found where none fits");
            QCOMPARE(AsfAmcReader::findSkeletonFile(amc).filename().string(), expected.toStdString());
            QCOMPARE(take.frameRate, rate);
            QCOMPARE(take.performer, QFileInfo(expected).completeBaseName().toStdString());
        } catch (const InputError &error) {
            QVERIFY2(expected.isEmpty(), error.what());
            QCOMPARE(QString::fromStdString(error.file()), QString::fromStdString(amc.string()));
            QVERIFY(QString::fromStdString(error.reason()).contains(QStringLiteral(".asf")));
        }
    }

    void badMotion_data()
    {
        QTest::addColumn<QByteArray>("amc");
        QTest::addColumn<QString>("where");
        QTest::addColumn<QString>("reason");
        const QByteArray good(chainAmc);
        QTest::newRow("unknown bone") << QByteArray(good).replace("lower 90", "knee 90") << "line 11"
                                      << "unknown bone";
        QTest::newRow("truncated: bone missing") << good.left(good.indexOf("lower 90")) << "line 11"
                                                 << "frame 2 (line 8) has no values for 'lower'";
        QTest::newRow("too few values") << QByteArray(good).replace("upper 90 0", "upper 90") << "line 10"
                                        << "1 values";
        QTest::newRow("too many values") << QByteArray(good).replace("lower 90", "lower 90 1") << "line 11"
                                         << "2 values";
        QTest::newRow("non-numeric") << QByteArray(good).replace("upper 90 0", "upper 90 O") << "line 10, value 2"
                                     << "not a number";
        QTest::newRow("NaN") << QByteArray(good).replace("upper 90 0", "upper nan 0") << "line 10, value 1"
                             << "not finite";
        QTest::newRow("infinite") << QByteArray(good).replace("upper 90 0", "upper 1e999 0") << "line 10, value 1"
                                  << "not a number";
        QTest::newRow("bone twice") << QByteArray(good).replace("lower 90", "upper 1 2") << "line 11"
                                    << "twice";
        QTest::newRow("values before a frame") << QByteArray(good).replace(":DEGREES\n1\n", ":DEGREES\n") << "line 4"
                                               << "before the first frame";
        QTest::newRow("frame skipped") << QByteArray(good).replace("\n2\n", "\n3\n") << "line 8"
                                       << "follows frame 1";
        // Issue 13: lastNumber + 1 overflowed here (undefined; UBSan in the asan preset aborts on it).
        QTest::newRow("last frame number")
            << QByteArray(good).replace(":DEGREES\n1\n", ":DEGREES\n9223372036854775807\n") << "line 8"
            << "frame 2 follows frame 9223372036854775807";
        QTest::newRow("no frames") << QByteArray(":FULLY-SPECIFIED\n:DEGREES\n") << QString() << "no frames";
        QTest::newRow("one frame") << good.left(good.indexOf("\n2\n") + 1) << QString() << "single frame";
    }
    void badMotion()
    {
        QFETCH(QByteArray, amc);
        QFETCH(QString, where);
        QFETCH(QString, reason);
        try {
            AsfAmcReader::parse(chainAsf, "chain.asf", std::string_view(amc.constData(), std::size_t(amc.size())),
                                "bad.amc", {});
            QFAIL("bad input was accepted");
        } catch (const InputError &error) {
            QCOMPARE(QString::fromStdString(error.file()), QStringLiteral("bad.amc"));
            QVERIFY2(QString::fromStdString(error.where()).startsWith(where), error.what());
            QVERIFY2(QString::fromStdString(error.reason()).contains(reason), error.what());
        }
    }

    void badSkeleton_data()
    {
        QTest::addColumn<QByteArray>("asf");
        QTest::addColumn<QString>("where");
        QTest::addColumn<QString>("reason");
        const QByteArray good(chainAsf);
        QTest::newRow("bone not in hierarchy") << QByteArray(good).replace("    upper lower\n", "") << "line 26"
                                               << "not connected";
        QTest::newRow("parent loop") << QByteArray(good).replace("    root upper\n", "    lower upper\n") << "line 16"
                                     << "not connected";
        QTest::newRow("unknown bone in hierarchy")
            << QByteArray(good).replace("upper lower\n", "upper shin\n") << "line 38"
            << "unknown bone";
        QTest::newRow("second parent") << QByteArray(good).replace("upper lower\n", "upper lower\n    root lower\n")
                                       << "line 39"
                                       << "second parent";
        QTest::newRow("missing end") << QByteArray(good).replace("    limits (-10.0 170.0)\n  end\n", "") << "line 33"
                                     << "missing 'end'";
        QTest::newRow("duplicate bone") << QByteArray(good).replace("name lower", "name upper") << "line 26"
                                        << "twice";
        QTest::newRow("unknown dof") << QByteArray(good).replace("dof rx ry", "dof rx rw") << "line 22"
                                     << "unknown degree";
        QTest::newRow("bad axis order") << QByteArray(good).replace("0 0 90  XYZ", "0 0 90 XXY") << "line 21"
                                        << "axis order";
        QTest::newRow("non-numeric length") << QByteArray(good).replace("length 10", "length ten") << "line 20"
                                            << "finite number";
        QTest::newRow("bad angle unit") << QByteArray(good).replace("angle deg", "angle grad") << "line 7"
                                        << "angle unit";
        QTest::newRow("empty") << QByteArray() << QString() << "empty";
    }
    void badSkeleton()
    {
        QFETCH(QByteArray, asf);
        QFETCH(QString, where);
        QFETCH(QString, reason);
        try {
            AsfAmcReader::parse(std::string_view(asf.constData(), std::size_t(asf.size())), "bad.asf", chainAmc,
                                "chain.amc", {});
            QFAIL("bad input was accepted");
        } catch (const InputError &error) {
            QCOMPARE(QString::fromStdString(error.file()), QStringLiteral("bad.asf"));
            QVERIFY2(QString::fromStdString(error.where()).startsWith(where), error.what());
            QVERIFY2(QString::fromStdString(error.reason()).contains(reason), error.what());
        }
    }

    void everyHdm05Take()
    {
        MOTIONDEX_REQUIRE_SHARED_DATA(QStringLiteral("hdm05"));
        QDirIterator it(sharedDataPath(QStringLiteral("hdm05")), {QStringLiteral("*.amc"), QStringLiteral("*.AMC")},
                        QDir::Files, QDirIterator::Subdirectories);
        int count = 0;
        int upperCase = 0;
        while (it.hasNext()) {
            const QString path = it.next();
            const Take take = ReaderRegistry::instance().read(path.toStdString());
            QVERIFY2(take.frameCount() >= 30 && take.frameCount() < 100000, qPrintable(path));
            QCOMPARE(take.frameRate, 120.0);
            QCOMPARE(take.attributeCount(), Eigen::Index(31 * 3)); // root and 30 bone ends
            QVERIFY2(take.frames.cwiseAbs().maxCoeff() <= 1.0, qPrintable(path));
            QVERIFY2(take.performer.starts_with("HDM_"), qPrintable(path));
            QVERIFY2(QFileInfo(path).fileName().startsWith(QString::fromStdString(take.performer) + '_'),
                     qPrintable(path));
            upperCase += path.endsWith(QStringLiteral(".AMC"));
            ++count;
        }
        QCOMPARE(count, 189);
        QCOMPARE(upperCase, 1);
    }
};

QTEST_GUILESS_MAIN(TestAsfAmcReader)
#include "tst_asf_amc_reader.moc"
