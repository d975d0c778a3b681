// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

// The users' workflows in the window, offscreen, on real data. The Practice
// tab as a teacher uses it: a library of Auslan sessions 1–5 (20 signs), the
// student's attempts are session 6's takes of those signs, never in the
// library, graded against the sign asked for; then the session's CSV and
// printed report. The Compare tab as a therapist uses it: HuGaDB walks of five
// participants, a new walk of one of them and walks of others compared with
// that participant's references.
#include "csv_file.h"
#include "pdf_text.h"
#include "shared_data.h"
#include "window_options.h"

#include "capture_controller.h"
#include "comparison_panel.h"
#include "library_panel.h"
#include "library_session.h"
#include "library_store.h"
#include "main_window.h"
#include "practice_panel.h"
#include "segmentation_study.h"
#include "session_records.h"
#include "take_loader.h"
#include "take_table_model.h"

#include <QAction>
#include <QApplication>
#include <QChartView>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileInfo>
#include <QGroupBox>
#include <QInputDialog>
#include <QJsonArray>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableView>
#include <QTableWidget>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTextStream>
#include <QTimer>
#include <QUndoStack>

#include <algorithm>
#include <map>
#include <memory>
#include <optional>

using namespace motiondex;

namespace {

constexpr int kWaitMs = 120000;

// Under ThreadSanitizer this multi-threaded test cannot start poppler: QProcess's
// child trips TSan's fork check, and the next thread the test starts dies
// ("starting new threads after multi-threaded fork is not supported"). There
// the report is only checked to be a whole PDF file; the default and ASan runs
// read it back with pdftotext.
#if defined(__SANITIZE_THREAD__)
constexpr bool kReadsPdfBack = false;
#else
constexpr bool kReadsPdfBack = true;
#endif

// A whole PDF file: its header and its end-of-file marker.
bool isWholePdf(const QString &path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return false;
    const QByteArray bytes = file.readAll();
    return bytes.startsWith("%PDF-") && bytes.trimmed().endsWith("%%EOF");
}

// The file-name stems of the first 20 signs of the data set's (alphabetical) listing.
QStringList signs()
{
    QStringList names;
    for (const QFileInfo &f : QDir(sharedDataPath(QStringLiteral("auslan-hq/tctodd1")))
                                  .entryInfoList({QStringLiteral("*-1.tsd")}, QDir::Files, QDir::Name))
        names << f.fileName().chopped(6);
    return names.mid(0, 20);
}

QString attemptFile(const QString &session, const QString &sign, int take)
{
    return sharedDataPath(QStringLiteral("auslan-hq/%1/%2-%3.tsd").arg(session, sign).arg(take));
}

// The label the library gives a sign's takes ("change_mind_-1.tsd" is "change_mind").
QString labelOf(const QString &sign)
{
    return QString::fromStdString(labelFor(QStringLiteral("%1-1.tsd").arg(sign).toStdString(), LabelSource::FileName));
}

// Answers the next input dialogs (Edit ▸ Add to a lesson's, Rename a label's)
// with `answers`, one each, typed or chosen from the dialog's list, and OK.
// Returns how many it has answered so far.
std::shared_ptr<int> answerInputDialogs(QStringList answers)
{
    auto answered = std::make_shared<int>(0);
    auto *timer = new QTimer;
    timer->setInterval(20);
    QObject::connect(timer, &QTimer::timeout, [timer, answers, answered]() mutable {
        for (QWidget *w : QApplication::topLevelWidgets())
            if (auto *dialog = qobject_cast<QInputDialog *>(w); dialog && dialog->isVisible()) {
                dialog->setTextValue(answers.takeFirst());
                dialog->accept();
                ++*answered;
                if (answers.isEmpty()) {
                    timer->stop();
                    timer->deleteLater();
                }
                return;
            }
    });
    timer->start();
    return answered;
}

} // namespace

class TestUiWorkflows : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void initTestCase();
    void cleanup() { LibrarySession::waitForClosedSessions(); }
    void heldOutAttemptsAreGradedAndReported();
    void aRecordingOnThePracticeTabIsAnAttempt();
    void attemptsAreCutFromTheLiveSourceByMotion();
    void switchingLibrariesStartsANewSession();
    void aNewWalkIsComparedWithThePatientsReferences();

private:
    // A window on a library of the 20 signs' takes of sessions 1–5, indexed.
    bool openLibrary(MainWindow &window, const QString &name);

    QTemporaryDir m_dir;
};

void TestUiWorkflows::initTestCase()
{
    QVERIFY(m_dir.isValid());
}

bool TestUiWorkflows::openLibrary(MainWindow &window, const QString &)
{
    if (!QTest::qWaitFor([&] { return window.session() && window.session()->isReady(); }, kWaitMs))
        return false;
    QStringList files;
    for (const QString &sign : signs())
        for (const char *session : {"tctodd1", "tctodd2", "tctodd3", "tctodd4", "tctodd5"})
            for (int take = 1; take <= 3; ++take)
                files << attemptFile(QString::fromLatin1(session), sign, take);
    window.session()->importPaths(files);
    return QTest::qWaitFor(
        [&] {
            const IndexSummary &s = window.session()->summary();
            return s.state == IndexSummary::State::UpToDate && s.stats.takes == std::size_t(files.size());
        },
        kWaitMs);
}

