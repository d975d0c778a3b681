// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "bvh_reader.h"
#include "input_error.h"
#include "reader_registry.h"
#include "shared_data.h"
#include "skeleton/body_normalisation.h"

#include <QDirIterator>
#include <QObject>
#include <QTest>

#include <Eigen/Geometry>

#include <cmath>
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

// Root with a deliberate OFFSET that its position channels replace; rotation
// channels listed Z X Y, so intrinsic and extrinsic composition differ.
const char *const twoJointBvh = R"(HIERARCHY
ROOT hips
{
	OFFSET 5 5 5
	CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
	JOINT knee
	{
		OFFSET 0 -10 0
		CHANNELS 3 Zrotation Xrotation Yrotation
		JOINT ankle
		{
			OFFSET 0 -5 0
			CHANNELS 1 Xrotation
			End Site
			{
				OFFSET 0 0 3
			}
		}
	}
}
MOTION
Frames: 2
Frame Time: 0.1
1 2 3 0 0 0 0 0 0 0
1 2 3 90 90 0 0 90 0 0
)";

// A small body that branches at the root (two legs and a spine), with the
// root's yaw channel listed first: adding to it turns the whole body about
// the vertical axis.
std::string bodyBvh(double yawDegrees, const Eigen::Vector3d &shift, double scale)
{
    const Eigen::Matrix3d turn =
        Eigen::AngleAxisd(yawDegrees * std::numbers::pi / 180.0, Eigen::Vector3d::UnitY()).toRotationMatrix();
    std::ostringstream out;
    out.precision(17);
    out << "HIERARCHY\nROOT hips\n{\n OFFSET 0 0 0\n"
           " CHANNELS 6 Xposition Yposition Zposition Yrotation Xrotation Zrotation\n";
    const auto limb = [&](const char *name, double x, double y, const char *child, double childY, double endY) {
        out << " JOINT " << name << "\n {\n  OFFSET " << x * scale << ' ' << y * scale << " 0\n"
            << "  CHANNELS 3 Zrotation Xrotation Yrotation\n";
        if (child)
            out << "  JOINT " << child << "\n  {\n   OFFSET 0 " << childY * scale << " 0\n"
                << "   CHANNELS 3 Zrotation Xrotation Yrotation\n";
        out << "   End Site\n   {\n    OFFSET 0 " << endY * scale << " 0\n   }\n";
        if (child)
            out << "  }\n";
        out << " }\n";
    };
    limb("lthigh", 2, 0, "lshin", -8, -8);
    limb("rthigh", -2, 0, "rshin", -8, -8);
    limb("spine", 0, 10, nullptr, 0, 5);
    out << "}\nMOTION\nFrames: 4\nFrame Time: 0.0333333\n";
    for (int f = 0; f < 4; ++f) {
        const Eigen::Vector3d root = turn * (scale * Eigen::Vector3d(3.0 + f, 17.0 + 0.5 * f, -4.0 + 2 * f)) + shift;
        out << root.x() << ' ' << root.y() << ' ' << root.z() << ' ' << 25.0 + 7 * f + yawDegrees << ' ' << 10.0 - 3 * f
            << ' ' << 20.0 + f;
        for (int j = 0; j < 5; ++j)
            out << ' ' << 5.0 * j - f << ' ' << 30.0 - 4 * j + 2 * f << ' ' << -7.0 + j * f;
        out << '\n';
    }
    return out.str();
}

QString bandaiFolder()
{
    return QStringLiteral("bandai-namco-ds2/dataset/Bandai-Namco-Research-Motiondataset-2/data");
}

} // namespace

class TestBvhReader : public QObject
{
    Q_OBJECT

private slots:
    void forwardKinematics()
    {
        const Take take = BvhReader::parse(twoJointBvh, "two.bvh", rawPositions());
        QCOMPARE(take.frameRate, 10.0);
        QCOMPARE(take.frameCount(), Eigen::Index(2));
        // End Sites are not joints: three joints, nine columns.
        QCOMPARE(take.attributeCount(), Eigen::Index(9));
        QCOMPARE(take.channelNames.front(), std::string("hips.x"));
        QCOMPARE(take.channelNames.back(), std::string("ankle.z"));

        Eigen::MatrixXd expected(2, 9);
        // Frame 1: the position channels replace the root OFFSET.
        expected.row(0) << 1, 2, 3, 1, -8, 3, 1, -13, 3;
        // Frame 2: root Rz(90)·Rx(90) (intrinsic, in listed order) sends the
        // knee offset (0,-10,0) to (0,0,-10); the knee's Rx(90) on top gives the
        // ankle Rz(90)·Rx(180)·(0,-5,0) = (-5,0,0).
        expected.row(1) << 1, 2, 3, 1, 2, -7, -4, 2, -7;
        QVERIFY2((take.frames - expected).cwiseAbs().maxCoeff() < 1e-12, "forward kinematics differ");
    }

