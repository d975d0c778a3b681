#include "shared_data.h"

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
    take.label = "x";
    window.startReplay(take, true);
    QVERIFY(ranked.wait(10000));
    QVERIFY(window.findChild<QLabel *>(QStringLiteral("matchStatus"))->text().contains(QStringLiteral("empty")));
    QCOMPARE(window.matchModel()->rowCount(), 0);
    window.stopSource();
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
