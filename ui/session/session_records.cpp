// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "session_records.h"

#include <QJsonArray>
#include <QObject>
#include <QSet>

#include <algorithm>
#include <cstring>

namespace motiondex {

namespace {

QString stamp(const QDateTime &time)
{
    return time.toUTC().toString(Qt::ISODateWithMs);
}

} // namespace

QString practiceSessionKey(const QDateTime &started)
{
    return QLatin1String(kPracticeSessionPrefix) + stamp(started);
}

QString comparisonKeyPrefix(const QString &referenceLabel)
{
    return QLatin1String(kComparisonPrefix) + referenceLabel + QLatin1Char('/');
}

QString comparisonKey(const QString &referenceLabel, const QDateTime &when)
{
    return comparisonKeyPrefix(referenceLabel) + stamp(when);
}

QString lessonKey(const QString &name)
{
    return QLatin1String(kLessonPrefix) + name;
}

QString lessonNameProblem(const QString &name)
{
    if (name.trimmed().isEmpty())
        return QObject::tr("a lesson needs a name");
    if (name != name.trimmed())
        return QObject::tr("the lesson name \"%1\" begins or ends with a space").arg(name);
    constexpr int kLongestName = 100;
    if (name.size() > kLongestName)
        return QObject::tr("the lesson name is %1 characters long, at most %2 are allowed")
            .arg(name.size())
            .arg(kLongestName);
    for (const QChar c : name)
        if (c.category() == QChar::Other_Control)
            return QObject::tr("the lesson name holds a control character (a tab, a line break)");
    return {};
}

bool readerOrderLess(const QString &a, const QString &b)
{
    const int c = a.compare(b, Qt::CaseInsensitive);
    return c != 0 ? c < 0 : a < b;
}

QStringList lessonLabels(QStringList labels)
{
    labels.removeAll(QString());
    std::sort(labels.begin(), labels.end(), readerOrderLess);
    labels.removeDuplicates();
    return labels;
}

QJsonObject lessonRecord(const QStringList &labels)
{
    return QJsonObject{{"labels", QJsonArray::fromStringList(lessonLabels(labels))}};
}

std::optional<Lesson> lessonFromRecord(const QString &key, const QJsonObject &record)
{
    if (!key.startsWith(QLatin1String(kLessonPrefix)) || !record.value("labels").isArray())
        return std::nullopt;
    Lesson lesson{key.mid(int(qstrlen(kLessonPrefix))), {}};
    for (const QJsonValue &label : record.value("labels").toArray())
        lesson.labels << label.toString();
    lesson.labels = lessonLabels(lesson.labels);
    if (lesson.labels.isEmpty() || !lessonNameProblem(lesson.name).isEmpty())
        return std::nullopt;
    return lesson;
}

QJsonObject practiceSessionRecord(const std::vector<PracticeAttempt> &attempts, const QString &performer,
                                  const QDateTime &started, const QDateTime &updated, const QString &lesson)
{
    QJsonObject counts;
    const QMap<QString, int> outcomes = outcomeCounts(attempts);
    for (auto it = outcomes.begin(); it != outcomes.end(); ++it)
        counts[it.key()] = it.value();
    QJsonObject record{{"started", stamp(started)}, {"updated", stamp(updated)},
                       {"performer", performer},    {"attempts", int(attempts.size())},
                       {"outcomes", counts},        {"graded", practiceJson(attempts)}};
    if (!lesson.isEmpty())
        record["lesson"] = lesson;
    return record;
}

std::vector<std::pair<QString, QJsonObject>> practiceSessionRecords(const std::vector<PracticeAttempt> &attempts,
                                                                    const QString &performer, const QDateTime &started,
                                                                    const QDateTime &updated, const QString &lesson)
{
    QJsonObject record = practiceSessionRecord(attempts, performer, started, updated, lesson);
    QJsonObject summary = record;
    summary.remove(QStringLiteral("graded"));
    return {{practiceSessionKey(started), std::move(record)},
            {QLatin1String(kPracticeSummaryPrefix) + stamp(started), std::move(summary)}};
}

QStringList practiceSessionsWithoutSummary(const QStringList &sessionKeys, const QStringList &summaryKeys)
{
    QSet<QString> summarised;
    for (const QString &key : summaryKeys)
        summarised.insert(key.mid(qsizetype(std::strlen(kPracticeSummaryPrefix))));
    QStringList missing;
    for (const QString &key : sessionKeys)
        if (!summarised.contains(key.mid(qsizetype(std::strlen(kPracticeSessionPrefix)))))
            missing << key;
    return missing;
}

std::optional<PracticeSessionSummary> practiceSessionFromRecord(const QString &key, const QJsonObject &record)
{
    if (!(key.startsWith(QLatin1String(kPracticeSessionPrefix))
          || key.startsWith(QLatin1String(kPracticeSummaryPrefix)))
        || !record.value("outcomes").isObject())
        return std::nullopt;
    PracticeSessionSummary s;
    s.started = QDateTime::fromString(record.value("started").toString(), Qt::ISODateWithMs);
    if (!s.started.isValid())
        return std::nullopt;
    s.performer = record.value("performer").toString();
    s.lesson = record.value("lesson").toString();
    s.attempts = record.value("attempts").toInt();
    const QJsonObject outcomes = record.value("outcomes").toObject();
    for (auto it = outcomes.begin(); it != outcomes.end(); ++it)
        s.outcomes[it.key()] = it.value().toInt();
    return s;
}

std::vector<PracticeSessionSummary> practiceHistoryOf(const std::vector<std::pair<QString, QJsonObject>> &records,
                                                      const QString &performer, const QDateTime &except)
{
    std::vector<PracticeSessionSummary> history;
    const QString who = performer.trimmed();
    if (who.isEmpty())
        return history;
    for (const auto &[key, record] : records) {
        std::optional<PracticeSessionSummary> s = practiceSessionFromRecord(key, record);
        if (s && s->performer.trimmed().compare(who, Qt::CaseInsensitive) == 0
            && !(except.isValid() && s->started == except))
            history.push_back(std::move(*s));
    }
    std::stable_sort(history.begin(), history.end(),
                     [](const auto &a, const auto &b) { return a.started < b.started; });
    return history;
}

QJsonObject comparisonRecord(const ComparisonSummary &s, const QString &referenceLabel)
{
    return QJsonObject{{"when", stamp(s.when)},
                       {"take", s.take},
                       {"reference_label", referenceLabel},
                       {"window", s.window},
                       {"gait_cycles", s.gaitCycles},
                       {"windows", s.windows},
                       {"matched", s.matched},
                       {"median_score", s.medianScore},
                       {"median_deviations", s.medianDeviations},
                       {"channels_within_spread", s.channelsWithinSpread},
                       {"channels", s.channels}};
}

std::optional<ComparisonSummary> comparisonFromRecord(const QJsonObject &record, const QString &referenceLabel)
{
    if (record.value("reference_label").toString() != referenceLabel)
        return std::nullopt;
    ComparisonSummary s;
    s.when = QDateTime::fromString(record.value("when").toString(), Qt::ISODateWithMs);
    if (!s.when.isValid())
        return std::nullopt;
    s.take = record.value("take").toString();
    s.window = record.value("window").toInt();
    s.gaitCycles = record.value("gait_cycles").toBool();
    s.windows = record.value("windows").toInt();
    s.matched = record.value("matched").toInt();
    s.medianScore = record.value("median_score").toDouble();
    s.medianDeviations = record.value("median_deviations").toDouble();
    s.channelsWithinSpread = record.value("channels_within_spread").toInt();
    s.channels = record.value("channels").toInt();
    return s;
}

} // namespace motiondex
