#include "shared_data.h"

#include "demo_library.h"
#include "live_plot.h"
#include "main_window.h"
#include "match_model.h"
#include "take_loader.h"
#include "take_table_model.h"

#include <QDoubleSpinBox>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTableView>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

using namespace motiondex;

namespace {

const QStringList kSigns = {QStringLiteral("alive"), QStringLiteral("all"), QStringLiteral("answer"),
                            QStringLiteral("boy"), QStringLiteral("building"), QStringLiteral("buy")};

QStringList tableLabels(QTableView *view, int column)
{
    QStringList labels;
    for (int r = 0; r < view->model()->rowCount(); ++r)
        labels << view->model()->index(r, column).data().toString();
    return labels;
}

} // namespace

class TestUiMainWindow : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void initTestCase();
    void importLabelEnrollReplayTune();
    void emptyLibrarySaysSo();
    void trimMarkersDragWithMouse();
    void corruptLibraryIsReported();

private:
    QTemporaryDir m_dir;
    QString m_takes;
};

void TestUiMainWindow::initTestCase()
{
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName(QStringLiteral("MotionDexTest"));
    QCoreApplication::setApplicationName(QStringLiteral("tst_ui_mainwindow"));
}

void TestUiMainWindow::importLabelEnrollReplayTune()
{
    MOTIONDEX_REQUIRE_SHARED_DATA(QStringLiteral("auslan-hq/tctodd1"));
    // A subset copied to a temporary folder (never into the repository), plus one bad file.
    m_takes = m_dir.filePath(QStringLiteral("takes"));
    QDir().mkpath(m_takes);
    for (const QString &sign : kSigns)
        for (int rep = 1; rep <= 3; ++rep) {
            const QString name = QStringLiteral("%1-%2.tsd").arg(sign).arg(rep);
            QVERIFY(QFile::copy(sharedDataPath(QStringLiteral("auslan-hq/tctodd1/") + name), QDir(m_takes).filePath(name)));
        }
    {
        QFile bad(QDir(m_takes).filePath(QStringLiteral("broken-1.tsd")));
        QVERIFY(bad.open(QIODevice::WriteOnly));
        bad.write("not\tnumbers\there\n1\t2\n");
    }

    MainWindowOptions options;
    options.libraryPath = m_dir.filePath(QStringLiteral("lib.motiondex"));
    options.seedDemoLibrary = false;
    options.useSettings = false;
    MainWindow window(options);
    window.show();
    QTRY_VERIFY_WITH_TIMEOUT(window.isLibraryReady(), 10000);

    // Import a folder: the bad file is reported, the others arrive.
    QSignalSpy imported(&window, &MainWindow::importDone);
    window.importPaths({m_takes});
    QVERIFY(imported.wait(30000));
    auto *takeView = window.findChild<QTableView *>(QStringLiteral("takeTable"));
    QVERIFY(takeView);
    QCOMPARE(takeView->model()->rowCount(), 18);
    QVERIFY2(window.lastImportReport().contains(QStringLiteral("broken-1.tsd")), qPrintable(window.lastImportReport()));
    QTRY_COMPARE_WITH_TIMEOUT(window.indexSummary().stats.takes, std::size_t(18), 10000);
    QVERIFY(window.findChild<QLabel *>(QStringLiteral("statsLabel"))->text().contains(QStringLiteral("18")));

    // Label a take through the view's model, then undo and redo it.
    const QModelIndex first = takeView->model()->index(0, TakeTableModel::Label);
    const QString original = first.data().toString();
    QVERIFY(takeView->model()->setData(first, QStringLiteral("renamed")));
    QCOMPARE(takeView->model()->index(0, TakeTableModel::Label).data().toString(), QStringLiteral("renamed"));
    window.undoStack()->undo();
    QCOMPARE(takeView->model()->index(0, TakeTableModel::Label).data().toString(), original);
    window.undoStack()->redo();
    QCOMPARE(takeView->model()->index(0, TakeTableModel::Label).data().toString(), QStringLiteral("renamed"));
    window.undoStack()->undo();

    // Replay a take of a known sign: its label shows up in the displayed top-k.
    const Take probe = loadTake((QDir(m_takes).filePath(QStringLiteral("answer-2.tsd"))).toStdString());
    auto *matchView = window.findChild<QTableView *>(QStringLiteral("matchTable"));
    QSignalSpy ranked(&window, &MainWindow::matchesUpdated);
    window.startReplay(probe, false);
    QTRY_VERIFY_WITH_TIMEOUT(tableLabels(matchView, MatchModel::Label).contains(QStringLiteral("answer")), 15000);
    QVERIFY(window.findChild<QLabel *>(QStringLiteral("matchStatus"))->text().contains(QStringLiteral("Updated")));

    // Record from the replay; the take is kept when the source ends; label and enroll it.
    QSignalSpy review(&window, &MainWindow::reviewReady);
    window.startReplay(probe, false);
    window.setRecording(true);
    QVERIFY(review.wait(15000)); // the replay ends by itself: the recording so far is kept
    window.findChild<QLineEdit *>(QStringLiteral("labelEdit"))->setText(QStringLiteral("answer-recorded"));
    QTest::mouseClick(window.findChild<QPushButton *>(QStringLiteral("enrollButton")), Qt::LeftButton);
    QTRY_COMPARE_WITH_TIMEOUT(takeView->model()->rowCount(), 19, 10000);
    QVERIFY(window.takeModel()->labels().contains(QStringLiteral("answer-recorded")));
    QTRY_COMPARE_WITH_TIMEOUT(window.indexSummary().stats.takes, std::size_t(19), 10000);

    // Match a library take, then change ε: the index rebuilds and the trace changes.
    window.stopSource();
    const qint64 id = window.takeModel()->at(0).id;
    ranked.clear();
    window.matchTake(id);
    QVERIFY(ranked.wait(10000));
    auto *traceView = window.findChild<QTableView *>(QStringLiteral("traceTable"));
    window.showTab(MainWindow::TraceTab);
    QTRY_VERIFY(traceView->model()->rowCount() > 0);
    QStringList traceBefore;
    for (int r = 0; r < traceView->model()->rowCount(); ++r)
        traceBefore << traceView->model()->index(r, TraceModel::Interval).data().toString();

    window.showTab(MainWindow::TuningTab);
    auto *epsilon = window.findChild<QDoubleSpinBox *>(QStringLiteral("epsilonSpin"));
    QVERIFY(epsilon);
    const double newEpsilon = epsilon->value() > 0.3 ? 0.15 : 2.0;
    epsilon->setValue(newEpsilon);
    QSignalSpy rebuilt(&window, &MainWindow::indexUpdated);
    QTest::mouseClick(window.findChild<QPushButton *>(QStringLiteral("applyParams")), Qt::LeftButton);
    QTRY_COMPARE_WITH_TIMEOUT(window.indexSummary().params.epsilon, newEpsilon, 10000);
    QVERIFY(window.findChild<QLabel *>(QStringLiteral("statsLabel"))->text().contains(QStringLiteral("ε = %1").arg(newEpsilon)));

    ranked.clear();
    window.matchTake(id);
    QVERIFY(ranked.wait(10000));
    window.showTab(MainWindow::TraceTab);
    QStringList traceAfter;
    for (int r = 0; r < traceView->model()->rowCount(); ++r)
        traceAfter << traceView->model()->index(r, TraceModel::Interval).data().toString();
    QVERIFY(!traceAfter.isEmpty());
    QVERIFY(traceAfter != traceBefore);

    // Selecting the queried take itself: it survives its own query.
    takeView->setCurrentIndex(takeView->model()->index(0, 0));
    QVERIFY(window.findChild<QLabel *>(QStringLiteral("explanation"))->text().contains(QStringLiteral("survived")));
}

