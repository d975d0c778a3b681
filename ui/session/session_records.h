// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include "comparison.h"
#include "practice_attempt.h"

#include <QDateTime>
#include <QJsonObject>
#include <QMap>
#include <QMetaType>
#include <QString>
#include <QStringList>

#include <optional>
#include <utility>
#include <vector>

namespace motiondex {

// What a library keeps of its users' work beside its takes, as records in its
// meta table (so in either back-end, each written in one transaction): every
// practice session, so a teacher finds a student's earlier sessions, and
// every comparison, so a therapist sees a patient's trend. Keys sort by time
// within their kind: "practice_session/<started>",
// "comparison/<reference label>/<when>" (times in UTC, ISO 8601 with ms).
inline constexpr char kPracticeSessionPrefix[] = "practice_session/";
// Beside each practice session since 2026-12-25, its counts alone under
// "practice_summary/<started>": a performer's history reads those, not the whole
// sessions (about 3.5 KB per attempt).
inline constexpr char kPracticeSummaryPrefix[] = "practice_summary/";
inline constexpr char kComparisonPrefix[] = "comparison/";
// A lesson: the signs a teacher practises together, named ("lesson/<name>" ->
// {"labels": [...]}). A tag on signs rather than on takes: a sign's every
// take, present and future, is in the lessons its label is in.
inline constexpr char kLessonPrefix[] = "lesson/";

QString practiceSessionKey(const QDateTime &started);
QString comparisonKeyPrefix(const QString &referenceLabel);
QString comparisonKey(const QString &referenceLabel, const QDateTime &when);

// A practice session: when it started and was last graded, who performed (and
// the lesson, when one was practised), the counts, and every attempt as
// practiceJson gives it.
QJsonObject practiceSessionRecord(const std::vector<PracticeAttempt> &attempts, const QString &performer,
                                  const QDateTime &started, const QDateTime &updated, const QString &lesson = {});
// What a practice session keeps, written together in one transaction: the
// session record under practiceSessionKey and its summary (the record without
// the attempts) under the summary prefix.
std::vector<std::pair<QString, QJsonObject>> practiceSessionRecords(const std::vector<PracticeAttempt> &attempts,
                                                                    const QString &performer, const QDateTime &started,
                                                                    const QDateTime &updated,
                                                                    const QString &lesson = {});
// Of `sessionKeys`, the sessions kept before summaries were written (none of
// `summaryKeys` for them): a performer's history reads those whole.
QStringList practiceSessionsWithoutSummary(const QStringList &sessionKeys, const QStringList &summaryKeys);

// A kept practice session at a glance; the printed report shows them as they are.
using report::PracticeSessionSummary;
// Nothing when the record is not a practice session (or its summary) this version can read.
std::optional<PracticeSessionSummary> practiceSessionFromRecord(const QString &key, const QJsonObject &record);
// The kept sessions of `performer` (the same name, ignoring case and the
// spaces around it), oldest first, leaving out the one that started at
// `except` (the session under way). None for an empty name.
std::vector<PracticeSessionSummary> practiceHistoryOf(const std::vector<std::pair<QString, QJsonObject>> &records,
                                                      const QString &performer, const QDateTime &except = {});

// A performer's earlier sessions as the library answered (or why it could not).
struct PracticeHistory
{
    QString performer;
    std::vector<PracticeSessionSummary> sessions;
    QString error; // empty when the records were read
};

struct Lesson
{
    QString name;
    QStringList labels; // sorted, each once, never empty

    bool operator==(const Lesson &) const = default;
};

QString lessonKey(const QString &name);
// Why `name` cannot name a lesson (empty, longer than 100 characters, a
// control character), or an empty string when it can.
QString lessonNameProblem(const QString &name);
QJsonObject lessonRecord(const QStringList &labels);
// Nothing when the record is not a lesson this version can read.
std::optional<Lesson> lessonFromRecord(const QString &key, const QJsonObject &record);
// The order a reader looks for a sign or a lesson in ("alive" before "God"):
// case-insensitive, then exact, so it is one order whatever the input's.
bool readerOrderLess(const QString &a, const QString &b);
// `labels` sorted in reader order, each once, the empty ones left out.
QStringList lessonLabels(QStringList labels);

QJsonObject comparisonRecord(const ComparisonSummary &summary, const QString &referenceLabel);
// Nothing when the record is not a comparison with `referenceLabel` (a longer
// label sharing the key prefix, or a record this version cannot read).
std::optional<ComparisonSummary> comparisonFromRecord(const QJsonObject &record, const QString &referenceLabel);

} // namespace motiondex

Q_DECLARE_METATYPE(motiondex::PracticeHistory)
