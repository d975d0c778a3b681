// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

// The 3-D view on real files of every kind it draws: a skeleton (BVH, Acclaim
// ASF/AMC) with its bones, C3D markers, an Auslan glove take as two hands; and
// the player, which plays several takes on one clock.
#include "shared_data.h"

#include "motion_figure.h"
#include "motion_player.h"
#include "motion_view.h"
#include "take_loader.h"

#include <QSignalSpy>
#include <QTest>

#include <cmath>

using namespace motiondex;

namespace {

const char *const kBvh =
    "bandai-namco-ds2/dataset/Bandai-Namco-Research-Motiondataset-2/data/"
    "dataset-2_raise-up-both-hands_active_001.bvh";
const char *const kBvh2 =
    "bandai-namco-ds2/dataset/Bandai-Namco-Research-Motiondataset-2/data/"
    "dataset-2_raise-up-both-hands_active_002.bvh";

Take readForView(const QString &relative)
{
    LoadOptions options;
    options.read = figureReadOptions();
    return loadTake(sharedDataPath(relative).toStdString(), options);
}

} // namespace

class TestUiMotionView : public QObject
{
    Q_OBJECT

private slots:
    void eachFormatGivesItsFigure_data();
    void eachFormatGivesItsFigure();
    void gloveIsTwoHands();
    void otherTakesAreRefused();
    void playerPlaysTakesInStep();
};

void TestUiMotionView::eachFormatGivesItsFigure_data()
{
    QTest::addColumn<QString>("file");
    QTest::addColumn<bool>("bones");
    QTest::newRow("BVH") << QString::fromLatin1(kBvh) << true;
    QTest::newRow("ASF/AMC") << QStringLiteral("hdm05/1/HDM_bd_depositFloorR_001_120.amc") << true;
    QTest::newRow("C3D") << QStringLiteral("c3d/c3d.org/sample01/Eb015pi.c3d") << false;
}

// The figure has the reader's frames and joints (or markers), in the reader's
// world coordinates, and a skeleton's bones join each joint to its parent.
void TestUiMotionView::eachFormatGivesItsFigure()
{
    QFETCH(QString, file);
    QFETCH(bool, bones);
    MOTIONDEX_REQUIRE_SHARED_DATA(file);
    const Take take = readForView(file);
    const MotionFigure figure = figureOf(take);
    QCOMPARE(figure.frameCount(), take.frames.rows());
    QCOMPARE(figure.pointCount() * 3, int(take.frames.cols()));
    QCOMPARE(figure.frameRate, take.frameRate);
    const Eigen::Index last = figure.frameCount() - 1;
    for (int p = 0; p < figure.pointCount(); ++p) {
        QCOMPARE(figure.names[std::size_t(p)] + ".x", take.channelNames[std::size_t(3 * p)]);
        QCOMPARE(figure.point(last, p), Eigen::Vector3d(take.frames.block<1, 3>(last, 3 * p).transpose()));
    }
    int roots = 0;
    for (int p = 0; p < figure.pointCount(); ++p) {
        const int parent = figure.parents[std::size_t(p)];
        QVERIFY(parent < p); // parents come first: every bone starts at a joint already drawn
        roots += parent < 0 ? 1 : 0;
    }
    qInfo("%s: %d frames, %d points, %d unjoined", qPrintable(file), int(figure.frameCount()), figure.pointCount(),
          roots);
    if (bones)
        QCOMPARE(roots, 1); // one body: every joint but its root hangs from another
    else
        QCOMPARE(roots, figure.pointCount()); // markers are points
}

void TestUiMotionView::gloveIsTwoHands()
{
    MOTIONDEX_REQUIRE_SHARED_DATA(QStringLiteral("auslan-hq/tctodd1/hello-1.tsd"));
    const Take take = readForView(QStringLiteral("auslan-hq/tctodd1/hello-1.tsd"));
    const MotionFigure figure = figureOf(take);
    QCOMPARE(figure.frameCount(), take.frames.rows());
    QCOMPARE(figure.pointCount(), 2 * (1 + 5 * 4)); // per hand a wrist, and per finger a knuckle and three joints
    // The wrists are where the trackers say the hands are.
    const int dominantWrist = 21;
    QCOMPARE(QString::fromStdString(figure.names[std::size_t(dominantWrist)]), QStringLiteral("dominant wrist"));
    for (Eigen::Index r = 0; r < take.frames.rows(); r += 10)
        QCOMPARE(figure.point(r, dominantWrist), Eigen::Vector3d(take.frames.block<1, 3>(r, 11).transpose()));
    // A finger straight is as long as its segments; bent it is shorter from knuckle to tip.
    Take straight = take, bent = take;
    straight.frames.col(18).setZero(); // dominant fore
    bent.frames.col(18).setOnes();
    const auto reach = [](const MotionFigure &f) {
        return (f.point(0, 21 + 1 + 4 + 3) - f.point(0, 21 + 1 + 4)).norm();
    };
    QVERIFY2(reach(figureOf(bent)) < 0.7 * reach(figureOf(straight)),
             qPrintable(QStringLiteral("%1 %2").arg(reach(figureOf(bent))).arg(reach(figureOf(straight)))));
}

