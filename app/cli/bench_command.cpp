// bench: search, insertion, features and top-k against a full Psi scan, measured
// in one run on one machine, on the Auslan takes and on synthetic libraries.
#include "cli_common.h"
#include "input_error.h"
#include "reader_registry.h"
#include "keep_alive.h"
#include "synthetic_motion.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTextStream>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <random>

namespace motiondex::cli {

namespace {

using Clock = std::chrono::steady_clock;

double microsecondsSince(Clock::time_point start)
{
    return std::chrono::duration<double, std::micro>(Clock::now() - start).count();
}

struct BenchLibrary
{
    QString name;
    std::vector<MotionIndex::Input> inputs;
    std::vector<Eigen::MatrixXd> queries; // frames of the query takes
    double signatureUs = 0.0;             // per take
};

struct BenchRow
{
    QString name;
    std::size_t takes = 0;
    double searchNs = 0, insertUs = 0, featuresUs = 0, topkUs = 0, fullScanUs = 0;
    double meanCandidates = 0;
    IndexStats stats;
};

BenchLibrary realLibrary(const QString &name, const std::vector<Take> &takes, std::size_t queryCount)
{
    BenchLibrary library;
    library.name = name;
    const auto start = Clock::now();
    for (std::size_t t = 0; t < takes.size(); ++t)
        library.inputs.push_back({std::int64_t(t), takes[t].label, computeSignature(takes[t].frames)});
    library.signatureUs = microsecondsSince(start) / double(takes.size());
    const std::size_t step = std::max<std::size_t>(1, takes.size() / queryCount);
    for (std::size_t t = 0; t < takes.size() && library.queries.size() < queryCount; t += step)
        library.queries.push_back(takes[t].frames);
    return library;
}

BenchLibrary syntheticLibrary(std::size_t size, int takesPerClass, std::size_t queryCount)
{
    SyntheticGestureOptions options;
    options.classes = int((size + std::size_t(takesPerClass) - 1) / std::size_t(takesPerClass));
    options.takesPerClass = takesPerClass;
    BenchLibrary library;
    library.name = QStringLiteral("synthetic-%1").arg(size);
    double signatureUs = 0.0;
    for (std::size_t t = 0; t < size; ++t) {
        const int cls = int(t / std::size_t(takesPerClass));
        const Take take = makeSyntheticGesture(cls, int(t % std::size_t(takesPerClass)), options);
        const auto start = Clock::now();
        library.inputs.push_back({std::int64_t(t), take.label, computeSignature(take.frames)});
        signatureUs += microsecondsSince(start);
    }
    library.signatureUs = signatureUs / double(size);
    // Queries are new repetitions of library classes: not in the library themselves.
    std::mt19937_64 random(7);
    std::uniform_int_distribution<int> anyClass(0, options.classes - 1);
    for (std::size_t q = 0; q < queryCount; ++q)
        library.queries.push_back(makeSyntheticGesture(anyClass(random), takesPerClass + int(q), options).frames);
    return library;
}

BenchRow measure(const BenchLibrary &library, const IndexParams &params, int topK)
{
    BenchRow row;
    row.name = library.name;
    row.takes = library.inputs.size();
    const MotionIndex index = MotionIndex::build(library.inputs, params);
    row.stats = index.stats();
    row.insertUs = 1000.0 * row.stats.insertMs / double(row.takes);

    std::vector<MotionSignature> signatures;
    std::vector<Eigen::VectorXd> features;
    for (const auto &frames : library.queries)
        signatures.push_back(computeSignature(frames));
    auto start = Clock::now();
    for (const auto &s : signatures)
        features.push_back(index.featureOf(s));
    row.featuresUs = library.signatureUs + microsecondsSince(start) / double(signatures.size());

    // The tree descent alone, repeated until the clock can see it.
    std::size_t sink = 0;
    std::size_t rounds = 0;
    double elapsed = 0;
    start = Clock::now();
    do {
        for (const auto &f : features)
            sink += index.treeSearch(f);
        ++rounds;
        elapsed = microsecondsSince(start);
    } while (elapsed < 50000.0);
    keepAlive(sink);
    row.searchNs = 1000.0 * elapsed / double(rounds * features.size());

    // End to end from the query's frames: signature, features, tree, Psi on the
    // candidates, top-k — against the same signature plus Psi on every take.
    std::size_t candidates = 0;
    start = Clock::now();
    for (const auto &frames : library.queries) {
        const QueryResult result = index.query(computeSignature(frames), topK, false);
        candidates += result.candidateCount;
        keepAlive(result);
    }
    row.topkUs = microsecondsSince(start) / double(library.queries.size());
    row.meanCandidates = double(candidates) / double(library.queries.size());
    start = Clock::now();
    for (const auto &frames : library.queries) {
        const auto matches = index.fullScan(computeSignature(frames), topK);
        keepAlive(matches);
    }
    row.fullScanUs = microsecondsSince(start) / double(library.queries.size());
    return row;
}

QJsonObject toJson(const BenchRow &row, const IndexParams &params)
{
    QJsonObject o;
    o["library"] = row.name;
    o["library_takes"] = qint64(row.takes);
    o["levels"] = row.stats.levels;
    o["epsilon"] = params.epsilon;
    o["search_ns_per_query"] = row.searchNs;
    o["insert_us_per_take"] = row.insertUs;
    o["features_us_per_take"] = row.featuresUs;
    o["topk_query_us"] = row.topkUs;
    o["full_scan_query_us"] = row.fullScanUs;
    o["topk_speedup"] = row.fullScanUs / row.topkUs;
    o["mean_candidates"] = row.meanCandidates;
    o["materialised_levels"] = row.stats.materialisedLevels;
    o["tree_buckets"] = qint64(row.stats.treeLeaves);
    o["index_bytes"] = qint64(row.stats.treeBytes);
    o["index_bytes_per_take"] = double(row.stats.treeBytes) / double(row.takes);
    o["signature_bytes"] = qint64(row.stats.signatureBytes);
    o["mean_replication"] = row.stats.meanReplication;
    return o;
}

// Load throughput of each reader on the shared recordings (issue: MB/s and frames/s per format).
QJsonArray measureFormats(const QString &dataRoot)
{
    struct FormatSet { const char *name; const char *folder; const char *extension; };
    const FormatSet sets[] = {
        {"Auslan .tsd (delimited text)", "auslan-hq", ".tsd"},
        {"HuGaDB .txt (delimited text)", "hugadb", ".txt"},
        {"BVH (Bandai-Namco)", "bandai-namco-ds2", ".bvh"},
        {"ASF/AMC (HDM05)", "hdm05", ".amc"},
        {"C3D", "c3d", ".c3d"},
    };
    out() << QStringLiteral("\n%1 %2 %3 %4 %5 %6\n").arg("format", -30).arg("files", 6).arg("MB", 8).arg("frames", 9)
                 .arg("MB/s", 8).arg("frames/s", 10);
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
    parser.addOption({"auslan", "Folder of the Auslan takes [../shared/data/auslan-hq]; 'none' skips them.", "DIR",
                      QDir(QStringLiteral(MOTIONDEX_SHARED_DATA)).filePath("auslan-hq")});
    parser.addOption({"sizes", "Synthetic library sizes [1000,10000,100000].", "N,N,...", "1000,10000,100000"});
    parser.addOption({"takes-per-class", "Synthetic repetitions per class [10].", "N", "10"});
    parser.addOption({"queries", "Query takes per library [200].", "N", "200"});
    parser.addOption({"top", "k of the top-k query [10].", "K", "10"});
    parser.addOption({"json", "Also write one JSON object per library to FILE.", "FILE"});
    parser.addOption({"formats", "Also measure each reader's load throughput on the shared recordings."});
    parser.addOption({"formats-json", "Write the load throughput rows to FILE (implies --formats).", "FILE"});
    if (!parseSubcommand(parser, arguments, "Measures search, insertion, feature extraction and top-k queries."))
        return parser.isSet("help") ? 0 : 2;
    const auto params = indexParamsFrom(parser);
    const auto sizes = intList(parser.value("sizes"), "sizes");
    const auto perClass = intList(parser.value("takes-per-class"), "takes-per-class");
    const auto queries = intList(parser.value("queries"), "queries");
    const auto top = intList(parser.value("top"), "top");
    if (!params || !sizes || !perClass || !queries || !top)
        return 2;

    out() << QStringLiteral("%1 %2 %3 %4 %5 %6 %7 %8 %9 %10  node-levels\n")
                 .arg("library", -18).arg("takes", 7).arg("search-ns", 10).arg("insert-µs", 10).arg("features-µs", 11)
                 .arg("topk-µs", 9).arg("scan-µs", 9).arg("speedup", 8).arg("cands", 8).arg("index-bytes/take", 17);
    out().flush();
    QJsonArray rows;
    auto report = [&](const BenchLibrary &library) {
        const BenchRow row = measure(library, *params, top->front());
        out() << QStringLiteral("%1 %2 %3 %4 %5 %6 %7 %8 %9 %10%11\n")
                     .arg(row.name, -18)
                     .arg(qulonglong(row.takes), 7)
                     .arg(row.searchNs, 10, 'f', 1)
                     .arg(row.insertUs, 10, 'f', 2)
                     .arg(row.featuresUs, 11, 'f', 2)
                     .arg(row.topkUs, 9, 'f', 1)
                     .arg(row.fullScanUs, 9, 'f', 1)
                     .arg(row.fullScanUs / row.topkUs, 8, 'f', 1)
                     .arg(row.meanCandidates, 8, 'f', 1)
                     .arg(double(row.stats.treeBytes) / double(row.takes), 17, 'f', 1)
                     .arg(QStringLiteral("  %1/%2").arg(row.stats.materialisedLevels).arg(row.stats.levels));
        out().flush();
        rows.append(toJson(row, *params));
    };

    const QString auslan = parser.value("auslan");
    if (auslan != "none") {
        if (QDir(auslan).exists()) {
            LoadOptions load;
            load.labelAliases["her"] = "his_hers";
            const LoadedLibrary library = loadLibraryReporting(auslan, load);
            if (!library.takes.empty())
                report(realLibrary("auslan-hq", library.takes, std::size_t(queries->front())));
        } else {
            err() << "note: no Auslan takes at " << auslan << "; measuring synthetic libraries only\n";
        }
    }
    for (int size : *sizes)
        report(syntheticLibrary(std::size_t(size), perClass->front(), std::size_t(queries->front())));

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