void TestUiWorkflows::heldOutAttemptsAreGradedAndReported()
{
    MOTIONDEX_REQUIRE_SHARED_DATA(QStringLiteral("auslan-hq/tctodd6"));
    MainWindow window(testWindowOptions(m_dir.filePath(QStringLiteral("signs.motiondex"))));
    window.show();
    QVERIFY(openLibrary(window, QStringLiteral("signs")));
    PracticePanel *panel = window.practicePanel();
    auto *tabs = window.findChild<QTabWidget *>(QStringLiteral("tabs"));
    QVERIFY(tabs);
    // Alt+P opens the tab, and a second press keeps it.
    for (int press = 0; press < 2; ++press) {
        QTest::keyClick(&window, Qt::Key_P, Qt::AltModifier);
        QTRY_COMPARE(tabs->currentWidget(), static_cast<QWidget *>(panel));
    }
    auto *combo = panel->findChild<QComboBox *>(QStringLiteral("practiceTarget"));
    QVERIFY(combo);
    QTRY_COMPARE(combo->count(), 20); // every sign of the library, once
    auto *performer = panel->findChild<QLineEdit *>(QStringLiteral("practicePerformer"));
    QVERIFY(performer);
    performer->setText(QStringLiteral("Kim"));

    // A lesson: only the signs whose label begins with its prefix, for the list and the quiz.
    QStringList labels;
    for (const QString &sign : signs())
        labels << labelOf(sign);
    const QString prefix = labels.at(3).left(1).toUpper(); // the labels are lower case: the prefix ignores case
    const auto inLesson = int(std::count_if(
        labels.begin(), labels.end(), [&](const QString &l) { return l.startsWith(prefix, Qt::CaseInsensitive); }));
    QVERIFY(inLesson >= 2 && inLesson < 20);
    auto *lesson = panel->findChild<QComboBox *>(QStringLiteral("practiceLesson"));
    QVERIFY(lesson && lesson->isEditable());
    lesson->setEditText(prefix);
    QCOMPARE(combo->count(), inLesson);
    for (int quiz = 0; quiz < 10; ++quiz) {
        const QString before = panel->target();
        panel->findChild<QPushButton *>(QStringLiteral("practiceRandom"))->click();
        QVERIFY2(panel->target().startsWith(prefix, Qt::CaseInsensitive), qPrintable(panel->target()));
        QVERIFY(panel->target() != before);
    }
    lesson->setEditText(QString());
    QCOMPARE(combo->count(), 20);

    // A saved lesson: two signs' takes selected on the Library tab, Ctrl+L, a name.
    const QStringList chosen = lessonLabels({labels.at(11), labels.at(2)});
    QTest::keyClick(&window, Qt::Key_L, Qt::AltModifier);
    QTableView *view = window.libraryPanel()->view();
    QTRY_VERIFY(view->isVisible());
    view->setFocus();
    for (int r = 0; r < view->model()->rowCount(); ++r)
        if (chosen.contains(view->model()->index(r, TakeTableModel::Label).data().toString()))
            view->selectionModel()->select(view->model()->index(r, 0),
                                           QItemSelectionModel::Select | QItemSelectionModel::Rows);
    QCOMPARE(window.libraryPanel()->selectedIds().size(), 30); // three takes of five sessions, two signs
    const auto named = answerInputDialogs({QStringLiteral("Lesson A")});
    QTest::keyClick(view, Qt::Key_L, Qt::ControlModifier);
    QTRY_COMPARE(*named, 1);
    QTRY_COMPARE_WITH_TIMEOUT(window.session()->lessons().size(), 1, kWaitMs);
    QCOMPARE(window.session()->lessons().front().name, QStringLiteral("Lesson A"));
    QCOMPARE(window.session()->lessons().front().labels, chosen);
    // The Library tab shows each take's lessons, and finds the lesson's takes by its name.
    TakeTableModel *takes = window.session()->takes();
    for (int r = 0; r < takes->rowCount(); ++r)
        QCOMPARE(takes->index(r, TakeTableModel::Lessons).data().toString(),
                 chosen.contains(takes->at(r).label) ? QStringLiteral("Lesson A") : QString());
    window.session()->setFilterText(QStringLiteral("lesson a"));
    QCOMPARE(view->model()->rowCount(), 30);
    window.session()->setFilterText(QString());
    QCOMPARE(view->model()->rowCount(), takes->rowCount());
    // Ctrl+L again on the same takes adds nothing, and puts nothing on the undo stack.
    const int commands = window.undoStack()->count();
    window.activateWindow(); // the dialog took the focus (and the window's shortcuts) with it
    QVERIFY(QTest::qWaitForWindowActive(&window));
    view->setFocus();
    const auto namedAgain = answerInputDialogs({QStringLiteral("Lesson A")});
    QTest::keyClick(view, Qt::Key_L, Qt::ControlModifier);
    QTRY_COMPARE(*namedAgain, 1);
    QCOMPARE(window.undoStack()->count(), commands);
    QCOMPARE(window.session()->lessons().front().labels, chosen);

    // On the Practice tab the lesson is listed; chosen, the targets and the quiz keep to its signs.
    QTest::keyClick(&window, Qt::Key_P, Qt::AltModifier);
    QTRY_COMPARE(lesson->count(), 1);
    lesson->setCurrentIndex(0);
    QCOMPARE(lesson->currentText(), QStringLiteral("Lesson A"));
    QCOMPARE(combo->count(), 2);
    for (int quiz = 0; quiz < 4; ++quiz) {
        panel->findChild<QPushButton *>(QStringLiteral("practiceRandom"))->click();
        QVERIFY2(chosen.contains(panel->target()), qPrintable(panel->target()));
    }
    // Undone, the lesson is gone: its name, left in the field, begins no label.
    window.undoStack()->undo();
    QTRY_COMPARE_WITH_TIMEOUT(lesson->count(), 0, kWaitMs);
    QCOMPARE(combo->count(), 0);
    window.undoStack()->redo();
    QTRY_COMPARE_WITH_TIMEOUT(combo->count(), 2, kWaitMs);
    // A sign renamed (Edit ▸ Rename a label) stays in its lesson under its new name, in one undo step.
    const auto renaming = answerInputDialogs({chosen.front(), QStringLiteral("zz renamed")});
    window.findChild<QAction *>(QStringLiteral("renameLabelAction"))->trigger();
    QTRY_COMPARE(*renaming, 2);
    const QStringList renamed = lessonLabels({chosen.back(), QStringLiteral("zz renamed")});
    QTRY_COMPARE_WITH_TIMEOUT(window.session()->lessons().front().labels, renamed, kWaitMs);
    QTRY_COMPARE_WITH_TIMEOUT(combo->count(), 2, kWaitMs);
    QVERIFY(panel->setTarget(QStringLiteral("zz renamed")));
    window.undoStack()->undo();
    QTRY_COMPARE_WITH_TIMEOUT(window.session()->lessons().front().labels, chosen, kWaitMs);
    QTRY_VERIFY_WITH_TIMEOUT(window.session()->takes()->labels().contains(chosen.front()), kWaitMs);
    QTRY_VERIFY(panel->setTarget(chosen.front()));
    lesson->setEditText(QString());
    QCOMPARE(combo->count(), 20);

    // The student performs each sign three times (session 6), asked for that sign.
    int asked = 0;
    for (const QString &sign : signs()) {
        QVERIFY2(panel->setTarget(labelOf(sign)), qPrintable(sign));
        panel->gradeFiles({attemptFile(QStringLiteral("tctodd6"), sign, 1),
                           attemptFile(QStringLiteral("tctodd6"), sign, 2),
                           attemptFile(QStringLiteral("tctodd6"), sign, 3)},
                          LoadOptions{});
        asked += 3;
    }
    QTRY_COMPARE_WITH_TIMEOUT(int(panel->attempts().size()), asked, kWaitMs);
    std::map<QString, int> verdicts;
    for (const PracticeAttempt &a : panel->attempts()) {
        QCOMPARE(a.target, QString::fromStdString(labelFor(a.file.toStdString(), LabelSource::FileName)));
        ++verdicts[a.outcome()];
        if (a.outcome() == QLatin1String("match"))
            QCOMPARE(QString::fromStdString(a.grade->matchedLabel), a.target);
        QVERIFY2(a.grade, qPrintable(a.reason));
        QCOMPARE(a.channelNames.size(), qsizetype(22)); // every channel ranked, by name
    }
    // Held out and in a library of 20 signs: most attempts are recognised, few
    // taken for another sign (measured: printed below; the bounds leave room
    // for calibration changes, not for a broken verdict).
    qInfo(
        "held-out session 6 in the window: %d correct, %d wrong sign, %d close but not sure, %d not recognised "
        "of %d",
        verdicts["match"], verdicts["wrong"], verdicts["uncertain"], verdicts["no-match"], asked);
    QVERIFY2(verdicts["match"] >= asked / 2, qPrintable(QString::number(verdicts["match"])));
    QVERIFY2(verdicts["wrong"] <= asked / 20, qPrintable(QString::number(verdicts["wrong"])));

    // What the window shows is what was graded.
    auto *table = panel->findChild<QTableWidget *>(QStringLiteral("practiceAttempts"));
    QVERIFY(table);
    QCOMPARE(table->rowCount(), asked);
    auto *summary = panel->findChild<QLabel *>(QStringLiteral("practiceSummary"));
    QVERIFY2(
        summary->text().contains(QStringLiteral("%1 correct, %2 wrong sign, %3 close but not sure, %4 not recognised")
                                     .arg(verdicts["match"])
                                     .arg(verdicts["wrong"])
                                     .arg(verdicts["uncertain"])
                                     .arg(verdicts["no-match"])),
        qPrintable(summary->text()));
    const PracticeAttempt &last = panel->attempts().back();
    auto *verdict = panel->findChild<QLabel *>(QStringLiteral("practiceVerdict"));
    const auto headlineFits = [&](const PracticeAttempt &a) {
        const QString text = verdict->text();
        if (a.outcome() == QLatin1String("wrong"))
            return text.contains(QString::fromStdString(a.grade->matchedLabel));
        const char *opening = a.outcome() == QLatin1String("match")       ? "Correct: "
                              : a.outcome() == QLatin1String("uncertain") ? "Close to "
                                                                          : "Not recognised as ";
        return text.startsWith(QLatin1String(opening)) && text.contains(a.target);
    };
    QVERIFY2(headlineFits(last), qPrintable(verdict->text()));
    // Choosing an earlier attempt in the table shows its verdict; the attempt
    // graded next is shown again as the last. An attempt close to its sign but
    // below its threshold says where "uncertain" begins.
    auto *shown = panel->findChild<QGroupBox *>(QStringLiteral("practiceShown"));
    auto *details = panel->findChild<QLabel *>(QStringLiteral("practiceDetails"));
    QVERIFY(shown && details);
    for (int row = 0; row < asked - 1; ++row) {
        const PracticeAttempt &a = panel->attempts()[std::size_t(row)];
        if (row > 0 && a.outcome() == last.outcome() && a.outcome() != QLatin1String("uncertain"))
            continue;
        table->setCurrentCell(row, 0);
        QVERIFY2(headlineFits(a), qPrintable(QString::number(row) + ": " + verdict->text()));
        QCOMPARE(shown->title(), QStringLiteral("Attempt %1").arg(row + 1));
        QCOMPARE(details->text().contains(QLatin1String("\"Uncertain\" begins at ")),
                 a.outcome() == QLatin1String("uncertain"));
    }

    // Asked for another sign than the one performed: never "correct".
    const int before = int(panel->attempts().size());
    const QStringList all = signs();
    for (int i = 0; i < all.size(); ++i) {
        QVERIFY(panel->setTarget(labelOf(all[(i + 7) % all.size()])));
        panel->gradeFiles({attemptFile(QStringLiteral("tctodd6"), all[i], 1)}, LoadOptions{});
    }
    QTRY_COMPARE_WITH_TIMEOUT(int(panel->attempts().size()), before + int(all.size()), kWaitMs);
    for (std::size_t i = std::size_t(before); i < panel->attempts().size(); ++i)
        QVERIFY2(panel->attempts()[i].outcome() != QLatin1String("match"), qPrintable(panel->attempts()[i].file));
    QCOMPARE(shown->title(), QStringLiteral("Last attempt"));
    QVERIFY2(headlineFits(panel->attempts().back()), qPrintable(verdict->text()));

    // A file that cannot be read is a row that says why, naming it.
    const QString missing = m_dir.filePath(QStringLiteral("absent-1.tsd"));
    panel->gradeFiles({missing}, LoadOptions{});
    QTRY_COMPARE_WITH_TIMEOUT(int(panel->attempts().size()), before + int(all.size()) + 1, kWaitMs);
    QCOMPARE(panel->attempts().back().outcome(), QStringLiteral("error"));
    QVERIFY2(panel->attempts().back().reason.contains(missing), qPrintable(panel->attempts().back().reason));

    // The session out: CSV rows as graded, and the printed report.
    QSignalSpy exported(panel, &PracticePanel::exportFinished);
    const QString csv = m_dir.filePath(QStringLiteral("session.csv"));
    panel->exportCsv(csv);
    QTRY_COMPARE_WITH_TIMEOUT(exported.count(), 1, kWaitMs);
    QVERIFY2(exported.at(0).at(0).toBool(), qPrintable(exported.at(0).at(1).toString()));
    const auto rows = csvRecords(csv);
    QCOMPARE(rows.size(), panel->attempts().size());
    for (std::size_t i = 0; i < rows.size(); ++i) {
        QCOMPARE(rows[i].at("file"), panel->attempts()[i].file);
        QCOMPARE(rows[i].at("verdict"), panel->attempts()[i].outcome());
    }
    const QString pdf = m_dir.filePath(QStringLiteral("session.pdf"));
    panel->saveReport(pdf);
    QTRY_COMPARE_WITH_TIMEOUT(exported.count(), 2, kWaitMs);
    QVERIFY2(exported.at(1).at(0).toBool(), qPrintable(exported.at(1).at(1).toString()));
    QVERIFY(isWholePdf(pdf));
    if (kReadsPdfBack) {
        const PdfText printed = readPdf(pdf);
        QVERIFY2(printed.error.isEmpty(), qPrintable(printed.error));
        QCOMPARE(printed.title, QStringLiteral("Practice session"));
        const int n = int(rows.size());
        QVERIFY2(hasRow(printed.text, {QStringLiteral("Attempts"), QStringLiteral("%1 at 20 sign(s)").arg(n)}),
                 qPrintable(printed.text.left(1500))); // every attempt was asked for one of the 20 signs
    }
    // An export to a folder that does not exist fails, naming the file.
    const QString unwritable = m_dir.filePath(QStringLiteral("no-such-folder/session.csv"));
    panel->exportCsv(unwritable);
    QTRY_COMPARE_WITH_TIMEOUT(exported.count(), 3, kWaitMs);
    QVERIFY(!exported.at(2).at(0).toBool());
    QVERIFY2(exported.at(2).at(1).toString().contains(unwritable), qPrintable(exported.at(2).at(1).toString()));

    // The session is kept in the library (its real file, read here with a store
    // of its own) with its date and performer, up to its last attempt; a new
    // session is a second record, and the first stays.
    auto *kept = panel->findChild<QLabel *>(QStringLiteral("practiceKept"));
    QTRY_VERIFY2_WITH_TIMEOUT(kept->text().startsWith(QLatin1String("Saved in the library")), qPrintable(kept->text()),
                              kWaitMs);
    auto sessions = [&] {
        LibraryStore store;
        QString error;
        std::vector<std::pair<QString, QJsonObject>> records;
        if (store.open(window.session()->path(), &error))
            records = store.metaWithPrefix(QLatin1String(kPracticeSessionPrefix), &error).value_or(records);
        return records;
    };
    auto records = sessions();
    QCOMPARE(records.size(), std::size_t(1));
    const QJsonObject record = records.front().second;
    QCOMPARE(record.value("performer").toString(), QStringLiteral("Kim"));
    QCOMPARE(record.value("attempts").toInt(), int(panel->attempts().size()));
    QCOMPARE(record.value("graded").toArray().size(), int(panel->attempts().size()));
    QCOMPARE(record.value("outcomes").toObject().value("error").toInt(), 1);
    QCOMPARE(record.value("graded").toArray().last().toObject().value("file").toString(), missing);
    QVERIFY(QDateTime::fromString(record.value("started").toString(), Qt::ISODateWithMs).isValid());
    panel->clearAttempts();
    QVERIFY(kept->text().isEmpty());
    // The new session names the one just ended as Kim's earlier session, with its counts.
    auto *history = panel->findChild<QLabel *>(QStringLiteral("practiceHistory"));
    QVERIFY(history);
    const QString earlier = QStringLiteral("1 earlier session(s) of Kim in this library: %1: %2 of %3 correct")
                                .arg(QDateTime::fromString(record.value("started").toString(), Qt::ISODateWithMs)
                                         .toLocalTime()
                                         .toString(QStringLiteral("yyyy-MM-dd HH:mm")))
                                .arg(record.value("outcomes").toObject().value("match").toInt())
                                .arg(record.value("attempts").toInt());
    QTRY_COMPARE_WITH_TIMEOUT(history->text(), earlier, kWaitMs);
    panel->gradeFiles({attemptFile(QStringLiteral("tctodd6"), all[0], 1)}, LoadOptions{});
    QTRY_VERIFY_WITH_TIMEOUT(kept->text().startsWith(QLatin1String("Saved in the library")), kWaitMs);
    records = sessions();
    QCOMPARE(records.size(), std::size_t(2));
    QCOMPARE(records.front().second, record);
    QCOMPARE(records.back().second.value("attempts").toInt(), 1);
    // The session under way is not an earlier one, whatever the name's case; another student has none.
    performer->setText(QStringLiteral(" kim"));
    emit performer->editingFinished();
    QTRY_COMPARE_WITH_TIMEOUT(history->text(),
                              QString(earlier).replace(QLatin1String("of Kim"), QLatin1String("of kim")), kWaitMs);
    performer->setText(QStringLiteral("Lee"));
    emit performer->editingFinished();
    QTRY_COMPARE_WITH_TIMEOUT(history->text(), QStringLiteral("No earlier session of Lee in this library."), kWaitMs);
}

