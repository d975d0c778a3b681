// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

// bench store: the library back-ends side by side (issue 12). The same
// synthetic glove takes are written into a new SQLite file and into an empty
// PostgreSQL database, then each library is opened the way the application
// opens it, and queried:
//   import    takes per second through LibraryStore::add in the worker's batches of 64
//   open      a LibrarySession from start to its take list shown, and to its index up to date
//   fetch     one take's frames read back (a match opened), median
//   query     a top-5 query end to end through the session, median (the index is in memory,
//             so this is the same for both back-ends, which is the point)
#include "cli_common.h"
#include "open_library.h"

#include "library_location.h"
#include "library_session.h"
#include "library_store.h"
#include "synthetic_motion.h"

#include <QCommandLineParser>
#include <QElapsedTimer>
#include <QJsonArray>
#include <QJsonObject>
#include <QTemporaryDir>

#include <algorithm>
#include <random>

namespace motiondex::cli {

namespace {

struct StoreFigures
{
    QString backEnd;
    int takes = 0;
    double importSeconds = 0;
    double openListedSeconds = 0;
    double openIndexedSeconds = 0;
    double fetchMedianUs = 0;
    double queryMedianUs = 0;
};

double median(std::vector<double> values)
{
    if (values.empty())
        return 0;
    std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
    return values[values.size() / 2];
}

std::vector<Take> syntheticTakes(int count, int frames)
{
    SyntheticGestureOptions options;
    options.classes = 40;
    options.minFrames = frames;
    options.maxFrames = frames;
    std::vector<Take> takes;
    takes.reserve(std::size_t(count));
    for (int i = 0; i < count; ++i) {
        Take take = makeSyntheticGesture(i % options.classes, i / options.classes, options);
        take.source = "synthetic/" + take.label + "-" + std::to_string(i / options.classes + 1) + ".csv";
        takes.push_back(std::move(take));
    }
    return takes;
}

bool measure(const QString &location, const std::vector<Take> &takes, StoreFigures *figures)
{
    figures->takes = int(takes.size());
    {
        LibraryStore store;
        QString error;
        if (!store.open(location, &error)) {
            err() << "error: " << error << "\n";
            return false;
        }
        if (!store.list(&error).empty()) {
            err() << "error: " << location << " already holds takes; bench store needs an empty library\n";
            return false;
        }
        QElapsedTimer timer;
        timer.start();
        constexpr std::size_t batch = 64;
        const LibraryLayout layout = LibraryLayout::of(takes.front());
        for (std::size_t i = 0; i < takes.size(); i += batch) {
            const std::vector<Take> part(takes.begin() + std::ptrdiff_t(i),
                                         takes.begin() + std::ptrdiff_t(std::min(takes.size(), i + batch)));
            if (!store.add(part, &error, i == 0 ? &layout : nullptr)) {
                err() << "error: " << error << "\n";
                return false;
            }
        }
        figures->importSeconds = double(timer.nsecsElapsed()) / 1e9;

        std::mt19937 random(7);
        std::uniform_int_distribution<qint64> id(1, qint64(takes.size()));
        std::vector<double> fetches;
        for (int i = 0; i < 200; ++i) {
            timer.restart();
            if (!store.take(id(random), &error)) {
                err() << "error: " << error << "\n";
                return false;
            }
            fetches.push_back(double(timer.nsecsElapsed()) / 1e3);
        }
        figures->fetchMedianUs = median(fetches);
    }

    QElapsedTimer timer;
    timer.start();
    OpenLibrary library(location);
    if (!library.waitOpened())
        return false;
    waitUntil([&] { return !library.session().takes()->isInserting(); });
    figures->openListedSeconds = double(timer.nsecsElapsed()) / 1e9;
    if (!library.waitQueryable())
        return false;
    figures->openIndexedSeconds = double(timer.nsecsElapsed()) / 1e9;

    LibrarySession &session = library.session();
    std::vector<double> queries;
    bool answered = false;
    QObject::connect(&session, &LibrarySession::queryFinished, [&](const QueryOutcome &) { answered = true; });
    for (int i = 0; i < 30; ++i) {
        QueryOptions options;
        options.topK = 5;
        answered = false;
        timer.restart();
        session.query(takes[std::size_t(i * 37) % takes.size()].frames, options);
        waitUntil([&] { return answered; });
        queries.push_back(double(timer.nsecsElapsed()) / 1e3);
    }
    figures->queryMedianUs = median(queries);
    return true;
}

} // namespace

int runStoreBench(const QStringList &arguments)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(
        "Import throughput, opening time, take fetch and query latency of a SQLite file and of a PostgreSQL "
        "database, with the same synthetic glove takes.");
    parser.addHelpOption();
    parser.addOption({"server", "An empty PostgreSQL database to measure (postgresql://user@host:port/db).", "URL"});
    parser.addOption({"takes", "How many takes (default 10000).", "N", "10000"});
    parser.addOption({"frames", "Frames per take (default 60; 22 channels as the Auslan glove).", "N", "60"});
    parser.addOption({"json", "Also write the figures as JSON.", "OUT"});
    parser.process(arguments);
    bool takesOk = false, framesOk = false;
    const int count = parser.value("takes").toInt(&takesOk);
    const int frames = parser.value("frames").toInt(&framesOk);
    if (!takesOk || !framesOk || count < 1 || count > 2'000'000 || frames < 2 || frames > 10'000) {
        err() << "error: --takes must be 1 … 2,000,000 and --frames 2 … 10,000\n";
        return kExitUsage;
    }
    if (!parser.isSet("server") || !isServerLocation(parser.value("server"))) {
        err() << "usage: motiondex-cli bench store --server postgresql://user@host:port/empty_database [--takes N]\n";
        return kExitUsage;
    }
    const std::vector<Take> takes = syntheticTakes(count, frames);
    QTemporaryDir dir;
    std::vector<StoreFigures> rows(2);
    rows[0].backEnd = QStringLiteral("sqlite");
    rows[1].backEnd = QStringLiteral("postgresql");
    if (!measure(dir.filePath(QStringLiteral("bench.motiondex")), takes, &rows[0])
        || !measure(parser.value("server"), takes, &rows[1]))
        return kExitInput;

    out() << QStringLiteral("%1 synthetic takes of %2 frames × 22 channels\n\n").arg(count).arg(frames);
    out() << "back-end     import takes/s   open: listed s   indexed s   fetch µs   query µs\n";
    QJsonArray json;
    for (const StoreFigures &r : rows) {
        const double rate = r.takes / std::max(r.importSeconds, 1e-9);
        out() << QStringLiteral("%1 %2 %3 %4 %5 %6\n")
                     .arg(r.backEnd, -12)
                     .arg(rate, 15, 'f', 0)
                     .arg(r.openListedSeconds, 16, 'f', 2)
                     .arg(r.openIndexedSeconds, 11, 'f', 2)
                     .arg(r.fetchMedianUs, 10, 'f', 0)
                     .arg(r.queryMedianUs, 10, 'f', 0);
        json.append(QJsonObject{{"back_end", r.backEnd},
                                {"takes", r.takes},
                                {"frames", frames},
                                {"import_seconds", r.importSeconds},
                                {"import_takes_per_second", rate},
                                {"open_listed_seconds", r.openListedSeconds},
                                {"open_indexed_seconds", r.openIndexedSeconds},
                                {"fetch_median_us", r.fetchMedianUs},
                                {"query_median_us", r.queryMedianUs}});
    }
    if (parser.isSet("json") && !writeJson(parser.value("json"), json))
        return kExitInput;
    return 0;
}

} // namespace motiondex::cli