    void jointAngles()
    {
        ReadOptions options;
        options.skeletal = SkeletalAttributes::JointAngles;
        const Take take = BvhReader::parse(twoJointBvh, "two.bvh", options);
        QCOMPARE(take.attributeCount(), Eigen::Index(7));
        QCOMPARE(take.channelNames.front(), std::string("hips.Zrotation"));
        QCOMPARE(take.channelNames.back(), std::string("ankle.Xrotation"));
        QCOMPARE(take.frames(1, 0), 90.0);
        QCOMPARE(take.frames(1, 1), 90.0);
        QCOMPARE(take.frames(1, 4), 90.0);
    }

    void sameMotionElsewhereGivesSameMatrix_data()
    {
        QTest::addColumn<double>("yaw");
        QTest::addColumn<double>("dx");
        QTest::addColumn<double>("dz");
        QTest::newRow("turned 90") << 90.0 << 0.0 << 0.0;
        QTest::newRow("moved") << 0.0 << 250.0 << -31.5;
        QTest::newRow("turned and moved") << -137.0 << -80.0 << 12.25;
        QTest::newRow("turned half") << 180.0 << 3.0 << 4.0;
    }
    void sameMotionElsewhereGivesSameMatrix()
    {
        QFETCH(double, yaw);
        QFETCH(double, dx);
        QFETCH(double, dz);
        ReadOptions options; // rootRelative, alignHeading and scaleByHeight
        const Take reference = BvhReader::parse(bodyBvh(0, Eigen::Vector3d::Zero(), 1), "a.bvh", options);
        const Take moved = BvhReader::parse(bodyBvh(yaw, Eigen::Vector3d(dx, 0, dz), 1), "b.bvh", options);
        QCOMPARE(moved.frames.rows(), reference.frames.rows());
        QVERIFY((moved.frames - reference.frames).cwiseAbs().maxCoeff() < 1e-9);

        // Without normalisation they do differ, so the test tests something.
        const Take rawA = BvhReader::parse(bodyBvh(0, Eigen::Vector3d::Zero(), 1), "a.bvh", rawPositions());
        const Take rawB = BvhReader::parse(bodyBvh(yaw, Eigen::Vector3d(dx, 0, dz), 1), "b.bvh", rawPositions());
        QVERIFY((rawA.frames - rawB.frames).cwiseAbs().maxCoeff() > 1.0);
    }

    void scaleByHeight()
    {
        ReadOptions options;
        const Take small = BvhReader::parse(bodyBvh(0, Eigen::Vector3d::Zero(), 1), "a.bvh", options);
        const Take tall = BvhReader::parse(bodyBvh(30, Eigen::Vector3d(7, 0, 9), 2.5), "b.bvh", options);
        QVERIFY((small.frames - tall.frames).cwiseAbs().maxCoeff() < 1e-9);

        // Body size is the longest path through the skeleton: foot to foot,
        // 8 + 8 + 2 + 2 + 8 + 8 = 36 (head to foot is only 15 + 18).
        ReadOptions scaleOnly = rawPositions();
        scaleOnly.rootRelative = true;
        scaleOnly.scaleByHeight = true;
        const Take scaled = BvhReader::parse(bodyBvh(0, Eigen::Vector3d::Zero(), 1), "a.bvh", scaleOnly);
        ReadOptions relativeOnly = rawPositions();
        relativeOnly.rootRelative = true;
        const Take unscaled = BvhReader::parse(bodyBvh(0, Eigen::Vector3d::Zero(), 1), "a.bvh", relativeOnly);
        QVERIFY((scaled.frames * 36.0 - unscaled.frames).cwiseAbs().maxCoeff() < 1e-9);
    }

    void resampling()
    {
        ReadOptions options;
        options.resampleRate = 60.0;
        const Take take = BvhReader::parse(bodyBvh(0, Eigen::Vector3d::Zero(), 1), "a.bvh", options);
        QCOMPARE(take.frameRate, 60.0);
        QCOMPARE(take.frameCount(), Eigen::Index(7)); // 3 intervals at 30 Hz become 6 at 60 Hz
    }

