// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "query_export.h"

#include <cmath>

#include <QJsonArray>
#include <QStringList>

namespace motiondex {

namespace {

QString number(double value)
{
    return QString::number(value, 'g', 10);
}

} // namespace

QString csvField(const QString &text)
{
    if (!text.contains(QLatin1Char(',')) && !text.contains(QLatin1Char('"')) && !text.contains(QLatin1Char('\n')))
        return text;
    return QLatin1Char('"') + QString(text).replace(QLatin1String("\""), QLatin1String("\"\"")) + QLatin1Char('"');
}

QJsonObject queryResultJson(const QueryResult &result, const TakeSource &sourceOf)
{
    QJsonArray matches;
    for (const Match &m : result.matches)
        matches.append(QJsonObject{{"id", qint64(m.id)},
                                   {"label", QString::fromStdString(m.label)},
                                   {"source", sourceOf(m.id)},
                                   {"psi", m.psi},
                                   {"dtw", m.dtw ? QJsonValue(*m.dtw) : QJsonValue()}});
    QJsonArray trace;
    for (const auto &s : result.trace)
        trace.append(QJsonObject{{"level", s.level},
                                 {"value", s.value},
                                 {"entry", s.entry},
                                 {"lower", s.lower},
                                 {"upper", s.upper},
                                 {"entries", s.nodeEntries},
                                 {"reachable", qint64(s.reachable)}});
    const SearchStats &st = result.search;
    const Verdict &v = result.verdict;
    return QJsonObject{
        {"matches", matches},
        {"dtw_reordered", qint64(result.dtwReordered)},
        {"psi_top_label", QString::fromStdString(result.psiTopLabel)},
        {"candidates", qint64(result.candidateCount)},
        {"trace", trace},
        {"search", QJsonObject{{"mode", searchModeName(st.mode)},
                               {"library_takes", qint64(st.libraryTakes)},
                               {"bounds_computed", qint64(st.considered)},
                               {"bounds_refined", qint64(st.refined)},
                               {"bounded", qint64(st.bounded)},
                               {"psi_evaluated", qint64(st.psiEvaluated)},
                               {"stopped_by_bound", st.stoppedByBound},
                               {"stop_bound", st.stopBound},
                               {"kth_best", st.kthBest}}},
        {"verdict", QJsonObject{{"kind", verdictKindName(v.kind)},
                                {"label", QString::fromStdString(v.label)},
                                {"target", QString::fromStdString(v.target)},
                                {"score", v.score},
                                {"psi", v.psi},
                                {"dtw_ratio", std::isfinite(v.dtwRatio) ? QJsonValue(v.dtwRatio) : QJsonValue()},
                                {"match_threshold", v.matchThreshold},
                                {"uncertain_threshold", v.uncertainThreshold},
                                {"false_accept_rate", v.falseAcceptRate},
                                {"reason", QString::fromStdString(v.reason)}}}};
}

QByteArray matchesCsv(const QueryResult &result, const TakeSource &sourceOf)
{
    const Verdict &v = result.verdict;
    const QString verdict = QStringList{verdictKindName(v.kind), csvField(QString::fromStdString(v.label)),
                                        number(v.score), number(v.matchThreshold), number(v.falseAcceptRate)}
                                .join(QLatin1Char(','));
    QString text = QStringLiteral(
        "rank,id,label,source,psi,dtw,verdict,verdict_label,score,match_threshold,"
        "false_accept_rate\n");
    int rank = 1;
    for (const Match &m : result.matches)
        text += QStringList{QString::number(rank++),
                            QString::number(m.id),
                            csvField(QString::fromStdString(m.label)),
                            csvField(sourceOf(m.id)),
                            number(m.psi),
                            m.dtw ? number(*m.dtw) : QString(),
                            verdict}
                    .join(QLatin1Char(','))
                + QLatin1Char('\n');
    return text.toUtf8();
}

QByteArray traceCsv(const QueryResult &result)
{
    QString text = QStringLiteral("level,value,entry,lower,upper,entries,reachable\n");
    for (const auto &s : result.trace)
        text += QStringList{QString::number(s.level),
                            number(s.value),
                            QString::number(s.entry),
                            number(s.lower),
                            number(s.upper),
                            QString::number(s.nodeEntries),
                            QString::number(qint64(s.reachable))}
                    .join(QLatin1Char(','))
                + QLatin1Char('\n');
    return text.toUtf8();
}

} // namespace motiondex
