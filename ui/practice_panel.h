// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include "motion_segmenter.h"
#include "practice_attempt.h"
#include "session_records.h"
#include "take.h"

#include <QDateTime>
#include <QWidget>

#include <set>
#include <vector>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QGroupBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QTableWidget;

namespace motiondex {

class BackgroundWriter;
class LabelCombo;
class LibrarySession;
struct LoadOptions;

// The Practice tab, the teacher's practice session: a target sign chosen from
// the library (or at random), the student's attempt (a recording just made,
// or an attempt file) graded against it on the session's worker thread —
// correct / wrong sign (with the sign it looked like) / not recognised, the
// score against the target's threshold, the nearest references and the
// channels that differed most — and the session's attempts, exported as CSV
// or as the printed report (ui/report), both written off the GUI thread.
class PracticePanel : public QWidget
{
    Q_OBJECT

public:
    explicit PracticePanel(QWidget *parent = nullptr);

    void setSession(LibrarySession *session);

    QString target() const;
    // Selects `label` when the library has it; false otherwise.
    bool setTarget(const QString &label);
    // The session's attempts, oldest first.
    const std::vector<PracticeAttempt> &attempts() const { return m_attempts; }
    // Whether a recording just made is graded (the teacher's glove flow).
    bool gradesRecordings() const;
    // Whether attempts are cut from the live source by motion while the tab is shown.
    bool cutsByMotion() const;
    // The live source's motion, while attempts are cut by it.
    void showMotion(bool moving);
    // How attempts are cut by motion: the segmenter's defaults with the tab's
    // onset speed (the offset at half of it) and the pause that ends an attempt.
    SegmenterOptions segmenterOptions() const;
    // The tab's two cut settings (remembered between runs by the window); out-of-range values are clamped.
    void setCutSettings(double onsetSpeed, double pauseSeconds);

    // Each file graded against the current target, in order.
    void gradeFiles(const QStringList &files, const LoadOptions &options);
    // A take in memory (a recording), called `name`.
    void gradeTake(const Take &take, const QString &name);

public slots:
    void chooseRandomTarget();
    void clearAttempts();
    // Written on a pool thread; `exportFinished` says how it went.
    void exportCsv(const QString &file);
    void saveReport(const QString &file);

signals:
    // An attempt's answer arrived (and is in attempts()).
    void attemptGraded(const motiondex::PracticeAttempt &attempt);
    void exportFinished(bool ok, const QString &message);
    void cutByMotionToggled(bool on);
    void cutSettingsChanged();

private:
    // The saved lesson the lesson field names (empty for none, or a label prefix).
    QString lessonName() const;
    // The targets as the lesson field says: a saved lesson's signs, or the labels with its text as prefix.
    void applyLesson();
    void listLessons();
    void onGraded(quint64 request, const PracticeAttempt &attempt);
    // The verdict, details, nearest references and channels of one attempt; `row`
    // is its row in the session's table, -1 for the attempt just graded.
    void showAttempt(const PracticeAttempt &attempt, int row = -1);
    void appendRow(const PracticeAttempt &attempt);
    void updateSummary();
    void keepSession();
    // The performer's earlier sessions kept in the library (not this one), asked
    // of the library's worker; shown under the session's table and printed in the report.
    void readHistory();
    void showHistory(const PracticeHistory &history);
    void writeInBackground(const QString &file, std::function<QString()> write);

    LibrarySession *m_session = nullptr;
    std::set<quint64> m_pending; // requests of this panel, answered in order
    std::vector<PracticeAttempt> m_attempts;
    QDateTime m_started;          // of the session kept in the library (UTC); invalid before its first attempt
    quint64 m_keepRequest = 0;    // the latest save of it
    quint64 m_historyRequest = 0; // the latest readHistory()
    std::vector<PracticeSessionSummary> m_earlier; // its answer: the performer's earlier sessions
    LabelCombo *m_target = nullptr;
    QPushButton *m_random = nullptr;
    QComboBox *m_lesson = nullptr; // a saved lesson's name, or a label prefix
    QLineEdit *m_performer = nullptr;
    QCheckBox *m_gradeRecordings = nullptr;
    QCheckBox *m_cutByMotion = nullptr;
    QLabel *m_motion = nullptr;
    QDoubleSpinBox *m_onsetSpeed = nullptr;
    QDoubleSpinBox *m_pauseSeconds = nullptr;
    QPushButton *m_gradeFile = nullptr;
    QGroupBox *m_shownBox = nullptr; // "Last attempt", or the attempt chosen in the table
    QLabel *m_verdict = nullptr;
    QLabel *m_details = nullptr;
    QLabel *m_nearest = nullptr;
    QTableWidget *m_channels = nullptr;
    QTableWidget *m_table = nullptr;
    QLabel *m_summary = nullptr;
    QLabel *m_kept = nullptr;
    QLabel *m_history = nullptr;
    QPushButton *m_exportCsv = nullptr;
    QPushButton *m_saveReport = nullptr;
    QPushButton *m_clear = nullptr;
    BackgroundWriter *m_writer = nullptr; // exports: a file is never written on the GUI thread
};

} // namespace motiondex