void TestUiWorkflows::aRecordingOnThePracticeTabIsAnAttempt()
{
    MOTIONDEX_REQUIRE_SHARED_DATA(QStringLiteral("auslan-hq/tctodd6"));
    MainWindow window(testWindowOptions(m_dir.filePath(QStringLiteral("recorded.motiondex"))));
    window.show();
    QVERIFY(openLibrary(window, QStringLiteral("recorded")));
    PracticePanel *panel = window.practicePanel();
    window.showTab(MainWindow::PracticeTab);
    const QString sign = signs().at(3);
    QVERIFY(panel->setTarget(labelOf(sign)));
    // What the capture controller hands over when the student stops recording.
    Take recording = loadTake(attemptFile(QStringLiteral("tctodd6"), sign, 2).toStdString(), LoadOptions{});
    recording.label.clear();
    emit window.capture()->recordingFinished(recording);
    QTRY_COMPARE_WITH_TIMEOUT(int(panel->attempts().size()), 1, kWaitMs);
    QCOMPARE(panel->attempts().front().file, QStringLiteral("recording 1"));
    QCOMPARE(panel->attempts().front().target, labelOf(sign));
    QVERIFY(panel->attempts().front().grade);
    auto *tabs = window.findChild<QTabWidget *>(QStringLiteral("tabs"));
    QCOMPARE(tabs->currentWidget(), static_cast<QWidget *>(panel)); // the teacher stays on the Practice tab
    // Elsewhere a recording is a take to enroll: the Record tab, and no attempt.
    window.showTab(MainWindow::LibraryTab);
    emit window.capture()->recordingFinished(recording);
    QTRY_COMPARE(tabs->currentIndex(), int(MainWindow::RecordTab));
    QTest::qWait(200);
    QCOMPARE(int(panel->attempts().size()), 1);
}

