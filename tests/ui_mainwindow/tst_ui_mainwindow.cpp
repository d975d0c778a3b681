// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "shared_data.h"
#include "window_options.h"

#include "capture_controller.h"
#include "demo_library.h"
#include "library_panel.h"
#include "library_session.h"
#include "live_plot.h"
#include "main_window.h"
#include "match_model.h"
#include "message_log.h"
#include "record_panel.h"
#include "session_manager.h"
#include "take_loader.h"
#include "take_table_model.h"
#include "trace_panel.h"
#include "tuning_panel.h"

#include <QAction>
#include <QDoubleSpinBox>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QProgressDialog>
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

const QStringList kSigns = {QStringLiteral("alive"), QStringLiteral("all"),      QStringLiteral("answer"),
                            QStringLiteral("boy"),   QStringLiteral("building"), QStringLiteral("buy")};

QStringList columnTexts(QAbstractItemModel *model, int column)
{
    QStringList texts;
    if (!model)
        return texts;
    for (int r = 0; r < model->rowCount(); ++r)
        texts << model->index(r, column).data().toString();
    return texts;
}

// Copies sign takes of one Auslan session into a temporary folder (never into the repository).
QString copySigns(const QTemporaryDir &dir, const QString &session, const QStringList &signs, const QString &folder)
{
    const QString target = dir.filePath(folder);
    QDir().mkpath(target);
    for (const QString &sign : signs)
        for (int rep = 1; rep <= 3; ++rep) {
            const QString name = QStringLiteral("%1-%2.tsd").arg(sign).arg(rep);
            QFile::copy(sharedDataPath(QStringLiteral("auslan-hq/%1/%2").arg(session, name)),
                        QDir(target).filePath(name));
        }
    return target;
}

bool upToDate(MainWindow &window)
{
    return window.session() && window.session()->summary().state == IndexSummary::State::UpToDate;
}

QAction *action(MainWindow &window, const char *name)
{
    return window.findChild<QAction *>(QString::fromLatin1(name));
}

} // namespace

