// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

// compare LIBRARY TAKE --reference-label L: the therapist's comparison without
// a window. A new recording (a walk) against the patient's reference takes: the
// verdict over time (each window against the references) and a per-channel
// profile of how far the recording lies from them.
#include "cli_common.h"
#include "comparison.h"
#include "library_location.h"
#include "open_library.h"

#include <QFileInfo>

#include <algorithm>
#include <optional>

namespace motiondex::cli {

int runCompare(const QStringList &arguments)
{
    QCommandLineParser parser;
    parser.addPositionalArgument("LIBRARY", "The library holding the reference takes (a .motiondex file).");
    parser.addPositionalArgument("TAKE", "The new recording.");
    addLoadOptions(parser);
    parser.addOption({"reference-label", "The label of the reference takes (required).", "LABEL"});
    parser.addOption({"window", "Judge the recording in windows of N frames [the whole recording].", "N"});
    parser.addOption({"hop", "Frames between window starts [the window length].", "H"});
    parser.addOption({"cycles",
                      "Judge the recording stride by stride: cut it into gait cycles, where it repeats like a walk "
                      "(instead of --window)."});
    parser.addOption({"csv", "Write the per-channel profile to OUT, one row per channel (required).", "OUT"});
    parser.addOption({"json", "Also write the profile and the verdict of each window as JSON to OUT.", "OUT"});
    parser.addOption(
        {"pdf", "Also write the printable report (verdicts, score over time, difference profile) to OUT.", "OUT"});
    parser.addOption({"keep",
                      "Add this comparison to the library's history, where the trend over the patient's "
                      "sessions comes from (the Compare tab always does)."});
    if (!parseSubcommand(parser, arguments,
                         "Compares a recording with a library's reference takes of one label: the calibrated verdict "
                         "of each window against them, and for every channel how far the recording's level and range "
                         "lie from the references', in the channel's own units and in the references' usual spread."))
        return parser.isSet("help") ? 0 : kExitUsage;
    const QStringList args = parser.positionalArguments();
    const char *usage =
        "usage: motiondex-cli compare LIBRARY TAKE --reference-label LABEL [--window N [--hop H] | --cycles] "
        "--csv OUT [--json OUT] [--pdf OUT] [--keep]\n";
    if (args.size() != 2 || !parser.isSet("csv") || !parser.isSet("reference-label")) {
        err() << usage;
        return kExitUsage;
    }
    const auto load = loadOptionsFrom(parser);
    if (!load)
        return kExitUsage;
    if (parser.isSet("cycles") && (parser.isSet("window") || parser.isSet("hop"))) {
        err() << "error: --cycles cuts the recording itself; it takes no --window or --hop\n";
        return kExitUsage;
    }
    const auto cut = windowCutFrom(parser);
    if (!cut)
        return kExitUsage;
    const auto [window, hop] = *cut;
    const ComparisonQuestion question{parser.value("reference-label"), window, hop, parser.isSet("keep"),
                                      parser.isSet("cycles")};
    const QString &label = question.referenceLabel;
    if (!requireExisting(args[0]))
        return kExitInput;
    OpenLibrary library(args[0]);
    if (!library.waitQueryable())
        return kExitInput;
    LibrarySession &session = library.session();
    // Compared on the library's worker, as the window's Compare tab compares.
    const std::optional<Comparison> answer = library.answer(
        &LibrarySession::compared, [&] { return session.compareRecording(args[1], *load, question); });
    if (!answer || !answer->error.isEmpty()) {
        err() << "error: " << (answer ? answer->error : args[1] + QStringLiteral(": no answer from the library"))
              << "\n";
        return kExitInput;
    }
    const Comparison &c = *answer;

    out() << args[1] << " against " << c.references << " reference take(s) labelled \"" << label << "\"\n"
          << QStringLiteral("%1 %2: %3 match, %4 uncertain, %5 no-match\n")
                 .arg(c.windows.size())
                 .arg(c.gaitCycles ? QStringLiteral("gait cycle(s)") : QStringLiteral("window(s)"))
                 .arg(c.count(VerdictKind::Match))
                 .arg(c.count(VerdictKind::Uncertain))
                 .arg(c.count(VerdictKind::NoMatch));
    if (!c.calibrationNote.isEmpty())
        out() << c.calibrationNote << "\n";
    if (!c.history.empty())
        out() << "earlier comparisons with these references (windows matched, median deviations):\n";
    for (const ComparisonSummary &earlier : c.history)
        out() << QStringLiteral("  %1  %2  %3 of %4, %5\n")
                     .arg(earlier.when.toLocalTime().toString(QStringLiteral("yyyy-MM-dd HH:mm")),
                          QFileInfo(earlier.take).fileName())
                     .arg(earlier.matched)
                     .arg(earlier.windows)
                     .arg(earlier.medianDeviations, 0, 'f', 2);
    if (c.kept)
        out() << c.historyNote << "\n";
    std::vector<std::size_t> ranked(c.profile.size());
    for (std::size_t i = 0; i < ranked.size(); ++i)
        ranked[i] = i;
    std::stable_sort(ranked.begin(), ranked.end(),
                     [&](std::size_t a, std::size_t b) { return c.profile[a].deviations > c.profile[b].deviations; });
    out() << "most different channels (deviations = difference / the references' usual spread):\n";
    for (std::size_t i = 0; i < std::min<std::size_t>(5, ranked.size()); ++i) {
        const ChannelDifference &d = c.profile[ranked[i]];
        out() << QStringLiteral("  %1  %2 (difference %3, usual spread %4)\n")
                     .arg(c.channelNames.value(int(ranked[i])), -20)
                     .arg(d.deviations, 0, 'f', 2)
                     .arg(QString::number(d.difference, 'g', 6), QString::number(d.spread, 'g', 6));
    }
    if (!writeFile(parser.value("csv"), comparisonCsv(c)))
        return kExitInput;
    if (parser.isSet("json") && !writeJson(parser.value("json"), comparisonJson(c)))
        return kExitInput;
    if (parser.isSet("pdf")) {
        const report::ComparisonReport printed = comparisonReport(c, locationDisplayName(args[0]));
        if (!writePdf(parser.value("pdf"), QStringLiteral("Comparison with the references"),
                      [&](QPagedPaintDevice &device) { report::paintComparisonReport(device, printed); }))
            return kExitInput;
    }
    if (question.keep && !c.kept) { // the CSV and the reports are written: only the keeping failed
        err() << "error: " << c.historyNote << "\n";
        return kExitInput;
    }
    return 0;
}

} // namespace motiondex::cli