// The teacher's glove flow without Record: a student performs three attempts
// at a sign with pauses between them (session 6's, replayed as one live
// stream at its rate), and each movement is cut from the stream and graded.
void TestUiWorkflows::attemptsAreCutFromTheLiveSourceByMotion()
{
    MOTIONDEX_REQUIRE_SHARED_DATA(QStringLiteral("auslan-hq/tctodd6"));
    MainWindow window(testWindowOptions(m_dir.filePath(QStringLiteral("cut.motiondex"))));
    window.show();
    QVERIFY(openLibrary(window, QStringLiteral("cut")));
    PracticePanel *panel = window.practicePanel();
    const QString sign = signs().at(5);
    QVERIFY(panel->setTarget(labelOf(sign)));
    std::vector<Take> performed;
    for (int take = 1; take <= 3; ++take)
        performed.push_back(loadTake(attemptFile(QStringLiteral("tctodd6"), sign, take).toStdString(), LoadOptions{}));
    const JoinedStream joined = joinWithPauses(performed, 100.0, 1.0);
    Take stream = performed.front();
    stream.frames = joined.frames;
    stream.label.clear();
    stream.source = "student stream";

    auto *cut = panel->findChild<QCheckBox *>(QStringLiteral("practiceCutByMotion"));
    QVERIFY(cut);
    window.showTab(MainWindow::PracticeTab);
    cut->setChecked(true);
    QVERIFY(window.capture()->isCuttingByMotion());
    std::vector<Eigen::Index> cutFrames;
    connect(window.capture(), &CaptureController::recordingFinished, this,
            [&](const Take &take) { cutFrames.push_back(take.frames.rows()); });
    QSignalSpy motion(window.capture(), &CaptureController::motionChanged);
    window.startReplay(stream, false);
    QTRY_COMPARE_WITH_TIMEOUT(int(panel->attempts().size()), 3, kWaitMs);
    QTRY_VERIFY_WITH_TIMEOUT(!window.capture()->isRunning(), kWaitMs); // the replay ends
    QTest::qWait(300);
    QCOMPARE(int(panel->attempts().size()), 3); // and nothing else was cut
    QCOMPARE(motion.count(), 6);                // three starts, three ends
    for (std::size_t i = 0; i < 3; ++i) {
        const PracticeAttempt &a = panel->attempts()[i];
        QVERIFY2(a.grade, qPrintable(a.reason));
        QCOMPARE(a.target, labelOf(sign));
        qInfo("attempt %zu: %lld frames cut for a take of %lld: %s", i + 1, (long long)cutFrames[i],
              (long long)performed[i].frames.rows(), qPrintable(a.outcome()));
        // The cut holds the sign: about its length, with the tail of quiet after it.
        QVERIFY(std::abs(cutFrames[i] - performed[i].frames.rows()) <= 40);
    }
    // The same stream replayed from a file (whose channels are known only once it is read).
    const QString file = m_dir.filePath(QStringLiteral("student-stream.tsd"));
    {
        QFile out(file);
        QVERIFY(out.open(QIODevice::WriteOnly | QIODevice::Text));
        QTextStream text(&out);
        for (Eigen::Index r = 0; r < stream.frames.rows(); ++r)
            for (Eigen::Index c = 0; c < stream.frames.cols(); ++c)
                text << QString::number(stream.frames(r, c), 'f', 6) << (c + 1 < stream.frames.cols() ? '\t' : '\n');
    }
    window.capture()->startFile(file, ReadOptions{});
    QTRY_COMPARE_WITH_TIMEOUT(int(panel->attempts().size()), 6, kWaitMs);
    QTRY_VERIFY_WITH_TIMEOUT(!window.capture()->isRunning(), kWaitMs);
    QTest::qWait(300);
    QCOMPARE(int(panel->attempts().size()), 6);
    for (std::size_t i = 0; i < 3; ++i) // what the file gives is what the take gave
        QCOMPARE(panel->attempts()[3 + i].outcome(), panel->attempts()[i].outcome());

    // A longer pause to end an attempt: at 1.5 s the three signs and the two
    // 1-second pauses between them are one attempt.
    auto *pause = panel->findChild<QDoubleSpinBox *>(QStringLiteral("practicePause"));
    QVERIFY(pause && pause->isEnabled());
    pause->setValue(1.5);
    QCOMPARE(window.capture()->isCuttingByMotion(), true);
    window.startReplay(stream, false);
    QTRY_COMPARE_WITH_TIMEOUT(int(panel->attempts().size()), 7, kWaitMs);
    QTRY_VERIFY_WITH_TIMEOUT(!window.capture()->isRunning(), kWaitMs);
    QTest::qWait(300);
    QCOMPARE(int(panel->attempts().size()), 7);
    Eigen::Index signFrames = 0;
    for (const Take &t : performed)
        signFrames += t.frames.rows();
    QVERIFY2(cutFrames.back() >= signFrames + 150, qPrintable(QString::number(cutFrames.back())));
    pause->setValue(SegmenterOptions{}.quietSeconds);

    // Away from the Practice tab (or with the box cleared) nothing is cut.
    window.showTab(MainWindow::RecordTab);
    QVERIFY(!window.capture()->isCuttingByMotion());
    window.showTab(MainWindow::PracticeTab);
    QVERIFY(window.capture()->isCuttingByMotion());
    cut->setChecked(false);
    QVERIFY(!window.capture()->isCuttingByMotion());
}

