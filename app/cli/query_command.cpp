// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

// query TAKE LIBRARY_DIR: top-k Psi matches among the tree's candidates, with the trace.
#include "cli_common.h"
#include "input_error.h"

#include <QFileInfo>
#include <QTextStream>

#include <filesystem>

namespace motiondex::cli {

int runQuery(const QStringList &arguments)
{
    QCommandLineParser parser;
    parser.addPositionalArgument("TAKE", "The query take file.");
    parser.addPositionalArgument("LIBRARY_DIR", "Folder of library takes (the query file itself is left out).");
    addIndexOptions(parser, false);
    addLoadOptions(parser);
    parser.addOption({"top", "How many matches to list [5].", "K", "5"});
    if (!parseSubcommand(parser, arguments, "Finds the takes of a library most similar to one take."))
        return parser.isSet("help") ? 0 : 2;
    if (parser.positionalArguments().size() != 2) {
        err() << "error: query takes TAKE and LIBRARY_DIR\n";
        return 2;
    }
    auto params = indexParamsFrom(parser);
    const auto load = loadOptionsFrom(parser);
    const auto top = intList(parser.value("top"), "top");
    if (!params || !load || !top)
        return 2;

    const std::filesystem::path queryFile = parser.positionalArguments()[0].toStdString();
    Take query;
    try {
        query = loadTake(queryFile, *load);
    } catch (const InputError &error) {
        err() << "error: " << error.what() << "\n";
        return 1;
    }
    LoadedLibrary library = loadLibraryReporting(parser.positionalArguments()[1], *load);
    std::error_code ec;
    std::erase_if(library.takes, [&](const Take &t) { return std::filesystem::equivalent(t.source, queryFile, ec); });
    if (library.takes.empty()) {
        err() << "error: the library folder holds no readable takes\n";
        return 1;
    }
    chooseNormalisation(parser, *params, library.takes);
    MotionIndex index;
    try {
        index = buildFolderIndex(library.takes, *params);
        QueryOptions options;
        options.topK = top->front();
        const QueryResult result = index.query(query.frames, options);
        out() << "query: " << QString::fromStdString(query.source) << " (label " << QString::fromStdString(query.label)
              << ")\nlibrary: " << library.takes.size() << " takes, normalise "
              << normalisationName(params->normalisation) << ", search " << searchModeName(result.search.mode) << ": "
              << result.search.psiEvaluated << " Psi-scored\n";
        const Verdict &v = result.verdict;
        out() << verdictLine(v) << secondOpinionLine(result) << "\n";
        out() << "rank  Psi       DTW       label                file\n";
        int rank = 1;
        for (const Match &m : result.matches)
            out() << QStringLiteral("%1  %2  %3  %4 %5\n")
                         .arg(rank++, 4)
                         .arg(m.psi, 8, 'f', 5)
                         .arg(dtwCell(m), 8)
                         .arg(QString::fromStdString(m.label), -20)
                         .arg(QString::fromStdString(library.takes[std::size_t(m.id)].source));
        out() << "\nlevel  value      entry  interval                 entries  reachable\n";
        for (const TraceStep &s : result.trace)
            out() << QStringLiteral("%1  %2  %3  [%4, %5]  %6  %7\n")
                         .arg(s.level, 5)
                         .arg(s.value, 9, 'f', 5)
                         .arg(s.entry, 5)
                         .arg(s.lower, 9, 'f', 5)
                         .arg(s.upper, 9, 'f', 5)
                         .arg(s.nodeEntries, 7)
                         .arg(qulonglong(s.reachable), 9);
    } catch (const std::invalid_argument &error) {
        err() << "error: " << error.what() << "\n";
        return 1;
    }
    return 0;
}

} // namespace motiondex::cli
