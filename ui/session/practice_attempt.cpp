// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "practice_attempt.h"

#include "session_records.h"

#include "query_export.h"

#include <QDateTime>
#include <QJsonObject>

#include <algorithm>

namespace motiondex {

namespace {

constexpr std::size_t kChannelsReported = 3; // the CSV's channel_1…3 and the report's "most different"

QString number(double value)
{
    return QString::number(value, 'f', 4);
}

} // namespace

QString PracticeAttempt::outcome() const
{
    return grade ? QString::fromLatin1(practiceOutcomeName(grade->outcome)) : QStringLiteral("error");
}

QMap<QString, int> outcomeCounts(const std::vector<PracticeAttempt> &attempts)
{
    QMap<QString, int> counts{{QStringLiteral("error"), 0}};
    for (int k = 0; k < kPracticeOutcomes; ++k)
        counts[QString::fromLatin1(practiceOutcomeName(PracticeOutcome(k)))] = 0;
    for (const PracticeAttempt &a : attempts)
        ++counts[a.outcome()];
    return counts;
}

PracticeAttempt gradePracticeAttempt(const MotionIndex &index, const Take &attempt, const QString &file,
                                     const QString &target, const std::vector<Eigen::MatrixXd> &references,
                                     const LibraryLayout &layout)
{
    PracticeAttempt a;
    a.file = file;
    a.target = target;
    try {
        if (attempt.frames.cols() != index.attributes())
            throw std::invalid_argument("the take has " + std::to_string(attempt.frames.cols())
                                        + " channels; the library's takes have " + layout.describe().toStdString());
        PracticeGrade grade = motiondex::gradeAttempt(index, attempt.frames, target.toStdString());
        a.reason = QString::fromStdString(grade.targeted.reason);
        if (!references.empty())
            a.channels = channelDifferences(attempt.frames, references, index.normalisation());
        for (const ChannelDifference &c : a.channels)
            a.channelNames << layout.name(c.channel);
        a.grade = std::move(grade);
    } catch (const std::invalid_argument &error) {
        a.channels.clear();
        a.channelNames.clear();
        a.reason = file + QStringLiteral(": ") + QString::fromStdString(error.what());
    }
    return a;
}

QByteArray practiceCsv(const std::vector<PracticeAttempt> &attempts)
{
    QString text = QStringLiteral(
        "file,target,verdict,matched_label,nearest_label,score,threshold,target_verdict,"
        "false_accept_rate");
    for (std::size_t i = 1; i <= kChannelsReported; ++i)
        text += QStringLiteral(",channel_%1,deviations_%1").arg(i);
    text += QStringLiteral(",reason\n");
    for (const PracticeAttempt &a : attempts) {
        QStringList fields{csvField(a.file), csvField(a.target), a.outcome()};
        if (a.grade) {
            const PracticeGrade &g = *a.grade;
            fields << csvField(QString::fromStdString(g.matchedLabel))
                   << csvField(g.nearest.empty() ? QString() : QString::fromStdString(g.nearest.front().label))
                   << number(g.targeted.score) << number(g.targeted.matchThreshold) << verdictKindName(g.targeted.kind)
                   << number(g.targeted.falseAcceptRate);
        } else {
            fields << QString() << QString() << QString() << QString() << QString() << QString();
        }
        for (std::size_t i = 0; i < kChannelsReported; ++i) {
            if (i < a.channels.size())
                fields << csvField(a.channelNames.value(int(i))) << number(a.channels[i].deviations);
            else
                fields << QString() << QString();
        }
        fields << csvField(a.reason);
        text += fields.join(QLatin1Char(',')) + QLatin1Char('\n');
    }
    return text.toUtf8();
}

QJsonArray practiceJson(const std::vector<PracticeAttempt> &attempts)
{
    QJsonArray array;
    for (const PracticeAttempt &a : attempts) {
        QJsonObject o{{"file", a.file}, {"target", a.target}, {"reason", a.reason}, {"verdict", a.outcome()}};
        if (a.grade) {
            const PracticeGrade &g = *a.grade;
            o["matched_label"] = QString::fromStdString(g.matchedLabel);
            o["target_verdict"] = verdictKindName(g.targeted.kind);
            o["score"] = g.targeted.score;
            o["threshold"] = g.targeted.matchThreshold;
            o["false_accept_rate"] = g.targeted.falseAcceptRate;
            o["best_verdict"] = QJsonObject{{"kind", verdictKindName(g.best.kind)},
                                            {"label", QString::fromStdString(g.best.label)},
                                            {"score", g.best.score},
                                            {"match_threshold", g.best.matchThreshold}};
            QJsonArray nearest;
            for (const Match &m : g.nearest)
                nearest.append(QJsonObject{{"id", qint64(m.id)},
                                           {"label", QString::fromStdString(m.label)},
                                           {"psi", m.psi},
                                           {"dtw", m.dtw ? QJsonValue(*m.dtw) : QJsonValue()}});
            o["nearest"] = nearest;
        }
        QJsonArray channels;
        for (std::size_t i = 0; i < a.channels.size(); ++i)
            channels.append(QJsonObject{{"channel", a.channelNames.value(int(i))},
                                        {"difference", a.channels[i].difference},
                                        {"spread", a.channels[i].spread},
                                        {"deviations", a.channels[i].deviations}});
        o["channels"] = channels;
        array.append(o);
    }
    return array;
}

report::PracticeReport practiceReport(const std::vector<PracticeAttempt> &attempts, const QString &library,
                                      const QString &performer, const QString &lesson,
                                      const std::vector<report::PracticeSessionSummary> &earlier)
{
    report::PracticeReport r{library, performer, lesson, QDateTime::currentDateTime(), {}, earlier};
    for (const PracticeAttempt &a : attempts) {
        report::PracticeAttemptLine line;
        line.file = a.file;
        line.target = a.target;
        line.reason = a.reason;
        line.verdict = a.outcome();
        if (a.grade) {
            line.matchedLabel = QString::fromStdString(a.grade->matchedLabel);
            line.score = a.grade->targeted.score;
            line.threshold = a.grade->targeted.matchThreshold;
        }
        for (std::size_t i = 0; i < std::min(kChannelsReported, a.channels.size()); ++i) {
            line.channels << a.channelNames.value(int(i));
            line.deviations.push_back(a.channels[i].deviations);
        }
        r.attempts.push_back(std::move(line));
    }
    return r;
}

} // namespace motiondex
