// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

// bench: index build, search modes (exact, tree, scan) and memory, measured in
// one run on one machine, on real libraries and on synthetic ones.
#include "cli_common.h"
#include "input_error.h"
#include "keep_alive.h"
#include "library_derivation.h"
#include "reader_registry.h"
#include "synthetic_motion.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonObject>
#include <QTextStream>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <thread>

namespace motiondex::cli {

namespace {

using Clock = std::chrono::steady_clock;

double microsecondsSince(Clock::time_point start)
{
    return std::chrono::duration<double, std::micro>(Clock::now() - start).count();
}

// Peak resident memory of this process since the last reset, in MiB (Linux).
double peakResidentMiB()
{
    std::ifstream status("/proc/self/status");
    for (std::string line; std::getline(status, line);)
        if (line.rfind("VmHWM:", 0) == 0)
            return std::stod(line.substr(6)) / 1024.0;
    return 0.0;
}

double residentMiB()
{
    std::ifstream status("/proc/self/status");
    for (std::string line; std::getline(status, line);)
        if (line.rfind("VmRSS:", 0) == 0)
            return std::stod(line.substr(6)) / 1024.0;
    return 0.0;
}

double g_benchPeakMiB = 0.0; // the largest peak over every library measured

void resetPeakResident()
{
    g_benchPeakMiB = std::max(g_benchPeakMiB, peakResidentMiB());
    std::ofstream("/proc/self/clear_refs") << "5"; // VmHWM := VmRSS (Linux ≥ 4.0)
}

struct BenchQuery
{
    Eigen::MatrixXd frames;
    std::string label;
    std::optional<std::int64_t> excludeId; // a library take queries the rest (leave-one-out)
    std::string excludeGroup;              // ... and never meets its own recording's windows
};

struct BenchLibrary
{
    QString name;
    std::size_t takes = 0;
    MotionIndex index;
    std::vector<BenchQuery> queries;
    double signaturesS = 0.0; // statistics and signatures of every take
    double buildS = 0.0;      // MotionIndex::build: Z, δ, tree, the exact search's projections, calibration
    double peakMiB = 0.0;     // while preparing and building
};

// Where the takes of a library come from: by position, twice (see deriveIndex).
struct TakeSource
{
    std::size_t count = 0;
    std::function<Eigen::MatrixXd(std::size_t)> frames;
    std::function<std::string(std::size_t)> label;
    std::function<std::string(std::size_t)> group;
};

BenchLibrary prepare(const QString &name, const TakeSource &source, const IndexParams &params,
                     std::vector<BenchQuery> queries)
{
    resetPeakResident();
    BenchLibrary library;
    library.name = name;
    DerivationInput input;
    input.count = source.count;
    input.moments = [&](std::size_t i) { return TakeMoments::of(source.frames(i)); };
    input.id = [](std::size_t i) { return std::int64_t(i); };
    input.label = source.label;
    input.group = source.group;
    DerivationResult derived = deriveIndex(input, params);
    library.signaturesS = (derived.statisticsMs + derived.signaturesMs) / 1000.0;
    library.buildS = derived.buildMs / 1000.0;
    library.index = std::move(derived.index);
    library.takes = library.index.size();
    library.queries = std::move(queries);
    library.peakMiB = peakResidentMiB();
    return library;
}

// Every `step`-th take of a real library queries the others (it and its group excluded).
std::vector<BenchQuery> leaveOneOutQueries(const TakeSource &source, std::size_t count)
{
    std::vector<BenchQuery> queries;
    const std::size_t step = std::max<std::size_t>(1, source.count / std::max<std::size_t>(count, 1));
    for (std::size_t i = step / 2; i < source.count && queries.size() < count; i += step)
        queries.push_back(
            {source.frames(i), source.label(i), std::int64_t(i), source.group ? source.group(i) : std::string()});
    return queries;
}

BenchLibrary realLibrary(const QString &name, std::vector<Take> takes, int window, int hop, const IndexParams &params,
                         std::size_t queryCount)
{
    TakeSource source;
    if (window > 0) {
        // Windows are cut on the fly from their recordings, never all held at once.
        struct Piece
        {
            std::uint32_t take;
            std::uint32_t start;
        };
        auto pieces = std::make_shared<std::vector<Piece>>();
        for (std::size_t t = 0; t < takes.size(); ++t)
            for (const FrameSpan &span : windowSpans(takes[t].frameCount(), window, hop))
                pieces->push_back({std::uint32_t(t), std::uint32_t(span.first)});
        auto shared = std::make_shared<std::vector<Take>>(std::move(takes));
        source.count = pieces->size();
        source.frames = [shared, pieces, window](std::size_t i) {
            const Piece &p = (*pieces)[i];
            return Eigen::MatrixXd((*shared)[p.take].frames.middleRows(p.start, window));
        };
        source.label = [shared, pieces](std::size_t i) { return (*shared)[(*pieces)[i].take].label; };
        source.group = [shared, pieces](std::size_t i) { return (*shared)[(*pieces)[i].take].source; };
    } else {
        auto shared = std::make_shared<std::vector<Take>>(std::move(takes));
        source.count = shared->size();
        source.frames = [shared](std::size_t i) { return (*shared)[i].frames; };
        source.label = [shared](std::size_t i) { return (*shared)[i].label; };
    }
    return prepare(name, source, params, leaveOneOutQueries(source, queryCount));
}

BenchLibrary syntheticLibrary(std::size_t size, int takesPerClass, const IndexParams &params, std::size_t queryCount)
{
    SyntheticGestureOptions options;
    options.classes = int((size + std::size_t(takesPerClass) - 1) / std::size_t(takesPerClass));
    options.takesPerClass = takesPerClass;
    TakeSource source;
    source.count = size;
    // Regenerated on each visit (deterministic): a million takes are never held at once.
    source.frames = [options, takesPerClass](std::size_t t) {
        return makeSyntheticGesture(int(t / std::size_t(takesPerClass)), int(t % std::size_t(takesPerClass)), options)
            .frames;
    };
    source.label = [takesPerClass](std::size_t t) { return syntheticGestureName(int(t / std::size_t(takesPerClass))); };
    // Queries are new repetitions of library classes: not in the library themselves.
    std::vector<BenchQuery> queries;
    std::mt19937_64 random(7);
    std::uniform_int_distribution<int> anyClass(0, options.classes - 1);
    for (std::size_t q = 0; q < queryCount; ++q) {
        const int cls = anyClass(random);
        queries.push_back(
            {makeSyntheticGesture(cls, takesPerClass + int(q), options).frames, syntheticGestureName(cls), {}, {}});
    }
    return prepare(QStringLiteral("synthetic-%1").arg(size), source, params, std::move(queries));
}

struct ModeRow
{
    SearchMode mode = SearchMode::Exact;
    double queryUs = 0.0;         // end to end from the frames: moments, signature, search, top-k
    double fullScanQueryUs = 0.0; // the same with a full scan, in the same run
    double searchUs = 0.0;        // the search alone, from the query's signature
    double fullScanSearchUs = 0.0;
    double signatureUs = 0.0; // moments and signature of a query, what every mode pays
    double psiEvaluatedFraction = 0.0;
    double topkEqualFullScan = 0.0;
    double top1LabelAccuracy = 0.0;
    double meanConsidered = 0.0; // exact: takes whose bound was computed
    double meanRefined = 0.0;    // exact: takes whose bound was refined with the later bounded vectors
};

QueryOptions optionsFor(const MotionIndex &index, const BenchQuery &query, SearchMode mode, int topK)
{
    QueryOptions o;
    o.topK = topK;
    o.mode = mode;
    o.withTrace = false;
    o.withVerdict = false;
    o.excludeId = query.excludeId;
    o.excludeGroup = index.groupId(query.excludeGroup);
    return o;
}

double timeQueries(const BenchLibrary &library, SearchMode mode, int topK)
{
    const auto start = Clock::now();
    for (const BenchQuery &q : library.queries) {
        const QueryResult r = library.index.query(TakeMoments::of(q.frames), optionsFor(library.index, q, mode, topK));
        keepAlive(r);
    }
    return microsecondsSince(start) / double(std::max<std::size_t>(1, library.queries.size()));
}

// The search alone: the query's signature is computed beforehand.
double timeSearches(const BenchLibrary &library, const std::vector<PsiProfile> &profiles, SearchMode mode, int topK)
{
    const auto start = Clock::now();
    for (std::size_t i = 0; i < profiles.size(); ++i)
        keepAlive(library.index.query(profiles[i], optionsFor(library.index, library.queries[i], mode, topK)));
    return microsecondsSince(start) / double(std::max<std::size_t>(1, profiles.size()));
}

double timeSignatures(const BenchLibrary &library)
{
    const auto start = Clock::now();
    for (const BenchQuery &q : library.queries)
        keepAlive(library.index.describe(TakeMoments::of(q.frames)));
    return microsecondsSince(start) / double(std::max<std::size_t>(1, library.queries.size()));
}

std::vector<ModeRow> measureModes(const BenchLibrary &library, const std::vector<SearchMode> &modes, int topK)
{
    // Answers first (untimed), so that equality with the full scan is checked for every query.
    std::vector<std::vector<Match>> scans;
    std::vector<PsiProfile> profiles;
    for (const BenchQuery &q : library.queries) {
        profiles.push_back(library.index.describe(TakeMoments::of(q.frames)));
        scans.push_back(
            library.index.query(profiles.back(), optionsFor(library.index, q, SearchMode::Scan, topK)).matches);
    }
    const double scanUs = timeQueries(library, SearchMode::Scan, topK);
    const double scanSearchUs = timeSearches(library, profiles, SearchMode::Scan, topK);
    const double signatureUs = timeSignatures(library);
    std::vector<ModeRow> rows;
    for (SearchMode mode : modes) {
        ModeRow row;
        row.mode = mode;
        for (std::size_t i = 0; i < library.queries.size(); ++i) {
            const QueryResult r = library.index.query(profiles[i],
                                                      optionsFor(library.index, library.queries[i], mode, topK));
            bool equal = r.matches.size() == scans[i].size();
            for (std::size_t j = 0; equal && j < r.matches.size(); ++j)
                equal = r.matches[j].id == scans[i][j].id;
            row.topkEqualFullScan += equal ? 1.0 : 0.0;
            row.psiEvaluatedFraction += double(r.search.psiEvaluated) / double(std::max<std::size_t>(1, library.takes));
            row.meanConsidered += double(r.search.considered);
            row.meanRefined += double(r.search.refined);
            row.top1LabelAccuracy += !r.matches.empty() && r.matches.front().label == library.queries[i].label ? 1.0
                                                                                                               : 0.0;
        }
        const double n = double(std::max<std::size_t>(1, library.queries.size()));
        row.topkEqualFullScan /= n;
        row.psiEvaluatedFraction /= n;
        row.meanConsidered /= n;
        row.meanRefined /= n;
        row.top1LabelAccuracy /= n;
        row.queryUs = mode == SearchMode::Scan ? scanUs : timeQueries(library, mode, topK);
        row.fullScanQueryUs = scanUs;
        row.searchUs = mode == SearchMode::Scan ? scanSearchUs : timeSearches(library, profiles, mode, topK);
        row.fullScanSearchUs = scanSearchUs;
        row.signatureUs = signatureUs;
        rows.push_back(row);
    }
    return rows;
}

// The paper's search time: one root-to-leaf descent, repeated until the clock sees it.
double treeSearchNs(const BenchLibrary &library)
{
    std::vector<Eigen::VectorXd> features;
    for (const BenchQuery &q : library.queries)
        features.push_back(library.index.featureOf(library.index.describe(TakeMoments::of(q.frames))));
    if (features.empty())
        return 0.0;
    std::size_t sink = 0, rounds = 0;
    double elapsed = 0;
    const auto start = Clock::now();
    do {
        for (const auto &f : features)
            sink += library.index.treeSearch(f);
        ++rounds;
        elapsed = microsecondsSince(start);
    } while (elapsed < 50000.0);
    keepAlive(sink);
    return 1000.0 * elapsed / double(rounds * features.size());
}

QJsonObject toJson(const BenchLibrary &library, const ModeRow &row, const IndexParams &params, int topK,
                   double searchNs)
{
    const IndexStats stats = library.index.stats();
    QJsonObject o;
    o["library"] = library.name;
    o["library_takes"] = qint64(library.takes);
    o["queries"] = qint64(library.queries.size());
    o["search"] = QString::fromUtf8(searchModeName(row.mode));
    o["normalise"] = QString::fromUtf8(normalisationName(library.index.params().normalisation));
    o["top_k"] = topK;
    o["levels"] = stats.levels;
    o["epsilon"] = params.epsilon;
    o["query_us"] = row.queryUs;
    o["full_scan_query_us"] = row.fullScanQueryUs;
    o["speedup_over_full_scan"] = row.queryUs > 0 ? row.fullScanQueryUs / row.queryUs : 0.0;
    o["signature_us"] = row.signatureUs;
    o["search_us"] = row.searchUs;
    o["full_scan_search_us"] = row.fullScanSearchUs;
    o["search_speedup_over_full_scan"] = row.searchUs > 0 ? row.fullScanSearchUs / row.searchUs : 0.0;
    o["psi_evaluated_fraction"] = row.psiEvaluatedFraction;
    o["topk_equal_full_scan"] = row.topkEqualFullScan;
    o["top1_label_accuracy"] = row.top1LabelAccuracy;
    o["mean_bounds_computed"] = row.meanConsidered;
    o["mean_bounds_refined"] = row.meanRefined;
    o["tree_search_ns"] = searchNs;
    o["signatures_s"] = library.signaturesS;
    o["build_s"] = library.buildS;
    o["insert_us_per_take"] = 1000.0 * stats.insertMs / double(std::max<std::size_t>(1, library.takes));
    o["calibration_ms"] = stats.calibrationMs;
    o["exact_index_ms"] = stats.exactIndexMs;
    o["peak_rss_mib"] = library.peakMiB;
    o["materialised_levels"] = stats.materialisedLevels;
    o["tree_bytes_per_take"] = double(stats.treeBytes) / double(std::max<std::size_t>(1, library.takes));
    o["exact_index_bytes_per_take"] = double(stats.exactIndexBytes) / double(std::max<std::size_t>(1, library.takes));
    o["signature_bytes_per_take"] = double(stats.signatureBytes) / double(std::max<std::size_t>(1, library.takes));
    o["mean_replication"] = stats.meanReplication;
    return o;
}

// Load throughput of each reader on the shared recordings (MB/s and frames/s per format).
QJsonArray measureFormats(const QString &dataRoot)
{
    struct FormatSet
    {
        const char *name;
        const char *folder;
        const char *extension;
    };
    const FormatSet sets[] = {
        {"Auslan .tsd (delimited text)", "auslan-hq", ".tsd"},
        {"HuGaDB .txt (delimited text)", "hugadb", ".txt"},
        {"BVH (Bandai-Namco)", "bandai-namco-ds2", ".bvh"},
        {"ASF/AMC (HDM05)", "hdm05", ".amc"},
        {"C3D", "c3d", ".c3d"},
    };
    out() << QStringLiteral("\n%1 %2 %3 %4 %5 %6\n")
                 .arg("format", -30)
                 .arg("files", 6)
                 .arg("MB", 8)
                 .arg("frames", 9)
                 .arg("MB/s", 8)
                 .arg("frames/s", 10);
    QJsonArray rows;
    for (const FormatSet &set : sets) {
        const std::filesystem::path folder = std::filesystem::path(dataRoot.toStdString()) / set.folder;
        std::error_code ec;
        if (!std::filesystem::is_directory(folder, ec))
            continue;
        std::vector<std::filesystem::path> files;
        for (auto it = std::filesystem::recursive_directory_iterator(folder, ec);
             !ec && it != std::filesystem::recursive_directory_iterator(); it.increment(ec)) {
            std::string ext = it->path().extension().string();
            std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
            if (it->is_regular_file() && ext == set.extension)
                files.push_back(it->path());
        }
        double bytes = 0, frames = 0, seconds = 0;
        int read = 0;
        for (const auto &file : files) {
            const auto start = Clock::now();
            try {
                const Take take = ReaderRegistry::instance().read(file);
                seconds += microsecondsSince(start) / 1e6;
                bytes += double(std::filesystem::file_size(file));
                frames += double(take.frameCount());
                ++read;
            } catch (const InputError &) {
                // Damaged samples (and HuGaDB's ReadMe.txt) are not load throughput.
            }
        }
        if (read == 0 || seconds <= 0)
            continue;
        out() << QStringLiteral("%1 %2 %3 %4 %5 %6\n")
                     .arg(set.name, -30)
                     .arg(read, 6)
                     .arg(bytes / 1e6, 8, 'f', 1)
                     .arg(qint64(frames), 9)
                     .arg(bytes / 1e6 / seconds, 8, 'f', 1)
                     .arg(frames / seconds, 10, 'f', 0);
        QJsonObject o;
        o["format"] = QString::fromUtf8(set.name);
        o["files"] = read;
        o["bytes"] = bytes;
        o["frames"] = frames;
        o["mb_per_s"] = bytes / 1e6 / seconds;
        o["frames_per_s"] = frames / seconds;
        rows.append(o);
    }
    out().flush();
    return rows;
}

} // namespace

int runBench(const QStringList &arguments)
{
    QCommandLineParser parser;
    addIndexOptions(parser, false);
    addLoadOptions(parser);
    parser.addOption(
        {"library", "A real library: every take file under DIR (instead of the default Auslan one).", "DIR"});
    parser.addOption({"window", "Cut each recording of --library into windows of N frames (HuGaDB walks).", "N"});
    parser.addOption({"hop", "Frames between window starts [the window length].", "H"});
    parser.addOption({"auslan", "Folder of the Auslan takes [../shared/data/auslan-hq]; 'none' skips them.", "DIR",
                      QDir(QStringLiteral(MOTIONDEX_SHARED_DATA)).filePath("auslan-hq")});
    parser.addOption(
        {"sizes", "Synthetic library sizes; 0 for none [1000,10000,100000].", "N,N,...", "1000,10000,100000"});
    parser.addOption({"takes-per-class", "Synthetic repetitions per class [10].", "N", "10"});
    parser.addOption({"queries", "Query takes per library [200].", "N", "200"});
    parser.addOption({"top", "k of the top-k query [10].", "K", "10"});
    parser.addOption(
        {"modes", "Search modes to measure, each against a full scan [exact,tree,scan].", "LIST", "exact,tree,scan"});
    parser.addOption({"json", "Also write one JSON object per library and mode to FILE.", "FILE"});
    parser.addOption({"formats", "Also measure each reader's load throughput on the shared recordings."});
    parser.addOption({"formats-json", "Write the load throughput rows to FILE (implies --formats).", "FILE"});
    if (!parseSubcommand(parser, arguments, "Measures index build, search modes against a full scan, and memory."))
        return parser.isSet("help") ? 0 : 2;
    const auto params = indexParamsFrom(parser);
    const auto load = loadOptionsFrom(parser);
    const auto perClass = intList(parser.value("takes-per-class"), "takes-per-class");
    const auto queries = intList(parser.value("queries"), "queries");
    const auto top = intList(parser.value("top"), "top");
    if (!params || !load || !perClass || !queries || !top)
        return 2;
    std::vector<int> sizes;
    if (parser.value("sizes") != "0") {
        const auto list = intList(parser.value("sizes"), "sizes");
        if (!list)
            return 2;
        sizes = *list;
    }
    std::vector<SearchMode> modes;
    for (const QString &name : parser.value("modes").split(',', Qt::SkipEmptyParts)) {
        const auto mode = parseSearchMode(name.trimmed().toStdString());
        if (!mode) {
            err() << "error: --modes lists exact, tree and scan, got '" << name << "'\n";
            return 2;
        }
        modes.push_back(*mode);
    }
    const auto cut = windowCutFrom(parser);
    if (!cut)
        return 2;
    const auto [window, hop] = *cut;
    const int topK = top->front();

    out() << "normalise "
          << (parser.isSet("normalise") ? QString::fromUtf8(normalisationName(params->normalisation))
                                        : QStringLiteral("by kind (none for body capture, else centred)"))
          << ", top-" << topK << ", " << QString::fromStdString(std::to_string(std::thread::hardware_concurrency()))
          << " threads for signatures\n";
    // query-µs is end to end (moments, signature, search); search-µs the search alone; sig-µs
    // the signature every mode pays; speedups are against the full scan in the same run.
    out() << QStringLiteral("%1 %2 %3 %4 %5 %6 %7 %8 %9 %10 %11 %12 %13 %14 %15 %16 %17\n")
                 .arg("library", -22)
                 .arg("takes", 8)
                 .arg("mode", 6)
                 .arg("sig-s", 6)
                 .arg("build-s", 7)
                 .arg("query-µs", 9)
                 .arg("scan-µs", 9)
                 .arg("speedup", 8)
                 .arg("sig-µs", 7)
                 .arg("search-µs", 10)
                 .arg("scan-search-µs", 15)
                 .arg("search-x", 9)
                 .arg("psi%", 7)
                 .arg("=scan%", 7)
                 .arg("top1%", 6)
                 .arg("peak-MiB", 9)
                 .arg("tree-ns", 8);
    out().flush();
    QJsonArray rows;
    auto report = [&](const BenchLibrary &library) {
        const double searchNs = treeSearchNs(library);
        for (const ModeRow &row : measureModes(library, modes, topK)) {
            out() << QStringLiteral("%1 %2 %3 %4 %5 %6 %7 %8 %9 %10 %11 %12 %13 %14 %15 %16 %17\n")
                         .arg(library.name, -22)
                         .arg(qulonglong(library.takes), 8)
                         .arg(QString::fromUtf8(searchModeName(row.mode)), 6)
                         .arg(library.signaturesS, 6, 'f', 1)
                         .arg(library.buildS, 7, 'f', 2)
                         .arg(row.queryUs, 9, 'f', 1)
                         .arg(row.fullScanQueryUs, 9, 'f', 1)
                         .arg(row.queryUs > 0 ? row.fullScanQueryUs / row.queryUs : 0.0, 8, 'f', 1)
                         .arg(row.signatureUs, 7, 'f', 1)
                         .arg(row.searchUs, 10, 'f', 1)
                         .arg(row.fullScanSearchUs, 15, 'f', 1)
                         .arg(row.searchUs > 0 ? row.fullScanSearchUs / row.searchUs : 0.0, 9, 'f', 1)
                         .arg(100 * row.psiEvaluatedFraction, 7, 'f', 3)
                         .arg(100 * row.topkEqualFullScan, 7, 'f', 1)
                         .arg(100 * row.top1LabelAccuracy, 6, 'f', 1)
                         .arg(library.peakMiB, 9, 'f', 0)
                         .arg(searchNs, 8, 'f', 0);
            out().flush();
            rows.append(toJson(library, row, *params, topK, searchNs));
        }
    };

    try {
        if (parser.isSet("library")) {
            LoadedLibrary loaded = loadLibraryReporting(parser.value("library"), *load);
            if (loaded.takes.empty()) {
                err() << "error: " << parser.value("library") << " holds no readable takes\n";
                return 1;
            }
            QString name = QFileInfo(parser.value("library")).fileName();
            if (window > 0)
                name += QStringLiteral("-w%1h%2").arg(window).arg(hop);
            IndexParams realParams = *params;
            chooseNormalisation(parser, realParams, loaded.takes);
            report(realLibrary(name, std::move(loaded.takes), window, hop, realParams, std::size_t(queries->front())));
        } else if (parser.value("auslan") != "none") {
            const QString auslan = parser.value("auslan");
            if (QDir(auslan).exists()) {
                LoadOptions auslanLoad = *load;
                auslanLoad.labelAliases["her"] = "his_hers";
                LoadedLibrary loaded = loadLibraryReporting(auslan, auslanLoad);
                if (!loaded.takes.empty())
                    report(realLibrary("auslan-hq", std::move(loaded.takes), 0, 0, *params,
                                       std::size_t(queries->front())));
            } else {
                err() << "note: no Auslan takes at " << auslan << "; measuring synthetic libraries only\n";
            }
        }
        for (int size : sizes)
            report(syntheticLibrary(std::size_t(size), perClass->front(), *params, std::size_t(queries->front())));
    } catch (const std::invalid_argument &error) {
        err() << "error: " << error.what() << "\n";
        return 1;
    }
    out() << QStringLiteral("peak resident memory of the whole bench: %1 MiB (now %2 MiB)\n")
                 .arg(std::max(g_benchPeakMiB, peakResidentMiB()), 0, 'f', 0)
                 .arg(residentMiB(), 0, 'f', 0);

    if (parser.isSet("json") && !writeJson(parser.value("json"), rows))
        return 1;
    if (parser.isSet("formats") || parser.isSet("formats-json")) {
        const QJsonArray formats = measureFormats(QStringLiteral(MOTIONDEX_SHARED_DATA));
        if (parser.isSet("formats-json") && !writeJson(parser.value("formats-json"), formats))
            return 1;
    }
    return 0;
}

} // namespace motiondex::cli
