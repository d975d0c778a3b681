// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "practice_report.h"

#include "report_painter.h"

#include <QFileInfo>
#include <QMap>

#include <algorithm>
#include <cmath>
#include <map>

namespace motiondex::report {

namespace {

QColor verdictColor(const QString &verdict)
{
    if (verdict == QLatin1String("match"))
        return QColor(0x2e, 0x8b, 0x3e);
    if (verdict == QLatin1String("wrong"))
        return QColor(0xc0, 0x39, 0x2b);
    if (verdict == QLatin1String("uncertain"))
        return QColor(0xa1, 0x62, 0x07);
    if (verdict == QLatin1String("no-match"))
        return QColor(0x8a, 0x8a, 0x8a);
    return QColor(0x6a, 0x5a, 0xcd); // not graded
}

QString verdictText(const QString &verdict)
{
    if (verdict == QLatin1String("match"))
        return QStringLiteral("correct");
    if (verdict == QLatin1String("wrong"))
        return QStringLiteral("wrong sign");
    if (verdict == QLatin1String("uncertain"))
        return QStringLiteral("close, not sure");
    if (verdict == QLatin1String("no-match"))
        return QStringLiteral("not recognised");
    return QStringLiteral("not graded");
}

QString share(int part, int whole)
{
    return whole > 0 ? QStringLiteral("%1 (%2%)").arg(part).arg(100.0 * part / whole, 0, 'f', 1)
                     : QString::number(part);
}

QString number(double value)
{
    return std::isfinite(value) ? QString::number(value, 'f', 3) : QString();
}

struct SignTally
{
    int attempts = 0;
    QMap<QString, int> verdicts;
    QMap<QString, int> lookedLike;
};

// The performer's sessions so far, this one last: a table of their counts and
// the share correct per session (what a teacher hands over as progress).
void paintEarlierSessions(ReportPainter &page, const PracticeReport &report, const QMap<QString, int> &now)
{
    page.heading(QStringLiteral("Sessions of %1 so far").arg(report.performer));
    std::vector<PracticeSessionSummary> sessions = report.earlier;
    sessions.push_back({report.when, report.performer, report.lesson, int(report.attempts.size()), now});
    std::vector<QStringList> rows;
    PlotSeries correct{QStringLiteral("correct"), verdictColor(QStringLiteral("match")), {}, PlotSeries::Line};
    for (std::size_t i = 0; i < sessions.size(); ++i) {
        const PracticeSessionSummary &s = sessions[i];
        const bool current = i + 1 == sessions.size();
        const int n = s.attempts;
        rows.push_back({current ? QStringLiteral("this session")
                                : s.started.toLocalTime().toString(QStringLiteral("yyyy-MM-dd HH:mm")),
                        s.lesson.isEmpty() ? QStringLiteral("—") : s.lesson, QString::number(n),
                        share(s.outcomes.value(QStringLiteral("match")), n),
                        QString::number(s.outcomes.value(QStringLiteral("wrong"))),
                        QString::number(s.outcomes.value(QStringLiteral("uncertain"))),
                        QString::number(s.outcomes.value(QStringLiteral("no-match")))});
        if (n > 0)
            correct.points.emplace_back(double(i + 1), 100.0 * s.outcomes.value(QStringLiteral("match")) / n);
    }
    page.table({QStringLiteral("Session"), QStringLiteral("Lesson"), QStringLiteral("Attempts"),
                QStringLiteral("Correct"), QStringLiteral("Wrong"), QStringLiteral("Close"),
                QStringLiteral("Not recognised")},
               rows, {});
    if (correct.points.size() >= 2)
        page.lineChart({QStringLiteral("Share of the attempts correct, per session (this one last)"),
                        QStringLiteral("session"),
                        QStringLiteral("% correct"),
                        {std::move(correct)},
                        true,
                        std::pair(0.0, 100.0)});
}

} // namespace

void paintPracticeReport(QPagedPaintDevice &device, const PracticeReport &report)
{
    const QString when = report.when.toString(QStringLiteral("yyyy-MM-dd HH:mm"));
    ReportPainter page(device, QStringLiteral("MotionDex practice report · %1 · %2").arg(report.library, when));
    if (!page.isActive())
        return;
    QStringList subtitle;
    if (!report.performer.isEmpty())
        subtitle << report.performer;
    if (!report.lesson.isEmpty())
        subtitle << QStringLiteral("lesson %1").arg(report.lesson);
    subtitle << when << QFileInfo(report.library).fileName();
    page.title(QStringLiteral("Practice session"), subtitle.join(QStringLiteral(" · ")));

    QMap<QString, int> verdicts;
    std::map<QString, SignTally> signs;
    for (const PracticeAttemptLine &a : report.attempts) {
        ++verdicts[a.verdict];
        SignTally &tally = signs[a.target];
        ++tally.attempts;
        ++tally.verdicts[a.verdict];
        if (a.verdict == QLatin1String("wrong"))
            ++tally.lookedLike[a.matchedLabel];
    }
    const int n = int(report.attempts.size());
    page.facts({{QStringLiteral("Attempts"), QStringLiteral("%1 at %2 sign(s)").arg(n).arg(signs.size())},
                {QStringLiteral("Correct"), share(verdicts.value(QStringLiteral("match")), n)},
                {QStringLiteral("Wrong sign"), share(verdicts.value(QStringLiteral("wrong")), n)},
                {QStringLiteral("Close, not sure"), share(verdicts.value(QStringLiteral("uncertain")), n)},
                {QStringLiteral("Not recognised"), share(verdicts.value(QStringLiteral("no-match")), n)},
                {QStringLiteral("Not graded"), share(verdicts.value(QStringLiteral("error")), n)}});
    page.paragraph(QStringLiteral(
        "Correct: the library's calibrated verdict accepts the attempt as the target sign (its score against the "
        "target's references reaches the threshold calibrated on the library). Wrong sign: it confidently matches "
        "another sign, named below. Close, not sure: neither, but the score against the target reaches the "
        "library's \"uncertain\" threshold. Not recognised: none of these. A channel's deviation is how far it lay "
        "from the target's references, in the references' own usual spread (1 = as far as a reference usually "
        "lies)."));

    if (!report.earlier.empty())
        paintEarlierSessions(page, report, verdicts);

    // Each attempt's score against its target's threshold (thresholds differ per sign: the margin is plotted).
    LineChart margins{QStringLiteral("Score minus the target's threshold, per attempt"),
                      QStringLiteral("attempt"),
                      QStringLiteral("score − threshold"),
                      {},
                      true};
    for (const char *verdict : {"match", "wrong", "uncertain", "no-match"}) {
        PlotSeries dots{verdictText(QString::fromLatin1(verdict)),
                        verdictColor(QString::fromLatin1(verdict)),
                        {},
                        PlotSeries::Dots};
        for (int i = 0; i < n; ++i) {
            const PracticeAttemptLine &a = report.attempts[std::size_t(i)];
            if (a.verdict == QLatin1String(verdict) && std::isfinite(a.score - a.threshold))
                dots.points.emplace_back(i + 1, a.score - a.threshold);
        }
        margins.series.push_back(std::move(dots));
    }
    margins.series.push_back(
        {QStringLiteral("threshold"), QColor(0xb0, 0x30, 0x30), {QPointF(0, 0.0)}, PlotSeries::Level});
    page.lineChart(margins);

    // What was off: how often each channel was among an attempt's most different
    // ones, over the attempts that were not correct (all of them when every one was).
    const bool allCorrect = verdicts.value(QStringLiteral("match")) == n;
    // Only the channels counted: a channel off only in correct attempts says nothing here.
    QMap<QString, int> offCounts;
    QStringList channelOrder;
    qsizetype reported = 0; // channels per attempt (none for an attempt that was not graded)
    for (const PracticeAttemptLine &a : report.attempts) {
        reported = std::max(reported, a.channels.size());
        if (!allCorrect && a.verdict == QLatin1String("match"))
            continue;
        for (const QString &channel : a.channels) {
            if (!channelOrder.contains(channel))
                channelOrder << channel;
            ++offCounts[channel];
        }
    }
    std::stable_sort(channelOrder.begin(), channelOrder.end(),
                     [&](const QString &a, const QString &b) { return offCounts.value(a) > offCounts.value(b); });
    if (!channelOrder.isEmpty()) {
        BarChart off{allCorrect ? QStringLiteral("Channels most often among the most different (all attempts)")
                                : QStringLiteral("Channels most often among the most different (attempts not correct)"),
                     QStringLiteral("attempts in which the channel was among the %1 most different").arg(reported),
                     {},
                     {},
                     {},
                     {},
                     true};
        for (const QString &channel : channelOrder) {
            off.labels << channel;
            off.values.push_back(offCounts.value(channel));
        }
        page.barChart(off);
    }

    page.heading(QStringLiteral("Per sign"));
    std::vector<QStringList> signRows;
    std::vector<QColor> signMarks;
    for (const auto &[sign, tally] : signs) {
        QString lookedLike;
        int most = 0;
        for (auto it = tally.lookedLike.begin(); it != tally.lookedLike.end(); ++it)
            if (it.value() > most) {
                most = it.value();
                lookedLike = it.key();
            }
        signRows.push_back({sign, QString::number(tally.attempts),
                            QString::number(tally.verdicts.value(QStringLiteral("match"))),
                            QString::number(tally.verdicts.value(QStringLiteral("wrong"))),
                            QString::number(tally.verdicts.value(QStringLiteral("uncertain"))),
                            QString::number(tally.verdicts.value(QStringLiteral("no-match"))), lookedLike});
        signMarks.push_back(tally.verdicts.value(QStringLiteral("match")) == tally.attempts
                                ? verdictColor(QStringLiteral("match"))
                                : verdictColor(QStringLiteral("no-match")));
    }
    // Short headers: the summary above says what each outcome means, and the
    // signs' names need the width.
    page.table({QStringLiteral("Sign"), QStringLiteral("Attempts"), QStringLiteral("Correct"), QStringLiteral("Wrong"),
                QStringLiteral("Close"), QStringLiteral("Not recognised"), QStringLiteral("Most often taken for")},
               signRows, signMarks);

    page.heading(QStringLiteral("Attempts"));
    std::vector<QStringList> rows;
    std::vector<QColor> marks;
    for (int i = 0; i < n; ++i) {
        const PracticeAttemptLine &a = report.attempts[std::size_t(i)];
        QStringList off;
        for (int c = 0; c < a.channels.size(); ++c)
            off << (std::size_t(c) < a.deviations.size()
                        ? QStringLiteral("%1 (%2)").arg(a.channels[c]).arg(a.deviations[std::size_t(c)], 0, 'f', 1)
                        : a.channels[c]);
        rows.push_back({QString::number(i + 1), QFileInfo(a.file).fileName(), a.target, verdictText(a.verdict),
                        a.verdict == QLatin1String("error")   ? a.reason
                        : a.verdict == QLatin1String("wrong") ? a.matchedLabel
                                                              : QString(),
                        number(a.score), number(a.threshold), off.join(QStringLiteral(", "))});
        marks.push_back(verdictColor(a.verdict));
    }
    page.table({QStringLiteral("#"), QStringLiteral("File"), QStringLiteral("Target"), QStringLiteral("Verdict"),
                QStringLiteral("Taken for"), QStringLiteral("Score"), QStringLiteral("Threshold"),
                QStringLiteral("Most different channels")},
               rows, marks, 7.5);
}

} // namespace motiondex::report
