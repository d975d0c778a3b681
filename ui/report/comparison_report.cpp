// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "comparison_report.h"

#include "report_painter.h"

#include <QFileInfo>
#include <QMap>

#include <algorithm>

namespace motiondex::report {

namespace {

// The profile's bars: within the usual spread, up to twice it, beyond.
QColor deviationColor(double deviations)
{
    if (deviations <= 1.0)
        return QColor(0x2e, 0x8b, 0x3e);
    if (deviations <= 2.0)
        return QColor(0xe0, 0x9a, 0x1a);
    return QColor(0xc0, 0x39, 0x2b);
}

} // namespace

void paintComparisonReport(QPagedPaintDevice &device, const ComparisonReport &report)
{
    const QString when = report.when.toString(QStringLiteral("yyyy-MM-dd HH:mm"));
    const QString take = QFileInfo(report.take).fileName();
    ReportPainter page(device, QStringLiteral("MotionDex comparison report · %1 · %2").arg(take, when));
    if (!page.isActive())
        return;
    page.title(QStringLiteral("Comparison with the references"),
               QStringLiteral("%1 against \"%2\" · %3").arg(take, report.referenceLabel, when));

    QMap<QString, int> verdicts;
    for (const ComparisonWindowLine &w : report.windows)
        ++verdicts[w.verdict];
    const int windows = int(report.windows.size());
    const bool whole = windows == 1;
    std::vector<ComparisonChannelLine> ranked = report.channels;
    std::stable_sort(ranked.begin(), ranked.end(),
                     [](const auto &a, const auto &b) { return a.deviations > b.deviations; });
    int within = 0;
    for (const ComparisonChannelLine &c : report.channels)
        within += c.deviations <= 1.0 ? 1 : 0;
    QStringList most;
    for (std::size_t i = 0; i < std::min<std::size_t>(3, ranked.size()); ++i)
        most << QStringLiteral("%1 (%2)").arg(ranked[i].channel).arg(ranked[i].deviations, 0, 'f', 1);
    page.facts(
        {{QStringLiteral("Recording"), report.take},
         {QStringLiteral("Library"), report.library},
         {QStringLiteral("References"),
          QStringLiteral("%1 take(s) labelled \"%2\"").arg(report.references).arg(report.referenceLabel)},
         {whole            ? QStringLiteral("Verdict")
          : report.strides ? QStringLiteral("Strides")
                           : QStringLiteral("Windows"),
          whole ? QStringLiteral("%1 (score %2, threshold %3)")
                      .arg(report.windows.front().verdict)
                      .arg(report.windows.front().score, 0, 'f', 3)
                      .arg(report.windows.front().threshold, 0, 'f', 3)
                : QStringLiteral("%1: %2 match, %3 uncertain, %4 no-match")
                      .arg(windows)
                      .arg(verdicts.value(QStringLiteral("match")))
                      .arg(verdicts.value(QStringLiteral("uncertain")))
                      .arg(verdicts.value(QStringLiteral("no-match")))},
         {QStringLiteral("Channels within spread"), QStringLiteral("%1 of %2").arg(within).arg(report.channels.size())},
         {QStringLiteral("Most different"), most.join(QStringLiteral(", "))}});
    page.paragraph(QStringLiteral(
        "The verdict asks whether the recording moves like the references, against a threshold calibrated on the "
        "library. The profile compares each channel's level and range (mean and standard deviation over the "
        "recording) with the references', in the channel's own units; deviations divide that difference by the "
        "references' own usual distance from their mean (1 = as far as a reference usually lies)."));
    if (!report.calibration.isEmpty())
        page.paragraph(report.calibration);

    if (!whole) {
        const QString piece = report.strides ? QStringLiteral("stride") : QStringLiteral("window");
        LineChart overTime{QStringLiteral("Score of each %1 against the references").arg(piece),
                           QStringLiteral("first frame of the %1").arg(piece),
                           QStringLiteral("score"),
                           {}};
        PlotSeries score{QStringLiteral("score"), QColor(0x3b, 0x6e, 0xa8), {}, PlotSeries::Line};
        PlotSeries threshold{QStringLiteral("match threshold"), QColor(0xb0, 0x30, 0x30), {}, PlotSeries::DashedLine};
        for (const ComparisonWindowLine &w : report.windows) {
            score.points.emplace_back(w.firstFrame, w.score);
            threshold.points.emplace_back(w.firstFrame, w.threshold);
        }
        overTime.series = {score, threshold};
        page.lineChart(overTime);
    }

    BarChart profile{QStringLiteral("Difference profile"),
                     QStringLiteral("deviations: difference / the references' usual spread"),
                     {},
                     {},
                     {},
                     {{1.0, QStringLiteral("usual spread")}, {2.0, QStringLiteral("twice")}}};
    for (const ComparisonChannelLine &c : report.channels) {
        profile.labels << c.channel;
        profile.values.push_back(c.deviations);
        profile.colors.push_back(deviationColor(c.deviations));
    }
    page.barChart(profile);

    page.heading(QStringLiteral("Channels"));
    std::vector<QStringList> rows;
    std::vector<QColor> marks;
    for (const ComparisonChannelLine &c : report.channels) {
        rows.push_back({c.channel, QString::number(c.difference, 'g', 4), QString::number(c.spread, 'g', 4),
                        QString::number(c.deviations, 'f', 2)});
        marks.push_back(deviationColor(c.deviations));
    }
    page.table({QStringLiteral("Channel"), QStringLiteral("Difference"), QStringLiteral("Usual spread"),
                QStringLiteral("Deviations")},
               rows, marks);

    if (report.trend.size() < 2)
        return;
    // The trend over the patient's sessions: this comparison after the earlier ones.
    // Two charts: a share (0-100%) and deviations (0 to beyond 10) on one axis would flatten the share.
    page.heading(QStringLiteral("Trend over the earlier comparisons with these references"));
    PlotSeries matched{QStringLiteral("matched"), QColor(0x3b, 0x6e, 0xa8), {}, PlotSeries::Line};
    PlotSeries deviations{QStringLiteral("median deviations"), QColor(0xb0, 0x70, 0x20), {}, PlotSeries::Line};
    std::vector<QStringList> sessions;
    for (std::size_t i = 0; i < report.trend.size(); ++i) {
        const ComparisonTrendLine &t = report.trend[i];
        const double share = t.windows ? 100.0 * double(t.matched) / double(t.windows) : 0.0;
        matched.points.emplace_back(double(i + 1), share);
        deviations.points.emplace_back(double(i + 1), t.medianDeviations);
        sessions.push_back({QString::number(i + 1),
                            t.current ? QStringLiteral("this recording")
                                      : t.when.toLocalTime().toString(QStringLiteral("yyyy-MM-dd HH:mm")),
                            t.whole ? (t.matched ? QStringLiteral("whole recording: match")
                                                 : QStringLiteral("whole recording: not a match"))
                                    : QStringLiteral("%1 of %2 %3")
                                          .arg(t.matched)
                                          .arg(t.windows)
                                          .arg(t.strides ? QStringLiteral("strides") : QStringLiteral("windows")),
                            QString::number(t.medianDeviations, 'f', 2), QFileInfo(t.take).fileName()});
    }
    PlotSeries usualSpread{
        QStringLiteral("usual spread"), QColor(0xb0, 0x30, 0x30), {QPointF(0, 1.0)}, PlotSeries::Level};
    page.lineChart({QStringLiteral("Share of the windows or strides that matched, comparison by comparison"),
                    QStringLiteral("comparison (oldest first)"),
                    QStringLiteral("% matched"),
                    {matched},
                    true,
                    std::pair(0.0, 100.0)});
    page.lineChart({QStringLiteral("Median deviations of the channels, comparison by comparison"),
                    QStringLiteral("comparison (oldest first)"),
                    QStringLiteral("deviations"),
                    {deviations, usualSpread},
                    true,
                    std::pair(0.0, 1.0)});
    page.table({QStringLiteral("#"), QStringLiteral("When"), QStringLiteral("Matched"),
                QStringLiteral("Median deviations"), QStringLiteral("Recording")},
               sessions);
}

} // namespace motiondex::report