class TestUiMainWindow : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void initTestCase();
    void cleanup() { LibrarySession::waitForClosedSessions(); }
    void importLabelEnrollReplayTune();
    void switchingLibrariesShowsOnlyTheNewOne();
    void takeOfAnotherLayoutIsRefused();
    void shortcutsWorkEveryTime();
    void cancelOfAQueuedImport();
    void deleteIsUndoable();
    void filesOnTheCommandLine();
    void emptyLibrarySaysSo();
    void trimMarkersDragWithMouse();
    void corruptLibraryIsReported();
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
    QTemporaryDir dir;
    const QString takes = copySigns(dir, QStringLiteral("tctodd1"), kSigns, QStringLiteral("takes"));
    {
        QFile bad(QDir(takes).filePath(QStringLiteral("broken-1.tsd")));
        QVERIFY(bad.open(QIODevice::WriteOnly));
        bad.write("not\tnumbers\there\n1\t2\n");
    }
    MainWindow window(testWindowOptions(dir.filePath(QStringLiteral("lib.motiondex"))));
    window.show();
    QTRY_VERIFY_WITH_TIMEOUT(window.isLibraryReady(), 10000);

    // Import a folder: the bad file is reported, the others arrive, and the progress dialog goes.
    QSignalSpy imported(&window, &MainWindow::importDone);
    window.importPaths({takes});
    QVERIFY(imported.wait(30000));
    QTableView *takeView = window.libraryPanel()->view();
    QTRY_COMPARE(takeView->model()->rowCount(), 18);
    QVERIFY2(window.lastImportReport().contains(QStringLiteral("broken-1.tsd")), qPrintable(window.lastImportReport()));
    QTRY_VERIFY(window.findChildren<QProgressDialog *>(QStringLiteral("importProgress")).isEmpty());
    QTRY_VERIFY_WITH_TIMEOUT(upToDate(window) && window.session()->summary().stats.takes == 18, 10000);
    QVERIFY(window.findChild<QLabel *>(QStringLiteral("statsLabel"))->text().contains(QStringLiteral("18")));
    QCOMPARE(window.findChild<QLabel *>(QStringLiteral("indexStatus"))->text(), QStringLiteral("index up to date"));
    QVERIFY(columnTexts(takeView->model(), TakeTableModel::Indexed).count(QStringLiteral("yes")) == 18);

    // Label a take through the view's model, then undo and redo it.
    const QModelIndex first = takeView->model()->index(0, TakeTableModel::Label);
    const QString original = first.data().toString();
    QVERIFY(takeView->model()->setData(first, QStringLiteral("renamed")));
    QTRY_COMPARE(takeView->model()->index(0, TakeTableModel::Label).data().toString(), QStringLiteral("renamed"));
    window.undoStack()->undo();
    QTRY_COMPARE(takeView->model()->index(0, TakeTableModel::Label).data().toString(), original);
    window.undoStack()->redo();
    QTRY_COMPARE(takeView->model()->index(0, TakeTableModel::Label).data().toString(), QStringLiteral("renamed"));
    window.undoStack()->undo();
    QTRY_COMPARE(takeView->model()->index(0, TakeTableModel::Label).data().toString(), original);

    // Replay a take of a known sign: its label shows up in the displayed top-k, with a verdict.
    const Take probe = loadTake(QDir(takes).filePath(QStringLiteral("answer-2.tsd")).toStdString());
    auto *matchView = window.findChild<QTableView *>(QStringLiteral("matchTable"));
    window.startReplay(probe, false);
    QTRY_VERIFY_WITH_TIMEOUT(columnTexts(matchView->model(), MatchModel::Label).contains(QStringLiteral("answer")),
                             15000);
    QTRY_VERIFY(window.findChild<QLabel *>(QStringLiteral("matchStatus"))->text().contains(QStringLiteral("Updated")));
    QVERIFY(!window.findChild<QLabel *>(QStringLiteral("verdictLabel"))->text().contains(QStringLiteral("No query")));

    // Record from the replay; the take is kept when the source ends; label and enroll it.
    window.startReplay(probe, false);
    window.setRecording(true);
    QTRY_VERIFY_WITH_TIMEOUT(window.recordPanel()->hasReview(), 15000); // the replay ends by itself
    window.findChild<QLineEdit *>(QStringLiteral("labelEdit"))->setText(QStringLiteral("answer-recorded"));
    QTest::mouseClick(window.findChild<QPushButton *>(QStringLiteral("enrollButton")), Qt::LeftButton);
    QTRY_COMPARE_WITH_TIMEOUT(takeView->model()->rowCount(), 19, 10000);
    QVERIFY(window.session()->takes()->labels().contains(QStringLiteral("answer-recorded")));
    QTRY_VERIFY_WITH_TIMEOUT(upToDate(window) && window.session()->summary().stats.takes == 19, 10000);
    QCOMPARE(window.session()->summary().derivedTakes, std::size_t(19)); // a small library is re-derived at once

    // Match a library take, then change ε: the index rebuilds and the trace changes.
    window.stopSource();
    const qint64 id = window.session()->takes()->at(0).id;
    QSignalSpy ranked(&window, &MainWindow::matchesUpdated);
    window.matchTake(id);
    QVERIFY(ranked.wait(10000));
    auto *traceView = window.findChild<QTableView *>(QStringLiteral("traceTable"));
    window.showTab(MainWindow::TraceTab);
    QTRY_VERIFY(traceView->model()->rowCount() > 0);
    const QStringList traceBefore = columnTexts(traceView->model(), TraceModel::Interval);

    window.showTab(MainWindow::TuningTab);
    auto *epsilon = window.findChild<QDoubleSpinBox *>(QStringLiteral("epsilonSpin"));
    QVERIFY(epsilon);
    const double newEpsilon = epsilon->value() > 0.3 ? 0.15 : 2.0;
    epsilon->setValue(newEpsilon);
    QVERIFY(window.tuningPanel()->isEdited());
    QVERIFY(window.tuningPanel()->stateLabel()->text().contains(QStringLiteral("not applied")));
    QTest::mouseClick(window.findChild<QPushButton *>(QStringLiteral("applyParams")), Qt::LeftButton);
    QTRY_COMPARE_WITH_TIMEOUT(window.session()->summary().params.epsilon, newEpsilon, 10000);
    QTRY_VERIFY(!window.tuningPanel()->isEdited());
    QVERIFY(window.findChild<QLabel *>(QStringLiteral("statsLabel"))
                ->text()
                .contains(QStringLiteral("ε = %1").arg(newEpsilon)));

    ranked.clear();
    window.matchTake(id);
    QVERIFY(ranked.wait(10000));
    window.showTab(MainWindow::TraceTab);
    QTRY_VERIFY(!columnTexts(traceView->model(), TraceModel::Interval).isEmpty());
    QVERIFY(columnTexts(traceView->model(), TraceModel::Interval) != traceBefore);
    QVERIFY(window.findChild<QLabel *>(QStringLiteral("searchStats"))->text().contains(QStringLiteral("Ψ-scored")));

    // Selecting the queried take itself: it survives its own query.
    takeView->setCurrentIndex(takeView->model()->index(0, 0));
    QTRY_VERIFY(window.tracePanel()->explanationLabel()->text().contains(QStringLiteral("survived")));

    // Values finer than the fields show (as the CLI may set them) are not an edit, and an Apply of
    // another field keeps them; the DTW band and rates reach the library through the panel.
    IndexParams fine = window.session()->params();
    fine.epsilon = 0.123;
    fine.verdict.falseAcceptRate = 0.0512;
    fine.dtwBand = 0.125;
    fine.dtwRateWeight = 0.333;
    window.session()->applyParams(fine);
    QTRY_VERIFY_WITH_TIMEOUT(upToDate(window) && window.session()->summary().params == fine, 10000);
    window.showTab(MainWindow::TuningTab);
    QVERIFY(!window.tuningPanel()->isEdited());
    QVERIFY(window.tuningPanel()->params() == fine);
    auto *band = window.findChild<QDoubleSpinBox *>(QStringLiteral("dtwBandSpin"));
    auto *rates = window.findChild<QDoubleSpinBox *>(QStringLiteral("dtwRatesSpin"));
    QVERIFY(band && rates);
    QCOMPARE(band->value(), 13.0); // 12.5% shown to the whole percent
    band->setValue(20.0);
    QVERIFY(window.tuningPanel()->isEdited());
    QTest::mouseClick(window.findChild<QPushButton *>(QStringLiteral("applyParams")), Qt::LeftButton);
    QTRY_COMPARE_WITH_TIMEOUT(window.session()->summary().params.dtwBand, 0.2, 10000);
    QCOMPARE(window.session()->params().dtwRateWeight, 0.333);
    QCOMPARE(window.session()->params().epsilon, 0.123);
    QCOMPARE(window.session()->params().verdict.falseAcceptRate, 0.0512);
    QTRY_VERIFY(!window.tuningPanel()->isEdited());
    // An Apply is an edit to undo and redo like any other.
    window.undoStack()->undo();
    QTRY_VERIFY_WITH_TIMEOUT(window.session()->summary().params == fine, 10000);
    QTRY_COMPARE(band->value(), 13.0);
    window.undoStack()->redo();
    QTRY_COMPARE_WITH_TIMEOUT(window.session()->summary().params.dtwBand, 0.2, 10000);
    QTRY_COMPARE(band->value(), 20.0);
    QTRY_VERIFY(!window.tuningPanel()->isEdited());
    // Two Applies before the library has answered the first: each is undone on its own, the
    // second back to the first's value (not to what the library had before both).
    auto *apply = window.findChild<QPushButton *>(QStringLiteral("applyParams"));
    band->setValue(30.0);
    QTest::mouseClick(apply, Qt::LeftButton);
    band->setValue(40.0);
    QVERIFY(apply->isEnabled());
    QTest::mouseClick(apply, Qt::LeftButton);
    QCOMPARE(window.session()->params().dtwBand, 0.2); // neither answered yet
    QTRY_COMPARE_WITH_TIMEOUT(window.session()->summary().params.dtwBand, 0.4, 10000);
    window.undoStack()->undo();
    QTRY_COMPARE_WITH_TIMEOUT(window.session()->summary().params.dtwBand, 0.3, 10000);
    window.undoStack()->undo();
    QTRY_COMPARE_WITH_TIMEOUT(window.session()->summary().params.dtwBand, 0.2, 10000);
    QTRY_COMPARE(band->value(), 20.0);
    // An Apply the library refuses (a band out of range, as only a bad caller could send)
    // changes nothing, and leaves nothing on the undo stack to undo.
    const int done = window.undoStack()->index(); // two Applies undone above: both are dropped by the push
    const QString lastEdit = window.undoStack()->undoText();
    IndexParams outOfRange = window.session()->params();
    outOfRange.dtwBand = 5.0;
    QSignalSpy refused(window.session(), &LibrarySession::requestFinished);
    emit window.tuningPanel()->applyRequested(outOfRange);
    QCOMPARE(window.undoStack()->count(), done + 1); // pushed at once, as every edit
    QTRY_VERIFY_WITH_TIMEOUT(!refused.isEmpty(), 10000);
    QVERIFY(!refused.at(0).at(1).toBool());
    QVERIFY2(refused.at(0).at(2).toString().contains(QLatin1String("DTW band")),
             qPrintable(refused.at(0).at(2).toString()));
    QCOMPARE(window.undoStack()->index(), done);
    QCOMPARE(window.undoStack()->count(), done);
    QCOMPARE(window.undoStack()->undoText(), lastEdit);
    QCOMPARE(window.session()->params().dtwBand, 0.2);
    // With the second opinion off there is no DTW, so its band and rates cannot be edited.
    auto *rerank = window.findChild<QSpinBox *>(QStringLiteral("dtwRerankSpin"));
    QVERIFY(band->isEnabled() && rates->isEnabled());
    rerank->setValue(0);
    QVERIFY(!band->isEnabled() && !rates->isEnabled());
    rerank->setValue(IndexParams{}.dtwRerank);
    QVERIFY(band->isEnabled() && !window.tuningPanel()->isEdited());
}

