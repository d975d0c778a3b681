// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include "library_types.h"
#include "practice.h"
#include "practice_report.h"

#include <QByteArray>
#include <QJsonArray>
#include <QMap>
#include <QMetaType>
#include <QString>

#include <optional>
#include <vector>

namespace motiondex {

// One graded attempt of a practice session: what `motiondex-cli practice`
// writes as a CSV row and the window's practice panel shows. Graded on the
// library's worker thread (LibrarySession::gradeAttempt), so the GUI and the
// CLI grade through the same code.
struct PracticeAttempt
{
    QString file;                            // the attempt's file, or what the recording was called
    QString target;                          // the sign asked for
    std::optional<PracticeGrade> grade;      // none when it could not be graded
    std::vector<ChannelDifference> channels; // against the target's references, most different first
    QStringList channelNames;                // the channels' names, in the order of `channels`
    QString reason; // the verdict's reason, or why the attempt could not be graded (naming the file)

    // "match", "wrong", "uncertain", "no-match", or "error" when not graded.
    QString outcome() const;
};

// How many of `attempts` had each outcome; every outcome is present, 0 when none had it.
QMap<QString, int> outcomeCounts(const std::vector<PracticeAttempt> &attempts);

// Grades `attempt` against `target` with the index's calibrated verdict
// (core/practice.h) and compares it channel by channel with the target's
// `references` (their frames). Never throws: an attempt that cannot be graded
// (another channel count, no motion) comes back with its reason.
PracticeAttempt gradePracticeAttempt(const MotionIndex &index, const Take &attempt, const QString &file,
                                     const QString &target, const std::vector<Eigen::MatrixXd> &references,
                                     const LibraryLayout &layout);

// The session as one CSV row per attempt (file, target, verdict, matched_label,
// nearest_label, score, threshold, target_verdict, false_accept_rate, the three
// most different channels with their deviations, reason), as JSON, and as the
// printed report's lines (`lesson`: the lesson practised, empty for none).
QByteArray practiceCsv(const std::vector<PracticeAttempt> &attempts);
QJsonArray practiceJson(const std::vector<PracticeAttempt> &attempts);
// `earlier`: the performer's kept sessions before this one (session_records.h), oldest first.
report::PracticeReport practiceReport(const std::vector<PracticeAttempt> &attempts, const QString &library,
                                      const QString &performer, const QString &lesson = {},
                                      const std::vector<report::PracticeSessionSummary> &earlier = {});

} // namespace motiondex

Q_DECLARE_METATYPE(motiondex::PracticeAttempt)