void TestUiMainWindow::emptyLibrarySaysSo()
{
    QTemporaryDir dir;
    MainWindowOptions options;
    options.libraryPath = dir.filePath(QStringLiteral("empty.motiondex"));
    options.seedDemoLibrary = false;
    options.useSettings = false;
    MainWindow window(options);
    QTRY_VERIFY_WITH_TIMEOUT(window.isLibraryReady(), 10000);
    QSignalSpy ranked(&window, &MainWindow::matchesUpdated);
    Take take;
    take.frames = Eigen::MatrixXd::Random(200, 22);
    take.frameRate = 100;
    take.label = std::string(1, 'x'); // not = "x": GCC 12 reports a false -Wrestrict for that at -O2
    window.startReplay(take, true);
    QVERIFY(ranked.wait(10000));
    QVERIFY(window.findChild<QLabel *>(QStringLiteral("matchStatus"))->text().contains(QStringLiteral("empty")));
    QCOMPARE(window.matchModel()->rowCount(), 0);
    window.stopSource();
}

void TestUiMainWindow::trimMarkersDragWithMouse()
{
    QTemporaryDir dir;
    MainWindowOptions options;
    options.libraryPath = dir.filePath(QStringLiteral("trim.motiondex"));
    options.seedDemoLibrary = false;
    options.useSettings = false;
    MainWindow window(options);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QTRY_VERIFY_WITH_TIMEOUT(window.isLibraryReady(), 10000);
    window.showTab(MainWindow::RecordTab);

    // Record a whole (non-looping) replay: it ends by itself and becomes the review.
    QSignalSpy review(&window, &MainWindow::reviewReady);
    window.startReplay(demoReplayTake(1), false);
    window.setRecording(true);
    QVERIFY(review.wait(15000));
    auto *plot = window.findChild<LivePlot *>(QStringLiteral("reviewPlot"));
    auto *trimStart = window.findChild<QSpinBox *>(QStringLiteral("trimStart"));
    auto *trimEnd = window.findChild<QSpinBox *>(QStringLiteral("trimEnd"));
    QVERIFY(plot && trimStart && trimEnd);
    const int last = trimEnd->value();
    QVERIFY2(last > 40, qPrintable(QString::number(last)));
    QCOMPARE(trimStart->value(), 0);
    QWidget *viewport = plot->plotViewport();
    QTRY_VERIFY(plot->trimMarkerPosition(0).x() >= 0);

    // Press on the start marker and drag it to the right: the spin box follows.
    const QPoint start = plot->trimMarkerPosition(0);
    const QPoint end = plot->trimMarkerPosition(1);
    QVERIFY2(end.x() - start.x() > 100, "the plot is too narrow to drag in");
    const QPoint target(start.x() + (end.x() - start.x()) / 4, start.y());
    QTest::mousePress(viewport, Qt::LeftButton, Qt::NoModifier, start + QPoint(2, 0));
    QTest::mouseMove(viewport, (start + target) / 2);
    QTest::mouseMove(viewport, target);
    QTest::mouseRelease(viewport, Qt::LeftButton, Qt::NoModifier, target);
    const int dragged = trimStart->value();
    QVERIFY2(dragged > last / 8 && dragged < last * 3 / 8, qPrintable(QStringLiteral("%1 of %2").arg(dragged).arg(last)));
    QCOMPARE(plot->trimFirst(), dragged);
    QCOMPARE(trimEnd->value(), last);
    const double pixelsPerFrame = double(end.x() - start.x()) / last; // the marker snaps to a frame
    QVERIFY(std::abs(plot->trimMarkerPosition(0).x() - target.x()) <= pixelsPerFrame / 2 + 1);

    // The end marker cannot be dragged past the start one.
    QTest::mousePress(viewport, Qt::LeftButton, Qt::NoModifier, plot->trimMarkerPosition(1));
    QTest::mouseMove(viewport, QPoint(start.x() - 20, start.y()));
    QTest::mouseRelease(viewport, Qt::LeftButton, Qt::NoModifier, QPoint(start.x() - 20, start.y()));
    QCOMPARE(trimEnd->value(), dragged);
    QCOMPARE(trimStart->value(), dragged);

    // A press away from both markers drags nothing.
    trimEnd->setValue(last);
    QCOMPARE(plot->trimLast(), last);
    QTest::mousePress(viewport, Qt::LeftButton, Qt::NoModifier, target + QPoint(60, 0));
    QTest::mouseMove(viewport, target + QPoint(120, 0));
    QTest::mouseRelease(viewport, Qt::LeftButton, Qt::NoModifier, target + QPoint(120, 0));
    QCOMPARE(trimStart->value(), dragged);
    QCOMPARE(trimEnd->value(), last);

    // The spin boxes move the markers too.
    trimStart->setValue(0);
    QCOMPARE(plot->trimMarkerPosition(0).x(), start.x());

    // Enrolling takes the trimmed range.
    trimStart->setValue(dragged);
    window.findChild<QLineEdit *>(QStringLiteral("labelEdit"))->setText(QStringLiteral("trimmed"));
    QTest::mouseClick(window.findChild<QPushButton *>(QStringLiteral("enrollButton")), Qt::LeftButton);
    QTRY_COMPARE_WITH_TIMEOUT(window.takeModel()->rowCount(), 1, 10000);
    QCOMPARE(window.takeModel()->at(0).frames, last - dragged + 1);
}

void TestUiMainWindow::corruptLibraryIsReported()
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("corrupt.motiondex"));
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(QByteArray(8192, '\x5a'));
    f.close();
    MainWindowOptions options;
    options.libraryPath = path;
    options.seedDemoLibrary = false;
    options.useSettings = false;
    MainWindow window(options);
    QSignalSpy failed(&window, &MainWindow::libraryFailedToOpen);
    QVERIFY(failed.wait(10000));
    QVERIFY(failed.at(0).at(0).toString().contains(QStringLiteral("damaged")));
    QVERIFY(window.findChild<QWidget *>(QStringLiteral("libraryErrorBox")));
}

QTEST_MAIN(TestUiMainWindow)
#include "tst_ui_mainwindow.moc"