void TestUiMainWindow::switchingLibrariesShowsOnlyTheNewOne()
{
    MOTIONDEX_REQUIRE_SHARED_DATA(QStringLiteral("auslan-hq/tctodd2"));
    QTemporaryDir dir;
    const QString signsA = copySigns(dir, QStringLiteral("tctodd1"), kSigns.mid(0, 3), QStringLiteral("a"));
    const QString signsB = copySigns(dir, QStringLiteral("tctodd2"), kSigns.mid(3, 3), QStringLiteral("b"));
    const QString libraryA = dir.filePath(QStringLiteral("a.motiondex"));
    const QString libraryB = dir.filePath(QStringLiteral("b.motiondex"));
    MainWindow window(testWindowOptions(libraryB));
    window.show();
    QTRY_VERIFY_WITH_TIMEOUT(window.isLibraryReady(), 10000);
    QSignalSpy imported(&window, &MainWindow::importDone);
    window.importPaths({signsB});
    QVERIFY(imported.wait(30000));
    QTRY_VERIFY_WITH_TIMEOUT(upToDate(window) && window.session()->summary().stats.takes == 9, 10000);

    // Library A: its own takes, a query, a search filter, an ε of its own and an edit to undo.
    window.openLibrary(libraryA);
    QTRY_VERIFY_WITH_TIMEOUT(window.isLibraryReady(), 10000);
    imported.clear();
    window.importPaths({signsA});
    QVERIFY(imported.wait(30000));
    QTRY_VERIFY_WITH_TIMEOUT(upToDate(window) && window.session()->summary().stats.takes == 9, 10000);
    IndexParams paramsA = window.session()->params();
    paramsA.epsilon = 0.35;
    window.session()->applyParams(paramsA);
    QTRY_VERIFY_WITH_TIMEOUT(upToDate(window) && window.session()->summary().params.epsilon == 0.35, 10000);
    QSignalSpy ranked(&window, &MainWindow::matchesUpdated);
    window.matchTake(window.session()->takes()->at(0).id);
    QVERIFY(ranked.wait(10000));
    auto *matchView = window.findChild<QTableView *>(QStringLiteral("matchTable"));
    QTRY_VERIFY(matchView->model()->rowCount() > 0);
    window.findChild<QLineEdit *>(QStringLiteral("searchEdit"))->setText(QStringLiteral("alive"));
    QTRY_COMPARE(window.libraryPanel()->view()->model()->rowCount(), 3);
    window.libraryPanel()->view()->selectRow(0);
    const QStringList labelsA = columnTexts(window.session()->takes(), TakeTableModel::Label);

    // Library B again: every panel shows B only.
    window.openLibrary(libraryB);
    QTRY_VERIFY_WITH_TIMEOUT(window.isLibraryReady() && upToDate(window), 10000);
    LibrarySession *b = window.session();
    QCOMPARE(b->path(), libraryB);
    QTRY_COMPARE(window.libraryPanel()->view()->model()->rowCount(), 9);
    QCOMPARE(window.findChild<QLineEdit *>(QStringLiteral("searchEdit"))->text(), QString());
    for (const QString &label : columnTexts(window.libraryPanel()->view()->model(), TakeTableModel::Label)) {
        QVERIFY2(!labelsA.contains(label), qPrintable(label));
        QVERIFY(kSigns.mid(3, 3).contains(label));
    }
    QCOMPARE(matchView->model()->rowCount(), 0);
    QCOMPARE(window.findChild<QTableView *>(QStringLiteral("traceTable"))->model()->rowCount(), 0);
    QVERIFY(window.tracePanel()->explanationLabel()->text().contains(QStringLiteral("No query yet")));
    QCOMPARE(b->params().epsilon, IndexParams{}.epsilon); // A's ε stayed in A's file
    QCOMPARE(window.findChild<QDoubleSpinBox *>(QStringLiteral("epsilonSpin"))->value(), IndexParams{}.epsilon);
    QVERIFY(!window.undoStack()->canUndo()); // A's edits are not B's to undo
    QVERIFY(window.libraryPanel()->currentTakeId() == 0);

    // And A, reopened, has its own ε back.
    window.openLibrary(libraryA);
    QTRY_VERIFY_WITH_TIMEOUT(window.isLibraryReady(), 10000);
    QCOMPARE(window.session()->params().epsilon, 0.35);
}

