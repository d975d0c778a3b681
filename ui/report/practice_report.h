// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include <QDateTime>
#include <QMap>
#include <QString>
#include <QStringList>

#include <limits>
#include <vector>

class QPagedPaintDevice;

namespace motiondex::report {

// One graded attempt as the teacher's report shows it (core/practice.h grades it).
struct PracticeAttemptLine
{
    QString file;
    QString target;
    QString verdict;                                         // "match", "wrong", "uncertain", "no-match", or "error"
    QString matchedLabel;                                    // wrong: the sign it was taken for
    double score = std::numeric_limits<double>::quiet_NaN(); // against the target's references
    double threshold = std::numeric_limits<double>::quiet_NaN();
    QStringList channels;           // the channels that differed most, most different first
    std::vector<double> deviations; // theirs, in the references' usual spreads
    QString reason;                 // why it could not be graded
};

// A kept practice session at a glance, for a performer's earlier sessions: when
// it started, its performer, lesson and the count of each outcome ("match",
// "wrong", "uncertain", "no-match", "error", as PracticeAttemptLine names them; a
// session kept before "uncertain" was an outcome of its own counts it in
// "no-match"). The library's records are read into it (ui/session/session_records.h).
struct PracticeSessionSummary
{
    QDateTime started;
    QString performer;
    QString lesson;
    int attempts = 0;
    QMap<QString, int> outcomes;
};

struct PracticeReport
{
    QString library;   // as the user named it (a file or a server address without password)
    QString performer; // may be empty
    QString lesson;    // the lesson practised; may be empty
    QDateTime when;
    std::vector<PracticeAttemptLine> attempts;
    std::vector<PracticeSessionSummary> earlier; // the performer's kept sessions before this one, oldest first
};

// The practice session on A4 pages: the summary, the performer's earlier
// sessions beside this one (when there are any), each attempt's score against
// its target's threshold, the channels most often off, a table per sign and one
// per attempt.
void paintPracticeReport(QPagedPaintDevice &device, const PracticeReport &report);

} // namespace motiondex::report
