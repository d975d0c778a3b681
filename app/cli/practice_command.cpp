// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

// practice LIBRARY ATTEMPT...: the teacher's practice session without a
// window. Each attempt file is graded against its target sign (by default the
// label its file name gives) with the library's calibrated verdict, and
// compared channel by channel with the target's references.
#include "cli_common.h"
#include "library_location.h"
#include "open_library.h"
#include "practice_attempt.h"
#include "session_records.h"

#include <QMap>

namespace motiondex::cli {

int runPractice(const QStringList &arguments)
{
    QCommandLineParser parser;
    parser.addPositionalArgument("LIBRARY", "The library of reference takes (a .motiondex file).");
    parser.addPositionalArgument("ATTEMPT", "The attempt take files.", "ATTEMPT...");
    addLoadOptions(parser);
    parser.addOption({"target-from",
                      "Where an attempt's target comes from: name (its file name without the take number) or folder "
                      "(its folder's name) [name].",
                      "name|folder"});
    parser.addOption({"target", "Every attempt's target is LABEL (instead of --target-from).", "LABEL"});
    parser.addOption({"lesson",
                      "Grade only the attempts at the signs of the library's lesson NAME (library lesson); the others "
                      "are named and skipped.",
                      "NAME"});
    parser.addOption({"csv", "Write one row per attempt to OUT (required).", "OUT"});
    parser.addOption(
        {"json", "Also write the attempts, their verdicts and channel differences as JSON to OUT.", "OUT"});
    parser.addOption(
        {"pdf", "Also write the printable session report (summary, plots, per sign, per attempt) to OUT.", "OUT"});
    parser.addOption({"performer",
                      "The student's name, printed on the report and kept with the session; the student's earlier "
                      "sessions kept in the library are listed and reported.",
                      "NAME"});
    parser.addOption({"keep",
                      "Save the session in the library (with its date and performer), as the window's "
                      "Practice tab saves each of its sessions."});
    if (!parseSubcommand(parser, arguments,
                         "Grades each attempt file against its target with the library's calibrated verdict: match "
                         "(it was the target), wrong (it was confidently another label), uncertain (close to the "
                         "target, below its threshold) or no-match (not recognised), "
                         "and names the channels that differed most from the target's references, in the references' "
                         "own spreads."))
        return parser.isSet("help") ? 0 : kExitUsage;
    QStringList args = parser.positionalArguments();
    if (args.size() < 2 || !parser.isSet("csv")) {
        err() << "usage: motiondex-cli practice LIBRARY ATTEMPT... [--target-from name|folder] [--target LABEL] "
                 "[--lesson NAME] --csv OUT [--json OUT] [--pdf OUT] [--performer NAME] [--keep]\n";
        return kExitUsage;
    }
    auto load = loadOptionsFrom(parser);
    if (!load)
        return kExitUsage;
    if (parser.isSet("target-from")) {
        const QString from = parser.value("target-from");
        if (from != "name" && from != "folder") {
            err() << "error: --target-from is name or folder, got '" << from << "'\n";
            return kExitUsage;
        }
        load->labelSource = from == "name" ? LabelSource::FileName : LabelSource::Folder;
    }
    const QString libraryPath = args.takeFirst();
    if (!requireExisting(libraryPath))
        return kExitInput;
    OpenLibrary library(libraryPath);
    const std::shared_ptr<const MotionIndex> index = library.waitQueryable();
    if (!index)
        return kExitInput;
    LibrarySession &session = library.session();
    std::optional<Lesson> lesson;
    if (parser.isSet("lesson")) {
        lesson = session.lesson(parser.value("lesson"));
        if (!lesson) {
            sayNoSuchLesson(session, parser.value("lesson"));
            return kExitInput;
        }
    }

    // Graded one after another on the library's worker, as the window's practice panel grades them.
    const QDateTime started = QDateTime::currentDateTimeUtc();
    std::vector<PracticeAttempt> attempts;
    int failures = 0;
    int skipped = 0;
    for (const QString &file : args) {
        const QString target = parser.isSet("target") ? parser.value("target")
                                                      : QString::fromStdString(labelFor(file.toStdString(), *load));
        if (lesson && !lesson->labels.contains(target)) {
            out()
                << QStringLiteral("%1  target %2: skipped, not in the lesson \"%3\"\n").arg(file, target, lesson->name);
            ++skipped;
            continue;
        }
        const std::optional<PracticeAttempt> graded = library.answer(
            &LibrarySession::attemptGraded, [&] { return session.gradeAttempt(file, *load, target); });
        if (!graded) {
            err() << "error: " << file << ": no answer from the library\n";
            return kExitInput;
        }
        const PracticeAttempt &a = *graded;
        if (!a.grade) {
            ++failures;
            err() << "error: " << a.reason << "\n";
        }
        out() << QStringLiteral("%1  target %2: %3").arg(file, target, a.outcome());
        if (a.grade && a.grade->outcome == PracticeOutcome::Wrong)
            out() << " (looked like " << QString::fromStdString(a.grade->matchedLabel) << ")";
        if (!a.channelNames.isEmpty())
            out() << ", most different: " << a.channelNames.front();
        out() << "\n";
        attempts.push_back(a);
    }
    const QMap<QString, int> outcomes = outcomeCounts(attempts);
    out() << QStringLiteral("%1 attempts: %2 match, %3 wrong, %4 uncertain, %5 no-match, %6 not graded")
                 .arg(attempts.size())
                 .arg(outcomes.value("match"))
                 .arg(outcomes.value("wrong"))
                 .arg(outcomes.value("uncertain"))
                 .arg(outcomes.value("no-match"))
                 .arg(outcomes.value("error"));
    if (lesson)
        out() << QStringLiteral("; %1 skipped (not in the lesson \"%2\")").arg(skipped).arg(lesson->name);
    out() << "\n";
    // The performer's earlier sessions kept in the library, on stdout and in the report.
    std::vector<PracticeSessionSummary> earlier;
    if (const QString performer = parser.value("performer").trimmed(); !performer.isEmpty()) {
        const std::optional<PracticeHistory> history = library.answer(
            &LibrarySession::practiceHistoryRead, [&] { return session.readPracticeHistory(performer); });
        if (history && !history->error.isEmpty())
            err() << "warning: the earlier sessions could not be read: " << history->error << "\n";
        if (history)
            earlier = history->sessions;
        out() << QStringLiteral("earlier sessions of %1 kept in the library: %2").arg(performer).arg(earlier.size());
        out() << (earlier.empty() ? "\n" : " (match / wrong / uncertain / no-match of attempts)\n");
        for (const PracticeSessionSummary &s : earlier)
            out() << QStringLiteral("  %1%2: %3 / %4 / %5 / %6 of %7\n")
                         .arg(s.started.toLocalTime().toString(QStringLiteral("yyyy-MM-dd HH:mm")),
                              s.lesson.isEmpty() ? QString() : QStringLiteral(", lesson %1").arg(s.lesson))
                         .arg(s.outcomes.value("match"))
                         .arg(s.outcomes.value("wrong"))
                         .arg(s.outcomes.value("uncertain"))
                         .arg(s.outcomes.value("no-match"))
                         .arg(s.attempts);
    }
    if (!writeFile(parser.value("csv"), practiceCsv(attempts)))
        return kExitInput;
    if (parser.isSet("json") && !writeJson(parser.value("json"), practiceJson(attempts)))
        return kExitInput;
    if (parser.isSet("pdf")) {
        const report::PracticeReport printed = practiceReport(attempts, locationDisplayName(libraryPath),
                                                              parser.value("performer"),
                                                              lesson ? lesson->name : QString(), earlier);
        if (!writePdf(parser.value("pdf"), QStringLiteral("Practice session"),
                      [&](QPagedPaintDevice &device) { report::paintPracticeReport(device, printed); }))
            return kExitInput;
    }
    if (parser.isSet("keep")) {
        const QString key = practiceSessionKey(started);
        if (!library.request([&] {
                return session.saveRecords(practiceSessionRecords(attempts, parser.value("performer"), started,
                                                                  QDateTime::currentDateTimeUtc(),
                                                                  lesson ? lesson->name : QString()));
            }))
            return kExitInput; // the CSV and the reports are written: only the keeping failed
        out() << "saved in the library as " << key << "\n";
    }
    return failures > 0 ? kExitInput : 0;
}

} // namespace motiondex::cli