void TestUiMotionView::otherTakesAreRefused()
{
    MOTIONDEX_REQUIRE_SHARED_DATA(QStringLiteral("hugadb/HuGaDB_v1_walking_01_00.txt"));
    const Take walk = readForView(QStringLiteral("hugadb/HuGaDB_v1_walking_01_00.txt"));
    try {
        figureOf(walk);
        QFAIL("a gait-sensor take has no figure");
    } catch (const std::invalid_argument &e) {
        QVERIFY2(QString::fromUtf8(e.what()).contains(QLatin1String("38 channels")), e.what());
    }
    // In the player it is a message in its view, not a crash.
    MotionPlayer player;
    QSignalSpy loaded(&player, &MotionPlayer::figuresLoaded);
    player.showTakes({walk});
    QVERIFY(loaded.wait(20000));
    QCOMPARE(player.views().front()->figure().frameCount(), Eigen::Index(0));
    QCOMPARE(player.duration(), 0.0);
}

// Two takes on one clock: each view shows the frame of the same moment at its
// own rate; seeking moves both; play runs from the clock and stops at the end.
void TestUiMotionView::playerPlaysTakesInStep()
{
    MOTIONDEX_REQUIRE_SHARED_DATA(QString::fromLatin1(kBvh));
    Take first = loadTake(sharedDataPath(QString::fromLatin1(kBvh)).toStdString());
    Take second = loadTake(sharedDataPath(QString::fromLatin1(kBvh2)).toStdString());
    const Eigen::Index frames[2] = {first.frames.rows(), second.frames.rows()};
    MotionPlayer player;
    QSignalSpy loaded(&player, &MotionPlayer::figuresLoaded);
    player.showTakes({second}); // replaced before it is read: its answer must not land in the new views
    player.showTakes({first, second});
    QCOMPARE(int(player.views().size()), 2);
    QVERIFY(player.isLoading());
    QVERIFY(loaded.wait(20000));
    for (int i = 0; i < 2; ++i) { // read again from the file: the file's frames, with bones
        QCOMPARE(player.views()[std::size_t(i)]->figure().frameCount(), frames[i]);
        QVERIFY(player.views()[std::size_t(i)]->figure().parents[1] >= 0);
    }
    QTest::qWait(200);
    QCOMPARE(loaded.count(), 1);
    const double rate = player.views().front()->figure().frameRate;
    QCOMPARE(rate, 30.0);
    QCOMPARE(player.duration(), double(std::max(frames[0], frames[1]) - 1) / rate);

    player.seek(1.0);
    for (MotionView *view : player.views())
        QCOMPARE(view->frame(), Eigen::Index(30));
    player.show();
    QVERIFY(QTest::qWaitForWindowExposed(&player));
    const QImage picture = player.views().front()->grab().toImage();
    QVERIFY(!picture.isNull());

    player.play();
    QVERIFY(player.isPlaying());
    QTRY_VERIFY_WITH_TIMEOUT(player.position() > 1.3, 5000);
    player.pause();
    const double at = player.position();
    for (MotionView *view : player.views())
        QCOMPARE(view->frame(), std::min(Eigen::Index(std::lround(at * rate)), view->figure().frameCount() - 1));
    QTest::qWait(100);
    QCOMPARE(player.position(), at); // paused: the clock stands
    player.seek(player.duration() - 0.1);
    player.play();
    QTRY_VERIFY_WITH_TIMEOUT(!player.isPlaying(), 5000); // stops at the end
    QCOMPARE(player.position(), player.duration());
}

QTEST_MAIN(TestUiMotionView)
#include "tst_ui_motion_view.moc"
