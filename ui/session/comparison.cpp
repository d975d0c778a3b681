// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "comparison.h"

#include "gait_cycles.h"

#include "query_export.h"
#include "session_records.h"
#include "take_loader.h"
#include "take_moments.h"

#include <QDateTime>
#include <QJsonArray>

#include <algorithm>

namespace motiondex {

namespace {

QString number(double value)
{
    return QString::number(value, 'g', 6);
}

} // namespace

int Comparison::count(VerdictKind kind) const
{
    int n = 0;
    for (const ComparisonWindow &w : windows)
        n += w.verdict.kind == kind ? 1 : 0;
    return n;
}

ComparisonSummary Comparison::summary(const QDateTime &when) const
{
    ComparisonSummary s;
    s.when = when;
    s.take = take;
    s.window = window;
    s.gaitCycles = gaitCycles;
    s.windows = int(windows.size());
    s.matched = count(VerdictKind::Match);
    std::vector<double> scores, deviations;
    for (const ComparisonWindow &w : windows)
        scores.push_back(w.verdict.score);
    for (const ChannelDifference &d : profile) {
        deviations.push_back(d.deviations);
        s.channelsWithinSpread += d.deviations <= 1.0 ? 1 : 0;
    }
    s.channels = int(profile.size());
    auto median = [](std::vector<double> v) {
        std::sort(v.begin(), v.end());
        return v.empty() ? 0.0 : v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
    };
    s.medianScore = median(std::move(scores));
    s.medianDeviations = median(std::move(deviations));
    return s;
}

std::vector<ComparisonSummary> Comparison::trend(const QDateTime &now) const
{
    std::vector<ComparisonSummary> all = history;
    all.push_back(summary(now));
    return all;
}

Comparison compareWithReferences(const MotionIndex &index, const Take &take, const QString &name,
                                 const ComparisonQuestion &question, const std::vector<Eigen::MatrixXd> &references,
                                 const WindowCalibration *pieces, const LibraryLayout &layout)
{
    Comparison c;
    c.take = name;
    c.referenceLabel = question.referenceLabel;
    c.references = int(references.size());
    c.gaitCycles = question.gaitCycles;
    c.window = c.gaitCycles ? 0 : question.window;
    c.hop = c.window > 0 ? question.hop : 0;
    if (take.frames.cols() != index.attributes()) {
        c.error = QStringLiteral("%1: the take has %2 channels; the library's takes have %3")
                      .arg(name)
                      .arg(take.frames.cols())
                      .arg(layout.describe());
        return c;
    }
    if (references.empty()) {
        c.error = QStringLiteral("the library has no indexed take labelled \"%1\"").arg(c.referenceLabel);
        return c;
    }
    // The verdict over time: each window or stride asks "does this move like the references?".
    std::vector<FrameSpan> spans;
    if (c.gaitCycles) {
        const GaitCycles cycles = findGaitCycles(take.frames, take.frameRate);
        if (!cycles.failure.empty()) {
            c.error = QStringLiteral("%1: no gait cycles: %2").arg(name, QString::fromStdString(cycles.failure));
            return c;
        }
        spans = cycles.cycles;
        c.stride = cycles.stride;
        c.strideChannel = layout.name(cycles.eventChannel);
    } else if (c.window > 0) {
        spans = windowSpans(take.frameCount(), c.window, c.hop);
        if (spans.empty()) {
            c.error = QStringLiteral(
                          "%1: %2 frames are fewer than one window of %3; compare it whole, or in "
                          "windows of at most %2 frames")
                          .arg(name)
                          .arg(take.frames.rows())
                          .arg(c.window);
            return c;
        }
    } else {
        spans.push_back({0, take.frameCount()});
    }
    QueryOptions options;
    options.topK = 1;
    options.withTrace = false;
    options.targetLabel = c.referenceLabel.toStdString();
    const bool cut = c.gaitCycles || c.window > 0;
    options.dtwInVerdict = !cut; // a window or a stride does not start where a reference does
    const bool pieceThresholds = cut && pieces && pieces->isCalibrated();
    const QString what = c.gaitCycles ? QStringLiteral("gait cycles (strides)")
                                      : QStringLiteral("windows of %1 frames").arg(c.window);
    if (pieceThresholds) {
        c.windowCalibration = *pieces;
        c.calibrationNote =
            QStringLiteral(
                "Each %1 is judged against thresholds calibrated on %2 %3 from %4 other take(s) of the "
                "library; of the references' own, each with its reference left out, %5% reach the match threshold.")
                .arg(c.gaitCycles ? QStringLiteral("stride") : QStringLiteral("window"))
                .arg(pieces->thresholds.wrongSamples)
                .arg(what)
                .arg(pieces->otherTakes)
                .arg(100.0 * pieces->referenceAcceptance(), 0, 'f', 0);
    } else if (cut) {
        c.calibrationNote = QStringLiteral(
                                "The library has no take of another label to cut into %1, so they are judged by "
                                "thresholds calibrated on whole takes, which a piece of a take rarely reaches.")
                                .arg(what);
    }
    if (c.gaitCycles)
        c.calibrationNote = QStringLiteral("%1 strides of about %2 frames, cut at the peaks of %3. ")
                                .arg(spans.size())
                                .arg(c.stride)
                                .arg(c.strideChannel)
                            + c.calibrationNote;
    for (const FrameSpan &span : spans) {
        ComparisonWindow w{int(span.first) + 1, int(span.first + span.count), {}};
        try {
            const Eigen::MatrixXd piece = take.frames.middleRows(span.first, span.count);
            // Pieces are judged on Ψ alone: by their own thresholds, or by the
            // library's for Ψ's ratio. A whole take is asked as the Record tab asks.
            w.verdict = pieceThresholds ? index.calibration().judgeWith(
                            index.evidence(index.describe(TakeMoments::of(piece)), options), pieces->thresholds,
                            *options.targetLabel)
                                        : index.query(piece, options).verdict;
        } catch (const std::invalid_argument &error) {
            w.verdict.reason = error.what(); // a window in which nothing moves: no match, and why
        }
        c.windows.push_back(std::move(w));
    }
    try {
        c.profile = channelProfile(take.frames, references);
    } catch (const std::invalid_argument &error) {
        c.error = name + QStringLiteral(": ") + QString::fromStdString(error.what());
        return c;
    }
    for (const ChannelDifference &d : c.profile)
        c.channelNames << layout.name(d.channel);
    return c;
}

QByteArray comparisonCsv(const Comparison &c)
{
    QString csv = QStringLiteral("channel,difference,spread,deviations\n");
    for (std::size_t i = 0; i < c.profile.size(); ++i)
        csv += QStringList{csvField(c.channelNames.value(int(i))), number(c.profile[i].difference),
                           number(c.profile[i].spread), number(c.profile[i].deviations)}
                   .join(QLatin1Char(','))
               + QLatin1Char('\n');
    return csv.toUtf8();
}

QJsonObject comparisonJson(const Comparison &c)
{
    QJsonArray channels, verdicts;
    for (std::size_t i = 0; i < c.profile.size(); ++i)
        channels.append(QJsonObject{{"channel", c.channelNames.value(int(i))},
                                    {"difference", c.profile[i].difference},
                                    {"spread", c.profile[i].spread},
                                    {"deviations", c.profile[i].deviations}});
    for (const ComparisonWindow &w : c.windows)
        verdicts.append(QJsonObject{{"frames", w.frames()},
                                    {"verdict", verdictKindName(w.verdict.kind)},
                                    {"score", w.verdict.score},
                                    {"match_threshold", w.verdict.matchThreshold},
                                    {"false_accept_rate", w.verdict.falseAcceptRate},
                                    {"reason", QString::fromStdString(w.verdict.reason)}});
    QJsonObject json{{"take", c.take},
                     {"reference_label", c.referenceLabel},
                     {"references", c.references},
                     {"cut", c.gaitCycles   ? QStringLiteral("gait-cycles")
                             : c.window > 0 ? QStringLiteral("windows")
                                            : QStringLiteral("whole")},
                     {"channels", channels},
                     {"windows", verdicts}};
    if (c.windowCalibration.isCalibrated()) {
        const WindowCalibration &w = c.windowCalibration;
        json["window_calibration"] = QJsonObject{{"window", w.window},
                                                 {"gait_cycles", w.gaitCycles},
                                                 {"wrong_windows", qint64(w.thresholds.wrongSamples)},
                                                 {"other_takes", qint64(w.otherTakes)},
                                                 {"match_threshold", w.thresholds.match},
                                                 {"uncertain_threshold", w.thresholds.uncertain},
                                                 {"reference_windows", qint64(w.referenceWindows)},
                                                 {"reference_windows_accepted", qint64(w.referenceWindowsAccepted)}};
    }
    if (c.gaitCycles) {
        json["stride_frames"] = c.stride;
        json["stride_channel"] = c.strideChannel;
    }
    if (!c.calibrationNote.isEmpty())
        json["calibration"] = c.calibrationNote;
    QJsonArray earlier;
    for (const ComparisonSummary &s : c.history)
        earlier.append(comparisonRecord(s, c.referenceLabel));
    json["earlier_comparisons"] = earlier;
    if (!c.historyNote.isEmpty())
        json["history"] = c.historyNote;
    return json;
}

report::ComparisonReport comparisonReport(const Comparison &c, const QString &library)
{
    report::ComparisonReport r{
        c.take, library, c.referenceLabel, c.references, QDateTime::currentDateTime(), c.calibrationNote, {},
        {},     {},      c.gaitCycles};
    for (const ComparisonWindow &w : c.windows)
        r.windows.push_back({w.firstFrame, w.lastFrame, QString::fromLatin1(verdictKindName(w.verdict.kind)),
                             w.verdict.score, w.verdict.matchThreshold, w.verdict.falseAcceptRate});
    for (std::size_t i = 0; i < c.profile.size(); ++i)
        r.channels.push_back(
            {c.channelNames.value(int(i)), c.profile[i].difference, c.profile[i].spread, c.profile[i].deviations});
    if (!c.history.empty()) {
        const std::vector<ComparisonSummary> trend = c.trend(r.when.toUTC());
        for (std::size_t i = 0; i < trend.size(); ++i)
            r.trend.push_back({trend[i].when, trend[i].take, trend[i].windows, trend[i].matched,
                               trend[i].medianDeviations, i + 1 == trend.size(), trend[i].gaitCycles,
                               trend[i].isWholeRecording()});
    }
    return r;
}

} // namespace motiondex
