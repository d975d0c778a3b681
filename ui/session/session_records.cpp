// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "session_records.h"

#include <QJsonArray>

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

QJsonObject practiceSessionRecord(const std::vector<PracticeAttempt> &attempts, const QString &performer,
                                  const QDateTime &started, const QDateTime &updated)
{
    QJsonObject counts{{"match", 0}, {"wrong", 0}, {"no-match", 0}, {"error", 0}};
    for (const PracticeAttempt &a : attempts)
        counts[a.outcome()] = counts.value(a.outcome()).toInt() + 1;
    return QJsonObject{{"started", stamp(started)}, {"updated", stamp(updated)},
                       {"performer", performer},    {"attempts", int(attempts.size())},
                       {"outcomes", counts},        {"graded", practiceJson(attempts)}};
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