void TestUiWorkflows::switchingLibrariesStartsANewSession()
{
    MOTIONDEX_REQUIRE_SHARED_DATA(QStringLiteral("auslan-hq/tctodd6"));
    MainWindow window(testWindowOptions(m_dir.filePath(QStringLiteral("first.motiondex"))));
    QVERIFY(openLibrary(window, QStringLiteral("first")));
    // Signs are shorter than two of the Compare tab's windows: it compares them whole.
    auto *compareWindow = window.comparisonPanel()->findChild<QSpinBox *>(QStringLiteral("comparisonWindow"));
    QVERIFY(compareWindow);
    QTRY_COMPARE(compareWindow->value(), 0);
    PracticePanel *panel = window.practicePanel();
    QVERIFY(panel->setTarget(labelOf(signs().front())));
    panel->gradeFiles({attemptFile(QStringLiteral("tctodd6"), signs().front(), 1)}, LoadOptions{});
    QTRY_COMPARE_WITH_TIMEOUT(int(panel->attempts().size()), 1, kWaitMs);
    // Another, empty library: no attempt and no target of the first one remains.
    window.openLibrary(m_dir.filePath(QStringLiteral("second.motiondex")));
    QTRY_VERIFY_WITH_TIMEOUT(window.session() && window.session()->isReady()
                                 && window.session()->path().endsWith(QLatin1String("second.motiondex")),
                             kWaitMs);
    QCOMPARE(int(panel->attempts().size()), 0);
    QTRY_COMPARE(panel->findChild<QComboBox *>(QStringLiteral("practiceTarget"))->count(), 0);
    QVERIFY(!panel->setTarget(labelOf(signs().front())));
}

