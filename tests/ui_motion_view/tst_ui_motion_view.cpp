// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

// The 3-D view on real files of every kind it draws: a skeleton (BVH, Acclaim
// ASF/AMC) with its bones, C3D markers, an Auslan glove take as two hands; and
// the player, which plays several takes on one clock.
#include "shared_data.h"
#include "window_options.h"

#include "library_session.h"
#include "live_plot.h"
#include "main_window.h"
#include "match_model.h"
#include "take_table_model.h"

#include "motion_figure.h"
#include "motion_player.h"
#include "motion_view.h"
#include "take_loader.h"

#include <QComboBox>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableView>
#include <QTemporaryDir>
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

Take readFileForView(const QString &path)
{
    LoadOptions options;
    options.read = figureReadOptions();
    return loadTake(path.toStdString(), options);
}

Take readForView(const QString &relative)
{
    return readFileForView(sharedDataPath(relative));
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
    void matchIsPlayedBesideItsQuery();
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
    LivePlot *plot = player.channelPlot();
    QCOMPARE(plot->cursorSeconds(), 1.0); // the channel plot's cursor is at the views' moment
    QCOMPARE(plot->visibleChannelCount(), int(first.channelNames.size()));
    player.show();
    QVERIFY(QTest::qWaitForWindowExposed(&player));
    // Pressing in the plot moves the views there (to the frame under the mouse).
    const double pressed = 0.6 * double(frames[0] - 1) / rate;
    QTest::mouseClick(plot->plotViewport(), Qt::LeftButton, {}, plot->positionOfSeconds(pressed));
    QVERIFY2(std::abs(player.position() - pressed) < 2.0 / rate,
             qPrintable(QStringLiteral("%1 for %2").arg(player.position()).arg(pressed)));
    QCOMPARE(plot->cursorSeconds(), player.position());
    for (MotionView *view : player.views())
        QCOMPARE(view->frame(), Eigen::Index(std::lround(player.position() * rate)));
    auto *plotTake = player.findChild<QComboBox *>(QStringLiteral("motionPlotTake"));
    QVERIFY(plotTake);
    QCOMPARE(plotTake->count(), 2);
    plotTake->setCurrentIndex(1);
    QCOMPARE(plot->visibleChannelCount(), int(second.channelNames.size()));
    player.seek(1.0);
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

// The Record tab's match list: a take is matched against the library, the
// second match is chosen, and "View with the query in 3-D" plays the query
// and that match side by side, each read again from its own file.
void TestUiMotionView::matchIsPlayedBesideItsQuery()
{
    constexpr int kWaitMs = 60000;
    QStringList files;
    for (int take = 1; take <= 4; ++take)
        files << sharedDataPath(QString::fromLatin1(kBvh).replace(
            QLatin1String("_001"), QStringLiteral("_%1").arg(take, 3, 10, QLatin1Char('0'))));
    MOTIONDEX_REQUIRE_SHARED_DATA(QString::fromLatin1(kBvh2));
    QTemporaryDir dir;
    MainWindow window(testWindowOptions(dir.filePath(QStringLiteral("moves.motiondex"))));
    window.show();
    QVERIFY(QTest::qWaitFor([&] { return window.session() && window.session()->isReady(); }, kWaitMs));
    window.session()->importPaths(files);
    QVERIFY(QTest::qWaitFor(
        [&] {
            const IndexSummary &s = window.session()->summary();
            return s.state == IndexSummary::State::UpToDate && s.stats.takes == std::size_t(files.size());
        },
        kWaitMs));
    TakeTableModel *takes = window.session()->takes();
    QTRY_COMPARE_WITH_TIMEOUT(takes->rowCount(), 4, kWaitMs);
    const TakeInfo query = takes->at(0);

    auto *view = window.findChild<QPushButton *>(QStringLiteral("viewMatchWithQuery"));
    QVERIFY(view);
    QVERIFY(!view->isEnabled()); // nothing matched yet
    QSignalSpy matched(&window, &MainWindow::matchesUpdated);
    window.matchTake(query.id);
    QVERIFY(matched.wait(kWaitMs));
    const std::vector<Match> matches = window.session()->matches()->matches();
    QVERIFY(matches.size() >= 2);
    QCOMPARE(matches.front().id, query.id); // a library take is its own best match
    QTRY_VERIFY(view->isEnabled());
    auto *table = window.findChild<QTableView *>(QStringLiteral("matchTable"));
    table->setCurrentIndex(table->model()->index(1, MatchModel::Label));
    QTest::mouseClick(view, Qt::LeftButton);

    QTRY_VERIFY_WITH_TIMEOUT(window.motionPlayer() && window.motionPlayer()->views().size() == 2, kWaitMs);
    MotionPlayer *player = window.motionPlayer();
    QTRY_VERIFY_WITH_TIMEOUT(!player->isLoading(), kWaitMs);
    const QString matchFile = [&] {
        for (const TakeInfo &t : takes->takes())
            if (t.id == matches[1].id)
                return t.source;
        return QString();
    }();
    const QString sources[2] = {query.source, matchFile};
    for (int i = 0; i < 2; ++i) {
        MotionView *shown = player->views()[std::size_t(i)];
        const Take file = readFileForView(sources[i]);
        QCOMPARE(shown->figure().frameCount(), file.frames.rows()); // the file's frames, with bones
        QVERIFY(shown->figure().parents[1] >= 0);
        QVERIFY2(shown->title().contains(QFileInfo(sources[i]).fileName()), qPrintable(shown->title()));
    }
    QVERIFY2(player->views().front()->title().startsWith(QLatin1String("query")),
             qPrintable(player->views().front()->title()));
    player->seek(1.0); // one clock: both at the frame of the same moment
    for (MotionView *shown : player->views())
        QCOMPARE(shown->frame(), Eigen::Index(std::lround(1.0 * shown->figure().frameRate)));
}

QTEST_MAIN(TestUiMotionView)
#include "tst_ui_motion_view.moc"