void TestUiMainWindow::takeOfAnotherLayoutIsRefused()
{
    MOTIONDEX_REQUIRE_SHARED_DATA(QStringLiteral("hugadb/HuGaDB_v1_walking_01_00.txt"));
    QTemporaryDir dir;
    MainWindow window(testWindowOptions(dir.filePath(QStringLiteral("demo.motiondex"))));
    window.show();
    QTRY_VERIFY_WITH_TIMEOUT(window.isLibraryReady(), 10000);
    window.enrollTakes(demoLibraryTakes(), QStringLiteral("demo"));
    QTRY_VERIFY_WITH_TIMEOUT(upToDate(window) && window.session()->summary().stats.takes == 48, 10000);

    QSignalSpy imported(&window, &MainWindow::importDone);
    window.importPaths({sharedDataPath(QStringLiteral("hugadb/HuGaDB_v1_walking_01_00.txt"))});
    QVERIFY(imported.wait(30000));
    const ImportReport report = imported.at(0).at(0).value<ImportReport>();
    QCOMPARE(report.count(ImportItem::Status::Refused), 1);
    const QString reason = report.items.front().reason;
    QVERIFY2(reason.contains(QStringLiteral("38 channel")) && reason.contains(QStringLiteral("22 channel")),
             qPrintable(reason));
    QVERIFY(window.lastImportReport().contains(QStringLiteral("HuGaDB_v1_walking_01_00.txt")));
    QCOMPARE(window.session()->takes()->totalCount(), 48); // nothing in the library that cannot be searched
    QCOMPARE(window.session()->summary().unindexed, std::size_t(0));
    QVERIFY(window.messages()->texts().join(QLatin1Char('\n')).contains(QStringLiteral("refused")));
    // The box says why without Show Details: the file and its reason.
    auto *box = window.findChild<QMessageBox *>(QStringLiteral("importReport"));
    QVERIFY(box);
    QVERIFY2(box->informativeText().contains(QStringLiteral("HuGaDB_v1_walking_01_00.txt"))
                 && box->informativeText().contains(reason),
             qPrintable(box->informativeText()));

    // A stream of another layout is no match, and the verdict says why.
    Take walk = loadTake(sharedDataPath(QStringLiteral("hugadb/HuGaDB_v1_walking_01_00.txt")).toStdString());
    walk.frames.conservativeResize(300, walk.frames.cols());
    window.startReplay(walk, false);
    auto *verdict = window.findChild<QLabel *>(QStringLiteral("verdictLabel"));
    QTRY_VERIFY_WITH_TIMEOUT(verdict->text().contains(QStringLiteral("No take of this layout")), 10000);
    QVERIFY2(verdict->text().contains(QStringLiteral("No match"))
                 && verdict->text().contains(QStringLiteral("38 channels")),
             qPrintable(verdict->text()));
    window.stopSource();
}

