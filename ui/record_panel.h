// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include "take.h"

#include <QWidget>

class QAction;
class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QSpinBox;
class QTableView;
class QTimer;

namespace motiondex {

class CaptureController;
class LibrarySession;
class LivePlot;
struct QueryOptions;
struct QueryOutcome;

// The Record & match tab: the source (from the capture controller), the live
// plot, live matching against the current session with its verdict, and the
// review of the last recording (trim, label, enroll).
class RecordPanel : public QWidget
{
    Q_OBJECT

public:
    // `startAction` and `recordAction` carry the shortcuts (F5, Ctrl+R) window-wide.
    RecordPanel(CaptureController *capture, QAction *startAction, QAction *recordAction, QWidget *parent = nullptr);

    void setSession(LibrarySession *session);
    QString selectedSourceKey() const;
    QueryOptions queryOptions() const;
    // Matches a take once (a library take, the review), as live matching does.
    void matchTake(const Take &query, const QString &what);
    // The query the match list answers, as a take (a live window or the trimmed
    // review has no file: the player draws its frames); empty before the first.
    const Take &shownQuery() const { return m_shownQuery; }
    void enrollReview();
    bool hasReview() const { return m_hasReview; }
    LivePlot *reviewPlot() const { return m_reviewPlot; }

signals:
    // The trimmed, labelled recording, for the window to enroll (undoably).
    void enrollRequested(const motiondex::Take &take);
    // "View with the query in 3-D" on a match: the query and that library take, side by side.
    void viewWithQueryRequested(const motiondex::Take &query, qint64 matchId);

private:
    void rebuildSources();
    void onQueryFinished(const QueryOutcome &outcome);
    void onRecordingFinished(const Take &take);
    void updateLabels();
    void updateReviewTrim();
    void showStatus(const QString &text);
    void sendQuery(Take query, const QString &what, qint64 newestSampleNs);
    void viewSelectedMatch();

    CaptureController *m_capture = nullptr;
    LibrarySession *m_session = nullptr;
    QComboBox *m_sourceCombo = nullptr;
    QLabel *m_sourceStatus = nullptr;
    LivePlot *m_livePlot = nullptr;
    QSpinBox *m_windowFrames = nullptr;
    bool m_windowFromLibrary = true;
    QSpinBox *m_topK = nullptr;
    QComboBox *m_mode = nullptr;
    QComboBox *m_target = nullptr;
    QTableView *m_matchView = nullptr;
    QLabel *m_verdict = nullptr;
    QLabel *m_matchStatus = nullptr;
    QTimer *m_statusThrottle = nullptr;
    QString m_pendingStatus;

    LivePlot *m_reviewPlot = nullptr;
    QSpinBox *m_trimStart = nullptr;
    QSpinBox *m_trimEnd = nullptr;
    QLineEdit *m_labelEdit = nullptr;
    QLineEdit *m_performerEdit = nullptr;
    QAction *m_enrollAction = nullptr;
    QLabel *m_reviewStatus = nullptr;
    Take m_review;
    bool m_hasReview = false;
    Take m_sentQuery;  // the newest query sent
    Take m_shownQuery; // the query of the matches shown
    QPushButton *m_viewMatch = nullptr;
};

// "match "hello"": the verdict in words, with its score and threshold (rich text).
QString describeVerdict(const struct Verdict &verdict);

} // namespace motiondex
