// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

// segment FILE...: how well attempts are cut from a stream by motion. The
// takes are joined, with pauses, into the stream a student performing them
// one after another would give; the segmenter's cuts are scored against the
// takes' own bounds.
#include "cli_common.h"
#include "open_library.h"
#include "practice.h"
#include "segmentation_study.h"

#include <QJsonArray>
#include <QJsonObject>
#include <QTextStream>

namespace motiondex::cli {

namespace {

QJsonObject scoreJson(const SegmenterOptions &o, const SegmentationScore &s)
{
    return {{"onset_speed", o.onsetSpeed}, {"offset_speed", o.offsetSpeed}, {"quiet_seconds", o.quietSeconds},
            {"attempts", s.attempts},      {"segments", s.found},           {"matched", s.matched},
            {"spurious", s.spurious},      {"recall", s.recall()},          {"precision", s.precision()},
            {"mean_iou", s.meanIoU}};
}

} // namespace

int runSegment(const QStringList &arguments)
{
    QCommandLineParser parser;
    parser.addPositionalArgument("FILE", "Take files of one channel layout, one attempt each, in order.", "FILE...");
    addLoadOptions(parser);
    parser.addOption({"gap", "Seconds of pause between two takes [1.0].", "S", "1.0"});
    const SegmenterOptions defaults;
    parser.addOption({"onset", "Speed (channel spreads per second) that starts an attempt.", "X",
                      QString::number(defaults.onsetSpeed)});
    parser.addOption({"offset", "Speed below which an attempt ends.", "Y", QString::number(defaults.offsetSpeed)});
    parser.addOption(
        {"quiet", "Seconds below the offset speed that end an attempt.", "S", QString::number(defaults.quietSeconds)});
    parser.addOption(
        {"lead", "Seconds kept from before an attempt's onset.", "S", QString::number(defaults.leadSeconds)});
    parser.addOption({"tail", "Seconds kept from an attempt's quiet end.", "S", QString::number(defaults.tailSeconds)});
    parser.addOption({"minimum", "Seconds of motion (lead and tail aside) an attempt needs.", "S",
                      QString::number(defaults.minimumSeconds)});
    parser.addOption({"sweep", "Score a grid of onset speeds and offset/onset ratios instead of one setting."});
    parser.addOption({"library",
                      "Measure speed in this library's channel scale (its centred normalisation), and "
                      "grade each attempt found against its take's label, cut and whole.",
                      "LIBRARY"});
    parser.addOption({"json", "Also write the scores as JSON to OUT.", "OUT"});
    if (!parseSubcommand(parser, arguments,
                         "Joins takes into one stream with pauses and scores how the motion segmenter cuts it "
                         "back into attempts (a segment matches an attempt when they overlap by half: IoU >= 0.5)."))
        return parser.isSet("help") ? 0 : 2;
    const auto load = loadOptionsFrom(parser);
    if (!load)
        return 2;
    if (parser.positionalArguments().isEmpty()) {
        err() << "error: segment needs at least one FILE\n";
        return 2;
    }
    const auto number = [&](const char *name) -> std::optional<double> {
        bool ok = false;
        const double value = parser.value(name).toDouble(&ok);
        if (!ok || !(value > 0) || !std::isfinite(value)) {
            err() << "error: --" << name << " '" << parser.value(name) << "' is not a positive number\n";
            return std::nullopt;
        }
        return value;
    };
    const auto gap = number("gap"), onset = number("onset"), offset = number("offset"), quiet = number("quiet");
    if (!gap || !onset || !offset || !quiet)
        return 2;
    std::vector<Take> takes;
    for (const QString &file : parser.positionalArguments()) {
        auto take = loadTakeReporting(file, *load);
        if (!take)
            return 1;
        if (!takes.empty() && take->frames.cols() != takes.front().frames.cols()) {
            err() << "error: " << file << ": " << take->frames.cols() << " channels, not the "
                  << takes.front().frames.cols() << " of " << parser.positionalArguments().front() << "\n";
            return 1;
        }
        takes.push_back(std::move(*take));
    }
    const double rate = takes.front().frameRate > 0 ? takes.front().frameRate : 100.0;
    std::unique_ptr<OpenLibrary> library;
    std::shared_ptr<const MotionIndex> index;
    Eigen::VectorXd weights = withinTakeWeights(takes);
    if (parser.isSet("library")) {
        if (!requireExisting(parser.value("library")))
            return kExitInput;
        library = std::make_unique<OpenLibrary>(parser.value("library"));
        index = library->waitQueryable();
        if (!index)
            return kExitInput;
        if (index->normalisation().scale().size() == weights.size())
            weights = index->normalisation().scale(); // as the application measures a live stream
        else
            err() << "note: the library has no channel scale for " << weights.size()
                  << " channels; speeds are measured in the takes' own spread\n";
    }
    const JoinedStream stream = joinWithPauses(takes, rate, *gap);

    std::vector<SegmenterOptions> settings;
    SegmenterOptions chosen;
    chosen.onsetSpeed = *onset;
    chosen.offsetSpeed = *offset;
    chosen.quietSeconds = *quiet;
    chosen.leadSeconds = parser.value("lead").toDouble();
    chosen.tailSeconds = parser.value("tail").toDouble();
    chosen.minimumSeconds = parser.value("minimum").toDouble();
    if (parser.isSet("sweep")) {
        for (const double x : {0.5, 1.0, 2.0, 3.0, 4.0, 6.0, 8.0, 12.0})
            for (const double ratio : {0.5, 0.7, 1.0}) {
                SegmenterOptions o = chosen;
                o.onsetSpeed = x;
                o.offsetSpeed = ratio * x;
                settings.push_back(o);
            }
    } else {
        settings.push_back(chosen);
    }
    out() << takes.size() << " takes joined with " << *gap << " s pauses: " << stream.frames.rows() << " frames at "
          << rate << " Hz\n";
    out() << QStringLiteral("%1 %2 %3 %4 %5 %6 %7 %8\n")
                 .arg("onset", 7)
                 .arg("offset", 7)
                 .arg("attempts", 9)
                 .arg("segments", 9)
                 .arg("matched", 8)
                 .arg("spurious", 9)
                 .arg("recall", 7)
                 .arg("mean IoU", 9);
    QJsonArray rows;
    std::vector<std::pair<long long, long long>> segments; // of the first setting: the one graded below
    for (const SegmenterOptions &o : settings) {
        auto cuts = segmentStream(stream.frames, rate, weights, o);
        const SegmentationScore s = scoreSegments(stream.attempts, cuts);
        if (&o == &settings.front())
            segments = std::move(cuts);
        out() << QStringLiteral("%1 %2 %3 %4 %5 %6 %7 %8\n")
                     .arg(o.onsetSpeed, 7, 'f', 2)
                     .arg(o.offsetSpeed, 7, 'f', 2)
                     .arg(s.attempts, 9)
                     .arg(s.found, 9)
                     .arg(s.matched, 8)
                     .arg(s.spurious, 9)
                     .arg(s.recall(), 7, 'f', 3)
                     .arg(s.meanIoU, 9, 'f', 3);
        rows.append(scoreJson(o, s));
    }
    QJsonObject result{{"takes", qint64(takes.size())}, {"gap_seconds", *gap}, {"rate", rate}, {"runs", rows}};
    if (index) {
        // Each attempt graded as the Practice tab grades it: cut from the stream, and as its whole file.
        int cut[kPracticeOutcomes] = {}, whole[kPracticeOutcomes] = {}, missed = 0;
        for (std::size_t a = 0; a < takes.size(); ++a) {
            const auto [first, last] = stream.attempts[a];
            const auto found = std::find_if(segments.begin(), segments.end(), [&](const auto &s) {
                return scoreSegments({{first, last}}, {s}).matched == 1;
            });
            whole[int(gradeAttempt(*index, takes[a].frames, takes[a].label).outcome)]++;
            if (found == segments.end()) {
                ++missed;
                continue;
            }
            const Eigen::MatrixXd frames = stream.frames.middleRows(found->first, found->second - found->first + 1);
            try {
                cut[int(gradeAttempt(*index, frames, takes[a].label).outcome)]++;
            } catch (const std::invalid_argument &) {
                ++cut[int(PracticeOutcome::NoMatch)];
            }
        }
        const auto tally = [](const int(&c)[kPracticeOutcomes]) {
            return QStringLiteral("%1 / %2 / %3 / %4").arg(c[0]).arg(c[1]).arg(c[2]).arg(c[3]);
        };
        out() << "graded against " << parser.value("library") << " (match / wrong / uncertain / no-match):\n"
              << "  attempts cut from the stream: " << tally(cut) << " (" << missed << " not found)\n"
              << "  the same attempts' whole files: " << tally(whole) << "\n";
        const auto counts = [](const int(&c)[kPracticeOutcomes]) {
            QJsonObject o;
            for (int k = 0; k < kPracticeOutcomes; ++k)
                o[QString::fromLatin1(practiceOutcomeName(PracticeOutcome(k))).replace('-', '_')] = c[k];
            return o;
        };
        result["graded_cut"] = counts(cut);
        result["graded_cut_not_found"] = missed;
        result["graded_whole"] = counts(whole);
    }
    if (parser.isSet("json") && !writeJson(parser.value("json"), result))
        return 1;
    return 0;
}

} // namespace motiondex::cli