void TestUiMainWindow::shortcutsWorkEveryTime()
{
    QTemporaryDir dir;
    MainWindow window(testWindowOptions(dir.filePath(QStringLiteral("keys.motiondex"))));
    window.show();
    window.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&window));
    QTRY_VERIFY_WITH_TIMEOUT(window.isLibraryReady(), 10000);
    window.showTab(MainWindow::LibraryTab); // F5 works on any tab, not just Record
    CaptureController *capture = window.capture();
    QAction *start = action(window, "startSourceAction");
    QVERIFY(start);
    const QKeySequence shortcut = start->shortcut();
    for (int round = 0; round < 2; ++round) {
        QTest::keyClick(&window, Qt::Key_F5);
        QTRY_VERIFY_WITH_TIMEOUT(capture->isRunning(), 10000);
        QCOMPARE(start->text(), QStringLiteral("Stop source"));
        QTest::keyClick(&window, Qt::Key_F5);
        QTRY_VERIFY(!capture->isRunning() && !capture->isStarting());
        QCOMPARE(start->text(), QStringLiteral("Start source"));
        QCOMPARE(start->shortcut(), shortcut); // a text change keeps the shortcut
    }
    // Ctrl+R twice, twice: record, stop (a review), record, stop.
    QTest::keyClick(&window, Qt::Key_F5);
    QTRY_VERIFY_WITH_TIMEOUT(capture->isRunning(), 10000);
    for (int round = 0; round < 2; ++round) {
        QTest::keyClick(&window, Qt::Key_R, Qt::ControlModifier);
        QTRY_VERIFY(capture->isRecording());
        QTest::qWait(300);
        QTest::keyClick(&window, Qt::Key_R, Qt::ControlModifier);
        QTRY_VERIFY(!capture->isRecording());
        QTRY_VERIFY(window.recordPanel()->hasReview());
    }
    QTest::keyClick(&window, Qt::Key_F5);
    QTRY_VERIFY(!capture->isRunning());
}