    void badInput_data()
    {
        QTest::addColumn<QByteArray>("text");
        QTest::addColumn<QString>("where");  // start of InputError::where()
        QTest::addColumn<QString>("reason"); // part of InputError::reason()

        const QByteArray good(twoJointBvh);
        QTest::newRow("empty") << QByteArray() << QString() << "empty";
        QTest::newRow("no HIERARCHY") << QByteArray("ROOT hips\n{\n}\n") << "line 1"
                                      << "HIERARCHY";
        QTest::newRow("truncated frames") << QByteArray(good).replace("Frames: 2", "Frames: 3") << "line 26"
                                          << "truncated";
        QTest::newRow("short frame line")
            << QByteArray(good).replace("1 2 3 90 90 0 0 90 0 0", "1 2 3 90 90 0 0 90") << "line 25"
            << "8 values";
        QTest::newRow("long frame line") << QByteArray(good).replace("1 2 3 90 90 0 0 90 0 0",
                                                                     "1 2 3 90 90 0 0 90 0 0 7")
                                         << "line 25"
                                         << "11 values";
        QTest::newRow("cut inside a frame") << good.left(good.size() - 8) << "line 25"
                                            << "values";
        QTest::newRow("more frames than declared") << QByteArray(good).replace("Frames: 2", "Frames: 1") << "line 25"
                                                   << "more frame lines";
        QTest::newRow("channel count") << QByteArray(good).replace("CHANNELS 3 Zrotation", "CHANNELS 4 Zrotation")
                                       << "line 9"
                                       << "declares 4";
        QTest::newRow("unknown channel") << QByteArray(good).replace("CHANNELS 1 Xrotation", "CHANNELS 1 Wrotation")
                                         << "line 13"
                                         << "unknown channel";
        QTest::newRow("frames far beyond the file")
            << QByteArray(good).replace("Frames: 2", "Frames: 4000000000000") << "line 22"
            << "at most";
        QTest::newRow("unbalanced: missing }") << QByteArray(good).replace("}\nMOTION", "MOTION") << "line 20"
                                               << "unbalanced";
        QTest::newRow("unbalanced: extra }") << QByteArray(good).replace("}\nMOTION", "}\n}\nMOTION") << "line 21"
                                             << "unbalanced";
        QTest::newRow("unbalanced: cut in hierarchy") << good.left(120) << "line"
                                                      << "unbalanced";
        QTest::newRow("non-numeric value")
            << QByteArray(good).replace("1 2 3 90 90", "1 2 x3 90 90") << "line 25, value 3"
            << "not a number";
        QTest::newRow("NaN value") << QByteArray(good).replace("1 2 3 90 90", "1 2 nan 90 90") << "line 25, value 3"
                                   << "not finite";
        QTest::newRow("non-numeric offset") << QByteArray(good).replace("OFFSET 0 -10 0", "OFFSET 0 ten 0") << "line 8"
                                            << "OFFSET";
        QTest::newRow("zero frame time") << QByteArray(good).replace("Frame Time: 0.1", "Frame Time: 0") << "line 23"
                                         << "frame time";
        QTest::newRow("no MOTION") << good.left(good.indexOf("MOTION")) << "line"
                                   << "MOTION";
        QTest::newRow("JOINT outside ROOT") << QByteArray("HIERARCHY\nJOINT a\n{\n}\n") << "line 2"
                                            << "outside";
        // Issue 13: a long ROOT name was copied into every End Site's name
        // (1.5 GiB from 1 MB), and a million joints loaded 3 million attributes.
        QTest::newRow("name too long") << QByteArray(good).replace("ROOT hips", "ROOT " + QByteArray(1025, 'h'))
                                       << "line 2"
                                       << "ROOT name of 1025 bytes: longer than the limit of 1024";
        QByteArray manyJoints("HIERARCHY\nROOT hips\n{\nOFFSET 0 0 0\nCHANNELS 3 Xposition Yposition Zposition\n");
        for (int j = 0; j < 3400; ++j)
            manyJoints += "JOINT j" + QByteArray::number(j) + "\n{\nOFFSET 0 1 0\nCHANNELS 1 Xrotation\n}\n";
        manyJoints += "}\nMOTION\nFrames: 1\nFrame Time: 0.1\n";
        // Issue 13: Frame Time 298261.615 (or 1e6) with a resample to 100 Hz
        // made 2^28 values and crashed the store; such a rate is refused.
        QTest::newRow("frame time of days")
            << QByteArray(good).replace("Frame Time: 0.1", "Frame Time: 298261.615") << "line 23"
            << "outside 0.000001–100.000000 s";
        QTest::newRow("frame time of picoseconds")
            << QByteArray(good).replace("Frame Time: 0.1", "Frame Time: 1e-12") << "line 23"
            << "outside";
        QTest::newRow("too many joints") << manyJoints << "line 16666"
                                         << "more than 3333 joints: their positions exceed the limit of 10000";
    }
    void badInput()
    {
        QFETCH(QByteArray, text);
        QFETCH(QString, where);
        QFETCH(QString, reason);
        try {
            BvhReader::parse(std::string_view(text.constData(), std::size_t(text.size())), "bad.bvh", {});
            QFAIL("bad input was accepted");
        } catch (const InputError &error) {
            QCOMPARE(QString::fromStdString(error.file()), QStringLiteral("bad.bvh"));
            QVERIFY2(QString::fromStdString(error.where()).startsWith(where), error.what());
            QVERIFY2(QString::fromStdString(error.reason()).contains(reason), error.what());
        }
    }

