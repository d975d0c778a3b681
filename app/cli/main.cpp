// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

// motiondex-cli: the section-6 evaluation, queries, benchmarks and file info
// from the command line. Each subcommand lives in its own file.
#include "cli_common.h"

#include <QCoreApplication>
#include <QGuiApplication>
#include <QTextStream>

#include <cstring>
#include <exception>
#include <memory>

using namespace motiondex::cli;

static void printUsage(QTextStream &stream)
{
    stream << "Usage: motiondex-cli <command> [options]\n\n"
              "Commands:\n"
              "  eval DIR     the paper's section-6 experiment on every take under DIR\n"
              "  query TAKE LIBRARY_DIR   top-k Psi matches of TAKE with the per-level trace\n"
              "  bench        search, insertion, feature and top-k timings on real and synthetic libraries\n"
              "  bench hostile   time and memory of the answer to each hostile input (1 s, 256 MiB)\n"
              "  bench store --server URL   a SQLite file beside a PostgreSQL database: import, open, fetch, query\n"
              "  info FILE    format, frames, rate and channels of a take file\n"
              "  library ACTION LIBRARY ...   create, import into, list, query, remove, relabel, check or configure a "
              "library (a file, or postgresql://user@host:port/database)\n"
              "  practice LIBRARY ATTEMPT... --csv OUT   grade each attempt against its target sign (match, wrong, "
              "no-match) and name the channels that differed most\n"
              "  compare LIBRARY TAKE --reference-label L --csv OUT   a recording against one label's reference "
              "takes: the verdict of each window and a per-channel profile\n"
              "  segment FILE...   join takes into one stream with pauses and score how attempts are cut from it "
              "by motion\n\n"
              "'motiondex-cli <command> --help' describes a command's options; 'motiondex-cli --version' "
              "prints the version.\n";
}

// A printed report (--pdf) lays out text, which needs Qt Gui's fonts; the
// other commands stay on QCoreApplication. The CLI never opens a window, so
// it paints on the offscreen platform and needs no display.
static bool paintsReport(int argc, char *argv[])
{
    for (int i = 1; i < argc; ++i)
        if (std::strcmp(argv[i], "--pdf") == 0 || std::strncmp(argv[i], "--pdf=", 6) == 0)
            return true;
    return false;
}

int main(int argc, char *argv[])
{
    std::unique_ptr<QCoreApplication> app;
    if (paintsReport(argc, argv)) {
        qputenv("QT_QPA_PLATFORM", "offscreen");
        app = std::make_unique<QGuiApplication>(argc, argv);
    } else {
        app = std::make_unique<QCoreApplication>(argc, argv);
    }
    QCoreApplication::setApplicationName("motiondex-cli");
    QCoreApplication::setOrganizationName("MotionDex");
    QCoreApplication::setApplicationVersion(MOTIONDEX_VERSION);
    QStringList arguments = QCoreApplication::arguments();
    if (arguments.size() < 2 || arguments[1] == "--help" || arguments[1] == "-h") {
        printUsage(out());
        return arguments.size() < 2 ? 2 : 0;
    }
    if (arguments[1] == "--version" || arguments[1] == "-v") {
        out() << "motiondex-cli " << MOTIONDEX_VERSION << "\n";
        return 0;
    }
    const QString command = arguments.takeAt(1);
    setCommandName(command);
    // Each subcommand reports bad input itself (exit 1, naming the file); this
    // is the net under them, so that an error nobody anticipated is a message
    // and exit 1, not std::terminate's abort (exit 134).
    const auto run = [&](int (*subcommand)(const QStringList &)) {
        try {
            return subcommand(arguments);
        } catch (const std::exception &error) {
            err() << "error: " << command << ": " << error.what() << "\n";
            return 1;
        }
    };
    if (command == "eval")
        return run(runEval);
    if (command == "query")
        return run(runQuery);
    if (command == "bench" && arguments.value(1) == "hostile") {
        arguments.removeAt(1);
        setCommandName(QStringLiteral("bench hostile"));
        return run(runHostileBench);
    }
    if (command == "bench" && arguments.value(1) == "store") {
        arguments.removeAt(1);
        setCommandName(QStringLiteral("bench store"));
        return run(runStoreBench);
    }
    if (command == "bench")
        return run(runBench);
    if (command == "info")
        return run(runInfo);
    if (command == "library")
        return run(runLibrary);
    if (command == "practice")
        return run(runPractice);
    if (command == "compare")
        return run(runCompare);
    if (command == "segment")
        return run(runSegment);
    err() << "error: unknown command '" << command << "'\n\n";
    printUsage(err());
    return 2;
}