void TestUiWorkflows::aNewWalkIsComparedWithThePatientsReferences()
{
    MOTIONDEX_REQUIRE_SHARED_DATA(QStringLiteral("hugadb/HuGaDB_v1_walking_04_04.txt"));
    const auto walk = [](const char *participantAndTake) {
        return sharedDataPath(QStringLiteral("hugadb/HuGaDB_v1_walking_%1.txt").arg(QLatin1String(participantAndTake)));
    };
    MainWindow window(testWindowOptions(m_dir.filePath(QStringLiteral("gait.motiondex"))));
    window.show();
    QVERIFY(QTest::qWaitFor([&] { return window.session() && window.session()->isReady(); }, kWaitMs));
    QStringList files;
    for (const char *take : {"01_00", "01_01", "01_02", "04_00", "04_01", "04_02", "04_03", "06_00", "06_01", "06_02",
                             "09_00", "09_01", "09_02", "12_00", "12_01", "12_02"})
        files << walk(take);
    window.session()->importPaths(files);
    QVERIFY(QTest::qWaitFor(
        [&] {
            const IndexSummary &s = window.session()->summary();
            return s.state == IndexSummary::State::UpToDate && s.stats.takes == 16;
        },
        kWaitMs));
    ComparisonPanel *panel = window.comparisonPanel();
    auto *tabs = window.findChild<QTabWidget *>(QStringLiteral("tabs"));
    QTest::keyClick(&window, Qt::Key_M, Qt::AltModifier);
    QTRY_COMPARE(tabs->currentWidget(), static_cast<QWidget *>(panel));
    QTRY_VERIFY(panel->setReferenceLabel(QStringLiteral("HuGaDB_v1_walking_04")));
    // Walks of thousands of frames are cut into windows until the user chooses.
    QTRY_COMPARE(panel->findChild<QSpinBox *>(QStringLiteral("comparisonWindow"))->value(), 128);
    panel->setWindow(128, 64);
    const auto median = [](const Comparison &c) {
        std::vector<double> d;
        for (const ChannelDifference &p : c.profile)
            d.push_back(p.deviations);
        std::sort(d.begin(), d.end());
        return d.empty() ? -1.0 : d[d.size() / 2];
    };
    const auto compare = [&](const QString &file) -> std::optional<Comparison> {
        QSignalSpy done(panel, &ComparisonPanel::compared);
        panel->compareFile(file, LoadOptions{});
        if (!done.wait(kWaitMs))
            return std::nullopt;
        return panel->comparison();
    };

    // Participant 04's new walk (not in the library): within the references' spread.
    const auto own = compare(walk("04_04"));
    QVERIFY(own);
    QVERIFY2(own->error.isEmpty(), qPrintable(own->error));
    QCOMPARE(int(own->windows.size()), (6188 - 128) / 64 + 1);
    QCOMPARE(own->references, 4);
    QCOMPARE(own->channelNames.size(), qsizetype(38));
    QVERIFY2(median(*own) < 1.0, qPrintable(QString::number(median(*own))));
    auto *channels = panel->findChild<QTableWidget *>(QStringLiteral("comparisonChannels"));
    QCOMPARE(channels->rowCount(), 38);
    for (int r = 1; r < channels->rowCount(); ++r) // most different first
        QVERIFY(channels->item(r - 1, 1)->text().toDouble() >= channels->item(r, 1)->text().toDouble());
    auto *summary = panel->findChild<QLabel *>(QStringLiteral("comparisonSummary"));
    QVERIFY2(summary->text().contains(QStringLiteral("%1 window(s)").arg(own->windows.size())),
             qPrintable(summary->text()));
    // Its windows are judged by thresholds calibrated on windows, so the patient's own
    // walk is recognised in time (measured 52 of 95; by whole-walk thresholds none was).
    QVERIFY(own->windowCalibration.isCalibrated());
    QVERIFY2(own->count(VerdictKind::Match) >= int(own->windows.size()) / 3,
             qPrintable(QString::number(own->count(VerdictKind::Match))));
    auto *calibration = panel->findChild<QLabel *>(QStringLiteral("comparisonCalibration"));
    QVERIFY2(calibration->text().contains(QStringLiteral("calibrated on %1 windows of 128 frames")
                                              .arg(own->windowCalibration.thresholds.wrongSamples)),
             qPrintable(calibration->text()));
    // Every comparison on the tab is kept in the library: the trend starts with this one.
    auto *trend = panel->findChild<QTableWidget *>(QStringLiteral("comparisonTrend"));
    QCOMPARE(trend->rowCount(), 1);
    QCOMPARE(trend->item(0, 1)->text(), QStringLiteral("%1 of 95 windows (%2%)")
                                            .arg(own->count(VerdictKind::Match))
                                            .arg(100.0 * own->count(VerdictKind::Match) / 95.0, 0, 'f', 0));
    QVERIFY(own->kept);

    // Other participants' walks: far from participant 04's, and their windows not taken for theirs.
    int windows = 0, accepted = 0;
    for (const char *other : {"06_06", "12_06"}) {
        const auto c = compare(walk(other));
        QVERIFY(c && c->error.isEmpty());
        QVERIFY2(median(*c) > 2.0, qPrintable(QStringLiteral("%1: %2").arg(QLatin1String(other)).arg(median(*c))));
        windows += int(c->windows.size());
        accepted += c->count(VerdictKind::Match);
    }
    QVERIFY2(accepted <= 0.03 * windows, qPrintable(QStringLiteral("%1 of %2").arg(accepted).arg(windows)));
    QCOMPARE(trend->rowCount(), 3); // 04_04 and 06_06 kept before, and 12_06 now
    QCOMPARE(trend->item(0, 3)->text(), QStringLiteral("HuGaDB_v1_walking_04_04.txt"));
    QCOMPARE(trend->item(2, 0)->text(), QStringLiteral("now"));

    // A recording made on this tab is compared too; a file of another layout is refused, naming it.
    Take recorded = loadTake(walk("04_04").toStdString(), LoadOptions{});
    emit window.capture()->recordingFinished(recorded);
    QTRY_VERIFY_WITH_TIMEOUT(panel->comparison() && panel->comparison()->take.startsWith(QLatin1String("recording")),
                             kWaitMs);
    QCOMPARE(tabs->currentWidget(), static_cast<QWidget *>(panel));
    const auto glove = compare(sharedDataPath(QStringLiteral("auslan-hq/tctodd6/hello-1.tsd")));
    QVERIFY(glove);
    QVERIFY2(glove->error.contains(QLatin1String("hello-1.tsd")) && glove->error.contains(QLatin1String("22 channels")),
             qPrintable(glove->error));
    // The refusal adds nothing to the trend, and the earlier comparisons stay listed.
    QCOMPARE(trend->rowCount(), 4); // 04_04, 06_06, 12_06 and the recording
    QCOMPARE(trend->item(0, 3)->text(), QStringLiteral("HuGaDB_v1_walking_04_04.txt"));
    QVERIFY(trend->item(3, 0)->text() != QStringLiteral("now"));

    // Stride by stride (Alt+Y: "By gait cycle"): the walk cut into its gait cycles,
    // judged by thresholds calibrated on the library's strides; pressed twice, back to windows.
    auto *byCycle = panel->findChild<QCheckBox *>(QStringLiteral("comparisonByCycle"));
    QVERIFY(byCycle && !byCycle->isChecked());
    QTest::keyClick(&window, Qt::Key_Y, Qt::AltModifier);
    QTRY_VERIFY(byCycle->isChecked());
    const auto strides = compare(walk("04_04"));
    QVERIFY(strides);
    QVERIFY2(strides->error.isEmpty(), qPrintable(strides->error));
    QVERIFY(strides->gaitCycles && strides->windowCalibration.gaitCycles);
    QVERIFY2(strides->windows.size() >= 100 && strides->windows.size() <= 130,
             qPrintable(QString::number(strides->windows.size())));
    QVERIFY2(summary->text().contains(QStringLiteral("%1 stride(s)").arg(strides->windows.size())),
             qPrintable(summary->text()));
    QVERIFY2(calibration->text().contains(QLatin1String("strides of about")), qPrintable(calibration->text()));
    QCOMPARE(trend->item(trend->rowCount() - 1, 1)->text(),
             QStringLiteral("%1 of %2 strides (%3%)")
                 .arg(strides->count(VerdictKind::Match))
                 .arg(strides->windows.size())
                 .arg(100.0 * strides->count(VerdictKind::Match) / double(strides->windows.size()), 0, 'f', 0));
    QVERIFY2(strides->count(VerdictKind::Match) >= int(strides->windows.size()) / 2,
             qPrintable(QString::number(strides->count(VerdictKind::Match))));
    QTest::keyClick(&window, Qt::Key_Y, Qt::AltModifier);
    QTRY_VERIFY(!byCycle->isChecked());

    // As a whole recording: one verdict, and the trend says so rather than "1 of 1 windows".
    panel->setWindow(0, 0);
    auto *hop = panel->findChild<QSpinBox *>(QStringLiteral("comparisonHop"));
    QVERIFY(hop && !hop->isEnabled()); // no windows, so no hop between them
    const auto whole = compare(walk("04_04"));
    QVERIFY(whole && whole->error.isEmpty());
    QCOMPARE(int(whole->windows.size()), 1);
    QCOMPARE(trend->item(trend->rowCount() - 1, 1)->text(), whole->count(VerdictKind::Match)
                                                                ? QStringLiteral("whole recording: match")
                                                                : QStringLiteral("whole recording: not a match"));
    auto *chart = panel->findChild<QChartView *>();
    QVERIFY(chart);
    QCOMPARE(chart->chart()->title(), QStringLiteral("Score of the whole recording against the references"));
    panel->setWindow(128, 64);
    QVERIFY(hop->isEnabled());

    // The report and the CSV of the last comparison that succeeded.
    QVERIFY(compare(walk("04_04")));
    QSignalSpy exported(panel, &ComparisonPanel::exportFinished);
    const QString csv = m_dir.filePath(QStringLiteral("profile.csv"));
    panel->exportCsv(csv);
    QTRY_COMPARE_WITH_TIMEOUT(exported.count(), 1, kWaitMs);
    QVERIFY2(exported.at(0).at(0).toBool(), qPrintable(exported.at(0).at(1).toString()));
    const auto rows = csvRecords(csv);
    QCOMPARE(rows.size(), std::size_t(38));
    QCOMPARE(rows.front().at("channel"), QStringLiteral("acc_rf_x"));
    const QString pdf = m_dir.filePath(QStringLiteral("comparison.pdf"));
    panel->saveReport(pdf);
    QTRY_COMPARE_WITH_TIMEOUT(exported.count(), 2, kWaitMs);
    QVERIFY2(exported.at(1).at(0).toBool(), qPrintable(exported.at(1).at(1).toString()));
    QVERIFY(isWholePdf(pdf));
    if (!kReadsPdfBack)
        return;
    const PdfText printed = readPdf(pdf);
    QVERIFY2(printed.error.isEmpty(), qPrintable(printed.error));
    for (const auto &row : rows)
        QVERIFY2(hasRow(printed.text, {row.at("channel"), QStringLiteral("*"), QStringLiteral("*"),
                                       QString::number(row.at("deviations").toDouble(), 'f', 2)}),
                 qPrintable(row.at("channel")));
}

QTEST_MAIN(TestUiWorkflows)
#include "tst_ui_workflows.moc"