    // The resampled size is checked before it is allocated.
    void resamplingBeyondTheLimitIsRefused()
    {
        const QByteArray slow = QByteArray(twoJointBvh).replace("Frame Time: 0.1", "Frame Time: 100");
        ReadOptions options;
        options.resampleRate = 1e6; // 2 frames 100 s apart become 10^8 frames
        try {
            BvhReader::parse(std::string_view(slow.constData(), std::size_t(slow.size())), "slow.bvh", options);
            QFAIL("the resample was made");
        } catch (const InputError &error) {
            QVERIFY2(QString::fromStdString(error.reason()).contains("more than the limit of 33554432 values per take"),
                     error.what());
        }
        options.resampleRate = 1000; // 100001 frames: within the limit
        const Take take = BvhReader::parse(std::string_view(slow.constData(), std::size_t(slow.size())), "slow.bvh",
                                           options);
        QCOMPARE(take.frameCount(), Eigen::Index(100001));
    }

    void registeredForBvh()
    {
        const TakeReader *reader = nullptr;
        for (const auto &candidate : ReaderRegistry::instance().readers())
            if (candidate->formatName() == "BVH")
                reader = candidate.get();
        QVERIFY(reader);
        QVERIFY(reader->recognises("HIERARCHY\nROOT Hips\n"));
        QVERIFY(!reader->recognises("1 2 3\n4 5 6\n"));
    }

    // A loop over one style (20 of its 50 takes) keeps the suite fast.
    void bandaiNamcoFiles()
    {
        MOTIONDEX_REQUIRE_SHARED_DATA(bandaiFolder());
        QStringList files =
            QDir(sharedDataPath(bandaiFolder())).entryList({QStringLiteral("*_normal_*.bvh")}, QDir::Files, QDir::Name);
        QVERIFY(files.size() >= 20);
        files = files.mid(0, 20);
        for (const QString &name : files) {
            const std::filesystem::path path = QDir(sharedDataPath(bandaiFolder())).filePath(name).toStdString();
            const Take take = ReaderRegistry::instance().read(path);
            QVERIFY2(take.frameCount() >= 10 && take.frameCount() < 100000, qPrintable(name));
            QCOMPARE(take.frameRate, 30.0);
            // 22 joints less the placement node above the hips.
            QCOMPARE(take.attributeCount(), Eigen::Index(63));
            QCOMPARE(take.channelNames.front(), std::string("Hips.x"));
            // Root-relative and divided by the body size: everything within it.
            QVERIFY2(take.frames.cwiseAbs().maxCoeff() <= 1.0, qPrintable(name));
            QVERIFY2(take.frames.cwiseAbs().maxCoeff() > 0.05, qPrintable(name));
        }
    }

    void bandaiNamcoJointAngles()
    {
        MOTIONDEX_REQUIRE_SHARED_DATA(bandaiFolder());
        const QString name = QDir(sharedDataPath(bandaiFolder()))
                                 .filePath(QStringLiteral("dataset-2_raise-up-both-hands_normal_001.bvh"));
        ReadOptions options;
        options.skeletal = SkeletalAttributes::JointAngles;
        const Take take = ReaderRegistry::instance().read(name.toStdString(), options);
        QCOMPARE(take.attributeCount(), Eigen::Index(66)); // 22 joints x 3 rotations
        QVERIFY(take.frames.cwiseAbs().maxCoeff() <= 360.0);
    }
};

QTEST_GUILESS_MAIN(TestBvhReader)
#include "tst_bvh_reader.moc"
