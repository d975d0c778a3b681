// eval DIR: the section-6 experiment (every take queries the whole library).
#include "cli_common.h"
#include "channel_normalisation.h"
#include "evaluation.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTextStream>

#include <algorithm>
#include <filesystem>
#include <set>

namespace motiondex::cli {

static QJsonObject toJson(const EvaluationRow &row, const IndexParams &params, double featuresUs, int labels)
{
    QJsonObject o;
    o["levels"] = row.levels;
    o["epsilon"] = row.epsilon;
    o["delta_estimator"] = params.delta.estimator == DeltaEstimator::LargestSpread
                               ? QStringLiteral("max")
                               : QStringLiteral("quantile:%1").arg(params.delta.quantile);
    o["max_entries"] = params.maxEntriesPerNode;
    o["k"] = params.psiK;
    o["takes"] = qint64(row.takes);
    o["queries"] = qint64(row.queries);
    o["labels"] = labels;
    o["pruning_rate"] = row.pruningRate;
    o["recall"] = row.recall;
    o["full_recall_share"] = row.fullRecallShare;
    o["mean_candidates"] = row.meanCandidates;
    o["top1_indexed"] = row.top1Indexed;
    o["top1_full_scan"] = row.top1FullScan;
    o["full_scan_top1_kept"] = row.fullScanTop1Kept;
    o["search_us"] = row.searchUs;
    o["insert_us"] = row.insertUs;
    o["features_us"] = featuresUs;
    QJsonArray entries, delta;
    for (int e : row.index.entriesPerLevel)
        entries.append(e);
    for (double d : row.index.delta)
        delta.append(d);
    o["entries_per_level"] = entries;
    o["delta"] = delta;
    o["tree_materialised"] = row.index.treeMaterialised;
    o["materialised_levels"] = row.index.materialisedLevels;
    o["tree_leaves"] = qint64(row.index.treeLeaves);
    o["tree_leaf_slots"] = qint64(row.index.treeLeafSlots);
    o["mean_replication"] = row.index.meanReplication;
    o["max_full_tree_replication"] = qint64(row.index.maxReplication); // leaves of the paper's full tree
    o["index_bytes"] = qint64(row.index.treeBytes);
    return o;
}

int runEval(const QStringList &arguments)
{
    QCommandLineParser parser;
    parser.addPositionalArgument("DIR", "Folder of takes (searched recursively).");
    addIndexOptions(parser, true);
    addLoadOptions(parser);
    parser.addOption({"json", "Also write the rows as a JSON array to FILE.", "FILE"});
    parser.addOption({"window", "Cut each recording into takes of N frames (long walks such as HuGaDB); windows of "
                                "one recording never count as relevant or irrelevant for each other.",
                      "N"});
    parser.addOption({"hop", "Frames between window starts [the window length].", "H"});
    parser.addOption({"holdout", "Takes in folders named NAME only query; the others form the library (and give Z "
                                 "and δ), e.g. --holdout tctodd6.",
                      "NAME"});
    parser.addOption({"normalise", "none (the paper: raw values) or channels (standardise each channel with the "
                                   "library's mean and spread before the SVDs) [none].",
                      "none|channels", "none"});
    if (!parseSubcommand(parser, arguments,
                         "Runs the paper's section-6 experiment: every take queries the library of all takes "
                         "(itself excluded from the counts)."))
        return parser.isSet("help") ? 0 : 2;
    if (parser.positionalArguments().size() != 1) {
        err() << "error: eval takes exactly one DIR\n\n" << parser.helpText();
        return 2;
    }
    auto params = indexParamsFrom(parser);
    const auto load = loadOptionsFrom(parser);
    const auto levelsList = intList(parser.value("levels"), "levels");
    const auto epsilonList = doubleList(parser.value("epsilon"), "epsilon");
    if (!params || !load || !levelsList || !epsilonList)
        return 2;

    LoadedLibrary library = loadLibraryReporting(parser.positionalArguments().front(), *load);
    std::vector<std::string> groups;
    if (parser.isSet("window")) {
        const auto window = intList(parser.value("window"), "window");
        const auto hop = intList(parser.isSet("hop") ? parser.value("hop") : parser.value("window"), "hop");
        if (!window || !hop || window->front() < 2)
            return 2;
        std::vector<Take> windows;
        for (const Take &take : library.takes) {
            for (Take &piece : cutIntoWindows(take, window->front(), hop->front())) {
                groups.push_back(take.source);
                windows.push_back(std::move(piece));
            }
        }
        out() << "windows: " << windows.size() << " of " << window->front() << " frames every " << hop->front()
              << " from " << library.takes.size() << " recordings\n";
        library.takes = std::move(windows);
    }
    const QString normalise = parser.value("normalise");
    if (normalise != "none" && normalise != "channels") {
        err() << "error: --normalise is none or channels, got '" << normalise << "'\n";
        return 2;
    }
    if (normalise == "channels" && !library.takes.empty()) {
        const auto normalisation = ChannelNormalisation::fit(library.takes);
        for (Take &take : library.takes)
            take.frames = normalisation.apply(take.frames);
    }
    if (library.takes.size() < 2) {
        err() << "error: " << parser.positionalArguments().front() << " holds " << library.takes.size()
              << " readable take(s); the experiment needs at least two\n";
        return 1;
    }
    std::vector<char> heldOut;
    if (parser.isSet("holdout")) {
        const std::string folder = parser.value("holdout").toStdString();
        for (const Take &take : library.takes) {
            const std::string source = take.source.substr(0, take.source.find(" [frames "));
            heldOut.push_back(std::filesystem::path(source).parent_path().filename() == folder);
        }
        const auto held = std::count(heldOut.begin(), heldOut.end(), char(1));
        if (held == 0 || held == std::ptrdiff_t(heldOut.size())) {
            err() << "error: --holdout " << parser.value("holdout") << " holds " << held << " of "
                  << heldOut.size() << " takes; it must hold some but not all\n";
            return 1;
        }
    }
    const Evaluation evaluation(library.takes, params->psiK, groups, heldOut);
    std::set<std::string> labelSet;
    for (const Take &take : library.takes)
        labelSet.insert(take.label);
    const int labelCount = int(labelSet.size());
    out() << "takes: " << evaluation.takeCount() << " (library " << evaluation.takeCount() - (heldOut.empty() ? 0 : evaluation.queryCount())
          << ", queries " << evaluation.queryCount() << ")   skipped files: " << library.failures.size()
          << "   labels: " << labelCount << "   attributes: " << library.takes.front().attributeCount()
          << "   features: " << QString::number(evaluation.featureMicrosecondsPerTake(), 'f', 1) << " µs/take\n\n";
    out() << QStringLiteral("%1 %2 %3 %4 %5 %6 %7 %8 %9 %10 %11 %12\n")
                 .arg("levels", 6).arg("ε", 5).arg("prune%", 7).arg("recall%", 8).arg("full-rec%", 9)
                 .arg("cands", 7).arg("top1-idx%", 9).arg("top1-all%", 9).arg("kept%", 6).arg("search-µs", 9)
                 .arg("insert-µs", 9).arg("entries/level", 14);

    QJsonArray rows;
    for (int levels : *levelsList) {
        for (double epsilon : *epsilonList) {
            IndexParams p = *params;
            p.levels = levels;
            p.epsilon = epsilon;
            const EvaluationRow row = evaluation.run(p);
            QStringList entries;
            for (int e : row.index.entriesPerLevel)
                entries << QString::number(e);
            out() << QStringLiteral("%1 %2 %3 %4 %5 %6 %7 %8 %9 %10 %11   %12\n")
                         .arg(row.levels, 6)
                         .arg(row.epsilon, 5, 'f', 2)
                         .arg(100 * row.pruningRate, 7, 'f', 2)
                         .arg(100 * row.recall, 8, 'f', 2)
                         .arg(100 * row.fullRecallShare, 9, 'f', 1)
                         .arg(row.meanCandidates, 7, 'f', 1)
                         .arg(100 * row.top1Indexed, 9, 'f', 1)
                         .arg(100 * row.top1FullScan, 9, 'f', 1)
                         .arg(100 * row.fullScanTop1Kept, 6, 'f', 1)
                         .arg(row.searchUs, 9, 'f', 3)
                         .arg(row.insertUs, 9, 'f', 2)
                         .arg(entries.join(','));
            out().flush();
            rows.append(toJson(row, p, evaluation.featureMicrosecondsPerTake(), labelCount));
        }
    }
    if (parser.isSet("json") && !writeJson(parser.value("json"), rows))
        return 1;
    return 0;
}

} // namespace motiondex::cli
