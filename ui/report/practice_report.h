// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include <QDateTime>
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

struct PracticeReport
{
    QString library;   // as the user named it (a file or a server address without password)
    QString performer; // may be empty
    QString lesson;    // the lesson practised; may be empty
    QDateTime when;
    std::vector<PracticeAttemptLine> attempts;
};

// The practice session on A4 pages: the summary, each attempt's score against
// its target's threshold, the channels most often off, a table per sign and one
// per attempt.
void paintPracticeReport(QPagedPaintDevice &device, const PracticeReport &report);

} // namespace motiondex::report