void TestUiMainWindow::cancelOfAQueuedImport()
{
    MOTIONDEX_REQUIRE_SHARED_DATA(QStringLiteral("auslan-hq/tctodd3"));
    QTemporaryDir dir;
    MainWindow window(testWindowOptions(dir.filePath(QStringLiteral("cancel.motiondex"))));
    window.show();
    QTRY_VERIFY_WITH_TIMEOUT(window.isLibraryReady(), 10000);
    QSignalSpy imported(&window, &MainWindow::importDone);
    window.importPaths(
        {sharedDataPath(QStringLiteral("auslan-hq/tctodd3")), sharedDataPath(QStringLiteral("auslan-hq/tctodd4"))});
    window.importPaths({sharedDataPath(QStringLiteral("auslan-hq/tctodd5"))});
    // The second import's own dialog: cancel it while it waits behind the first.
    const auto dialogs = window.findChildren<QProgressDialog *>(QStringLiteral("importProgress"));
    QCOMPARE(dialogs.size(), 2);
    QProgressDialog *second = dialogs.last();
    emit second->canceled(); // what its Cancel button sends
    QTRY_COMPARE_WITH_TIMEOUT(imported.count(), 2, 60000);
    const ImportReport first = imported.at(0).at(0).value<ImportReport>();
    const ImportReport cancelled = imported.at(1).at(0).value<ImportReport>();
    QCOMPARE(first.count(ImportItem::Status::Imported), 570);
    QVERIFY(!first.cancelled);
    QVERIFY(cancelled.cancelled);
    QCOMPARE(cancelled.count(ImportItem::Status::Imported), 0);
    QTRY_COMPARE(window.session()->takes()->totalCount(), 570);
}

