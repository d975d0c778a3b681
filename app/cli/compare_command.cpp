// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

// compare LIBRARY TAKE --reference-label L: the therapist's comparison without
// a window. A new recording (a walk) against the patient's reference takes: the
// verdict over time (each window against the references) and a per-channel
// profile of how far the recording lies from them.
#include "channel_difference.h"
#include "cli_common.h"
#include "comparison_report.h"
#include "library_location.h"
#include "open_library.h"
#include "query_export.h"
#include "take_moments.h"

#include <QDateTime>
#include <QJsonArray>
#include <QJsonObject>
#include <QMap>

#include <algorithm>

namespace motiondex::cli {

namespace {

QString number(double value)
{
    return QString::number(value, 'g', 6);
}

struct WindowVerdict
{
    int firstFrame = 1; // 1-based, inclusive
    int lastFrame = 1;
    Verdict verdict;

    QString frames() const { return QStringLiteral("%1–%2").arg(firstFrame).arg(lastFrame); }
};

} // namespace

int runCompare(const QStringList &arguments)
{
    QCommandLineParser parser;
    parser.addPositionalArgument("LIBRARY", "The library holding the reference takes (a .motiondex file).");
    parser.addPositionalArgument("TAKE", "The new recording.");
    addLoadOptions(parser);
    parser.addOption({"reference-label", "The label of the reference takes (required).", "LABEL"});
    parser.addOption({"window", "Judge the recording in windows of N frames [the whole recording].", "N"});
    parser.addOption({"hop", "Frames between window starts [the window length].", "H"});
    parser.addOption({"csv", "Write the per-channel profile to OUT, one row per channel (required).", "OUT"});
    parser.addOption({"json", "Also write the profile and the verdict of each window as JSON to OUT.", "OUT"});
    parser.addOption(
        {"pdf", "Also write the printable report (verdicts, score over time, difference profile) to OUT.", "OUT"});
    if (!parseSubcommand(parser, arguments,
                         "Compares a recording with a library's reference takes of one label: the calibrated verdict "
                         "of each window against them, and for every channel how far the recording's level and range "
                         "lie from the references', in the channel's own units and in the references' usual spread."))
        return parser.isSet("help") ? 0 : kExitUsage;
    const QStringList args = parser.positionalArguments();
    const char *usage =
        "usage: motiondex-cli compare LIBRARY TAKE --reference-label LABEL [--window N [--hop H]] "
        "--csv OUT [--json OUT] [--pdf OUT]\n";
    if (args.size() != 2 || !parser.isSet("csv") || !parser.isSet("reference-label")) {
        err() << usage;
        return kExitUsage;
    }
    const auto load = loadOptionsFrom(parser);
    if (!load)
        return kExitUsage;
    int window = 0, hop = 0;
    if (parser.isSet("window")) {
        const auto w = intList(parser.value("window"), "window");
        const auto h = parser.isSet("hop") ? intList(parser.value("hop"), "hop") : w;
        if (!w || !h || w->size() != 1 || h->size() != 1 || w->front() < 2 || h->front() < 1) {
            err() << "error: --window needs one length of at least 2 frames, --hop one step of at least 1\n";
            return kExitUsage;
        }
        window = w->front();
        hop = h->front();
    }
    const QString label = parser.value("reference-label");
    if (!requireExisting(args[0]))
        return kExitInput;
    const std::optional<Take> take = loadTakeReporting(args[1], *load);
    if (!take)
        return kExitInput;
    OpenLibrary library(args[0]);
    const std::shared_ptr<const MotionIndex> index = library.waitQueryable();
    if (!index)
        return kExitInput;
    LibrarySession &session = library.session();
    if (take->frames.cols() != index->attributes()) {
        err() << "error: " << args[1] << ": the take has " << take->frames.cols()
              << " channels; the library's takes have " << session.layout().describe() << "\n";
        return kExitInput;
    }
    const auto references = library.framesOfLabel(label);
    if (!references)
        return kExitInput;
    if (references->empty()) {
        err() << "error: " << args[0] << " has no indexed take labelled \"" << label << "\"\n";
        return kExitInput;
    }

    // The verdict over time: each window asks "does this move like the references?".
    std::vector<WindowVerdict> windows;
    const std::vector<Take> pieces = window > 0 ? cutIntoWindows(*take, window, hop) : std::vector<Take>{*take};
    if (pieces.empty()) {
        err() << "error: " << args[1] << ": " << take->frames.rows() << " frames are fewer than one window of "
              << window << "\n";
        return kExitInput;
    }
    QueryOptions options;
    options.topK = 1;
    options.withTrace = false;
    options.targetLabel = label.toStdString();
    QMap<QString, int> kinds;
    for (std::size_t i = 0; i < pieces.size(); ++i) {
        const int first = window > 0 ? int(i) * hop + 1 : 1;
        WindowVerdict w{first, first + int(pieces[i].frames.rows()) - 1, {}};
        try {
            w.verdict = index->query(TakeMoments::of(pieces[i].frames), options).verdict;
        } catch (const std::invalid_argument &error) {
            w.verdict.reason = error.what(); // a window in which nothing moves: no match, and why
        }
        ++kinds[verdictKindName(w.verdict.kind)];
        windows.push_back(std::move(w));
    }
    const std::vector<ChannelDifference> profile = channelProfile(take->frames, *references);

    const LibraryLayout &layout = session.layout();
    out() << args[1] << " against " << references->size() << " reference take(s) labelled \"" << label << "\"\n"
          << QStringLiteral("%1 window(s): %2 match, %3 uncertain, %4 no-match\n")
                 .arg(windows.size())
                 .arg(kinds.value("match"))
                 .arg(kinds.value("uncertain"))
                 .arg(kinds.value("no-match"));
    std::vector<ChannelDifference> ranked = profile;
    std::stable_sort(ranked.begin(), ranked.end(), [](const ChannelDifference &a, const ChannelDifference &b) {
        return a.deviations > b.deviations;
    });
    out() << "most different channels (deviations = difference / the references' usual spread):\n";
    for (std::size_t i = 0; i < std::min<std::size_t>(5, ranked.size()); ++i)
        out() << QStringLiteral("  %1  %2 (difference %3, usual spread %4)\n")
                     .arg(layout.name(ranked[i].channel), -20)
                     .arg(ranked[i].deviations, 0, 'f', 2)
                     .arg(number(ranked[i].difference), number(ranked[i].spread));

    QString csv = QStringLiteral("channel,difference,spread,deviations\n");
    for (const ChannelDifference &c : profile)
        csv += QStringList{csvField(layout.name(c.channel)), number(c.difference), number(c.spread),
                           number(c.deviations)}
                   .join(QLatin1Char(','))
               + QLatin1Char('\n');
    if (!writeFile(parser.value("csv"), csv.toUtf8()))
        return kExitInput;
    if (parser.isSet("json")) {
        QJsonArray channels, verdicts;
        for (const ChannelDifference &c : profile)
            channels.append(QJsonObject{{"channel", layout.name(c.channel)},
                                        {"difference", c.difference},
                                        {"spread", c.spread},
                                        {"deviations", c.deviations}});
        for (const WindowVerdict &w : windows)
            verdicts.append(QJsonObject{{"frames", w.frames()},
                                        {"verdict", verdictKindName(w.verdict.kind)},
                                        {"score", w.verdict.score},
                                        {"match_threshold", w.verdict.matchThreshold},
                                        {"false_accept_rate", w.verdict.falseAcceptRate},
                                        {"reason", QString::fromStdString(w.verdict.reason)}});
        const QJsonObject o{{"take", args[1]},
                            {"reference_label", label},
                            {"references", qint64(references->size())},
                            {"channels", channels},
                            {"windows", verdicts}};
        if (!writeJson(parser.value("json"), o))
            return kExitInput;
    }
    if (parser.isSet("pdf")) {
        report::ComparisonReport printed{
            args[1], locationDisplayName(args[0]), label, int(references->size()), QDateTime::currentDateTime(), {},
            {}};
        for (const WindowVerdict &w : windows)
            printed.windows.push_back({w.firstFrame, w.lastFrame, QString::fromLatin1(verdictKindName(w.verdict.kind)),
                                       w.verdict.score, w.verdict.matchThreshold, w.verdict.falseAcceptRate});
        for (const ChannelDifference &c : profile)
            printed.channels.push_back({layout.name(c.channel), c.difference, c.spread, c.deviations});
        if (!writePdf(parser.value("pdf"), QStringLiteral("Comparison with the references"),
                      [&](QPagedPaintDevice &device) { report::paintComparisonReport(device, printed); }))
            return kExitInput;
    }
    return 0;
}

} // namespace motiondex::cli