void TestUiMainWindow::deleteIsUndoable()
{
    QTemporaryDir dir;
    MainWindow window(testWindowOptions(dir.filePath(QStringLiteral("undo.motiondex"))));
    window.show();
    window.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&window));
    QTRY_VERIFY_WITH_TIMEOUT(window.isLibraryReady(), 10000);
    window.enrollTakes(demoLibraryTakes(), QStringLiteral("demo"));
    QTRY_VERIFY_WITH_TIMEOUT(upToDate(window) && window.session()->summary().stats.takes == 48, 10000);
    window.undoStack()->clear();
    QTableView *view = window.libraryPanel()->view();
    view->setFocus();
    view->selectRow(0);
    view->selectionModel()->select(view->model()->index(1, 0), QItemSelectionModel::Select | QItemSelectionModel::Rows);
    const QList<qint64> ids = window.libraryPanel()->selectedIds();
    QCOMPARE(ids.size(), 2);
    const QString label = window.session()->takes()->labelOf(ids[0]);
    QTest::keyClick(view, Qt::Key_Delete);
    QTRY_COMPARE_WITH_TIMEOUT(window.session()->takes()->totalCount(), 46, 10000);
    QTRY_VERIFY(upToDate(window) && window.session()->summary().stats.takes == 46);
    QTest::keyClick(&window, Qt::Key_Z, Qt::ControlModifier);
    QTRY_COMPARE_WITH_TIMEOUT(window.session()->takes()->totalCount(), 48, 10000);
    QCOMPARE(window.session()->takes()->labelOf(ids[0]), label); // back under its own id
    QTRY_VERIFY(upToDate(window) && window.session()->summary().stats.takes == 48);
    window.undoStack()->redo();
    QTRY_COMPARE_WITH_TIMEOUT(window.session()->takes()->totalCount(), 46, 10000);
    window.undoStack()->undo();
    QTRY_COMPARE_WITH_TIMEOUT(window.session()->takes()->totalCount(), 48, 10000);
}

void TestUiMainWindow::filesOnTheCommandLine()
{
    MOTIONDEX_REQUIRE_SHARED_DATA(QStringLiteral("auslan-hq/tctodd1/hello-1.tsd"));
    QTemporaryDir dir;
    const QString library = dir.filePath(QStringLiteral("other.motiondex"));
    MainWindow window(testWindowOptions(dir.filePath(QStringLiteral("first.motiondex"))));
    QTRY_VERIFY_WITH_TIMEOUT(window.isLibraryReady(), 10000);
    QSignalSpy imported(&window, &MainWindow::importDone);
    // `motiondex other.motiondex hello-1.tsd`: the library opens, the take goes into it.
    window.openFiles({library, sharedDataPath(QStringLiteral("auslan-hq/tctodd1/hello-1.tsd"))});
    QVERIFY(imported.wait(20000));
    QCOMPARE(window.session()->path(), library);
    QTRY_COMPARE(window.session()->takes()->totalCount(), 1);
    QCOMPARE(window.session()->takes()->labels(), QStringList{QStringLiteral("hello")});
}

void TestUiMainWindow::emptyLibrarySaysSo()
{
    QTemporaryDir dir;
    MainWindow window(testWindowOptions(dir.filePath(QStringLiteral("empty.motiondex"))));
    QTRY_VERIFY_WITH_TIMEOUT(window.isLibraryReady(), 10000);
    QSignalSpy ranked(&window, &MainWindow::matchesUpdated);
    Take take;
    take.frames = Eigen::MatrixXd::Random(200, 22);
    take.frameRate = 100;
    take.label = std::string(1, 'x'); // not = "x": GCC 12 reports a false -Wrestrict for that at -O2
    window.startReplay(take, true);
    QVERIFY(ranked.wait(10000));
    QTRY_VERIFY(window.findChild<QLabel *>(QStringLiteral("matchStatus"))->text().contains(QStringLiteral("empty")));
    QCOMPARE(window.session()->matches()->rowCount(), 0);
    window.stopSource();
}

void TestUiMainWindow::trimMarkersDragWithMouse()
{
    QTemporaryDir dir;
    MainWindow window(testWindowOptions(dir.filePath(QStringLiteral("trim.motiondex"))));
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QTRY_VERIFY_WITH_TIMEOUT(window.isLibraryReady(), 10000);
    window.showTab(MainWindow::RecordTab);

    // Record a whole (non-looping) replay: it ends by itself and becomes the review.
    window.startReplay(demoReplayTake(1), false);
    window.setRecording(true);
    QTRY_VERIFY_WITH_TIMEOUT(window.recordPanel()->hasReview(), 15000);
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
    QVERIFY2(dragged > last / 8 && dragged < last * 3 / 8,
             qPrintable(QStringLiteral("%1 of %2").arg(dragged).arg(last)));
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
    QTRY_COMPARE_WITH_TIMEOUT(window.session()->takes()->rowCount(), 1, 10000);
    QCOMPARE(window.session()->takes()->at(0).frames, last - dragged + 1);
}

void TestUiMainWindow::corruptLibraryIsReported()
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("corrupt.motiondex"));
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(QByteArray(8192, '\x5a'));
    f.close();
    MainWindow window(testWindowOptions(path));
    QSignalSpy failed(&window, &MainWindow::libraryFailedToOpen);
    QVERIFY(failed.wait(10000));
    QVERIFY2(failed.at(0).at(0).toString().contains(QStringLiteral("not a MotionDex library")),
             qPrintable(failed.at(0).at(0).toString()));
    QVERIFY(window.findChild<QWidget *>(QStringLiteral("libraryErrorBox")));
    QVERIFY(!action(window, "importFilesAction")->isEnabled()); // nothing to import into
    QFile check(path);
    QVERIFY(check.open(QIODevice::ReadOnly));
    QCOMPARE(check.readAll(), QByteArray(8192, '\x5a')); // left unchanged
}

QTEST_MAIN(TestUiMainWindow)
#include "tst_ui_mainwindow.moc"
