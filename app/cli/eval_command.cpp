// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

// eval DIR: the section-6 experiment (every take queries the whole library).
#include "cli_common.h"
#include "evaluation.h"
#include "recall_tuning.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <QTextStream>

#include <algorithm>
#include <filesystem>
#include <set>

namespace motiondex::cli {

static QJsonObject toJson(const EvaluationRow &row, const IndexParams &params, double featuresUs, int labels,
                          const QStringList &excluded, const QString &calibrationGroup)
{
    QJsonObject o;
    o["search"] = QString::fromUtf8(searchModeName(row.search));
    o["normalise"] = QString::fromUtf8(normalisationName(row.normalisation));
    o["top_k"] = row.topK;
    o["skipped"] = qint64(row.skipped);
    o["topk_equal_full_scan"] = row.topkEqualFullScan;
    o["psi_evaluated_fraction"] = row.psiEvaluatedFraction;
    o["query_us"] = row.queryUs;
    o["full_scan_query_us"] = row.fullScanQueryUs;
    o["top1_label_accuracy"] = row.top1LabelAccuracy;
    o["enrolled_queries"] = qint64(row.enrolledQueries);
    o["unknown_queries"] = qint64(row.unknownQueries);
    o["excluded_labels"] = QJsonArray::fromStringList(excluded);
    o["verdict_score"] = QString::fromUtf8(verdictScoreName(params.verdict.score));
    o["verdict_far"] = params.verdict.falseAcceptRate;
    o["calibration_group"] = calibrationGroup;
    o["verdict_accepted_correct"] = row.verdictAcceptedCorrect;
    o["verdict_accepted_wrong"] = row.verdictAcceptedWrong;
    o["verdict_uncertain"] = row.verdictUncertain;
    o["verdict_false_accept"] = row.verdictFalseAccept;
    o["calibration_accuracy"] = row.calibrationAccuracy;
    o["match_threshold"] = row.matchThreshold;
    if (row.dtwRerank > 0) {
        o["dtw_rerank"] = row.dtwRerank;
        o["dtw_band"] = params.dtwBand;
        o["dtw_rate_weight"] = params.dtwRateWeight;
        o["top1_label_accuracy_dtw_rerank"] = row.top1DtwRerank;
        o["verdict_accepted_correct_dtw_rerank"] = row.dtwVerdictAcceptedCorrect;
        o["verdict_accepted_wrong_dtw_rerank"] = row.dtwVerdictAcceptedWrong;
        o["verdict_uncertain_dtw_rerank"] = row.dtwVerdictUncertain;
        o["verdict_false_accept_dtw_rerank"] = row.dtwVerdictFalseAccept;
        o["dtw_rerank_us"] = row.dtwRerankUs;
    }
    o["exact_index_bytes"] = qint64(row.index.exactIndexBytes);
    o["calibration_ms"] = row.index.calibrationMs;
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
    parser.addOption({"window",
                      "Cut each recording into takes of N frames (long walks such as HuGaDB); windows of "
                      "one recording never count as relevant or irrelevant for each other.",
                      "N"});
    parser.addOption({"hop", "Frames between window starts [the window length].", "H"});
    parser.addOption({"cycles",
                      "Cut each recording into its gait cycles, one take per stride, where it repeats like a walk "
                      "(instead of --window); strides of one recording count as its windows do."});
    parser.addOption({"holdout",
                      "Takes in folders named NAME only query; the others form the library (and give Z "
                      "and δ), e.g. --holdout tctodd6.",
                      "NAME"});
    parser.addOption({"subset",
                      "Use only the takes whose file path matches the regular expression RE, e.g. "
                      "'tctodd[1-5]/' (a tuning split) [all].",
                      "RE"});
    parser.addOption({"holdout-match",
                      "Takes whose file path matches RE only query; the others form the library, "
                      "e.g. '_005\\.bvh$' (a take of every class held out).",
                      "RE"});
    parser.addOption({"top", "k of the top-k compared with a full scan [10].", "K", "10"});
    parser.addOption({"target-recall",
                      "Choose δ and ε on the library (each take left out) for this recall, e.g. 0.99, "
                      "and evaluate with them instead of --delta and --epsilon.",
                      "R"});
    parser.addOption({"dump-label-scores",
                      "Write, for every query and every library take (its group left out), the best "
                      "Psi of each label as JSON lines to FILE (for studying verdicts).",
                      "FILE"});
    parser.addOption({"exclude-labels",
                      "Leave N labels (chosen reproducibly) out of the library; their takes still "
                      "query it, as unknown motions (verdict_false_accept) [0].",
                      "N", "0"});
    parser.addOption({"calibration-group",
                      "Which takes never vouch for each other in the verdict's calibration and "
                      "the queries: take (a take alone; a recording's windows together), folder "
                      "(its folder: a session) or performer [take].",
                      "take|folder|performer", "take"});
    if (!parseSubcommand(parser, arguments,
                         "Runs the paper's section-6 experiment: every take queries the library of all takes "
                         "(itself excluded from the counts)."))
        return parser.isSet("help") ? 0 : 2;
    if (parser.positionalArguments().size() != 1) {
        err() << "error: eval takes exactly one DIR\n\n" << helpTextOf(parser);
        return 2;
    }
    auto params = indexParamsFrom(parser);
    const auto load = loadOptionsFrom(parser);
    const auto levelsList = intList(parser.value("levels"), "levels");
    const auto epsilonList = doubleList(parser.value("epsilon"), "epsilon");
    if (!params || !load || !levelsList || !epsilonList)
        return 2;

    const auto topK = intList(parser.value("top"), "top");
    bool excludeOk = false;
    const int excludeLabels = parser.value("exclude-labels").toInt(&excludeOk);
    const QString calibrationGroup = parser.value("calibration-group");
    if (!topK || !excludeOk || excludeLabels < 0) {
        err() << "error: --exclude-labels wants a whole number ≥ 0\n";
        return 2;
    }
    // The second opinion is counted beside Ψ's own answer (the *_dtw_rerank
    // figures). By default it reorders as the application does, at most --top.
    const int dtwRerank = parser.isSet("dtw-rerank") ? params->dtwRerank : std::min(params->dtwRerank, topK->front());
    const double dtwBand = params->dtwBand;
    if (calibrationGroup != "take" && calibrationGroup != "folder" && calibrationGroup != "performer") {
        err() << "error: --calibration-group is take, folder or performer, got '" << calibrationGroup << "'\n";
        return 2;
    }

    LoadedLibrary library = loadLibraryReporting(parser.positionalArguments().front(), *load);
    chooseNormalisation(parser, *params, library.takes);
    auto folderOf = [](const Take &take) {
        const std::string source = take.source.substr(0, take.source.find(" [frames "));
        return std::filesystem::path(source).parent_path().string();
    };
    auto pathOf = [](const Take &take) {
        return QString::fromStdString(take.source.substr(0, take.source.find(" [frames ")));
    };
    if (parser.isSet("subset")) {
        const QRegularExpression subset(parser.value("subset"));
        if (!subset.isValid()) {
            err() << "error: --subset is not a valid regular expression: " << subset.errorString() << "\n";
            return 2;
        }
        std::erase_if(library.takes, [&](const Take &take) { return !subset.match(pathOf(take)).hasMatch(); });
    }
    std::vector<std::string> groups;
    if (calibrationGroup != "take") {
        for (const Take &take : library.takes)
            groups.push_back(calibrationGroup == "folder" ? folderOf(take) : take.performer);
    }
    if (parser.isSet("cycles") && parser.isSet("window")) {
        err() << "error: --cycles and --window are two ways to cut a recording; give one\n";
        return 2;
    }
    if (parser.isSet("window") || parser.isSet("cycles")) {
        const bool cycles = parser.isSet("cycles");
        const auto cut = windowCutFrom(parser);
        if (!cut)
            return 2;
        const auto [window, hop] = *cut;
        std::vector<Take> windows;
        std::vector<std::string> windowGroups;
        for (std::size_t t = 0; t < library.takes.size(); ++t) {
            const Take &take = library.takes[t];
            for (Take &piece : cycles ? cutIntoGaitCycles(take) : cutIntoWindows(take, window, hop)) {
                windowGroups.push_back(groups.empty() ? take.source : groups[t]);
                windows.push_back(std::move(piece));
            }
        }
        groups = std::move(windowGroups);
        if (cycles)
            out() << "gait cycles: " << windows.size() << " strides from " << library.takes.size() << " recordings\n";
        else
            out() << "windows: " << windows.size() << " of " << window << " frames every " << hop << " from "
                  << library.takes.size() << " recordings\n";
        library.takes = std::move(windows);
    }
    if (library.takes.size() < 2) {
        err() << "error: " << parser.positionalArguments().front() << " holds " << library.takes.size()
              << " readable take(s); the experiment needs at least two\n";
        return 1;
    }
    std::vector<char> heldOut;
    if (parser.isSet("holdout") || parser.isSet("holdout-match")) {
        const std::string folder = parser.value("holdout").toStdString();
        const QRegularExpression match(parser.value("holdout-match"));
        if (parser.isSet("holdout-match") && !match.isValid()) {
            err() << "error: --holdout-match is not a valid regular expression: " << match.errorString() << "\n";
            return 2;
        }
        for (const Take &take : library.takes)
            heldOut.push_back(parser.isSet("holdout") ? std::filesystem::path(folderOf(take)).filename() == folder
                                                      : match.match(pathOf(take)).hasMatch());
        const auto held = std::count(heldOut.begin(), heldOut.end(), char(1));
        if (held == 0 || held == std::ptrdiff_t(heldOut.size())) {
            err() << "error: the held-out takes are " << held << " of " << heldOut.size()
                  << " takes; some but not all must be\n";
            return 1;
        }
    }
    const Evaluation evaluation(library.takes, groups, heldOut, dtwRerank > 0);
    EvaluationOptions runOptions;
    runOptions.search = params->search;
    runOptions.topK = topK->front();
    runOptions.excludeLabels = excludeLabels;
    runOptions.dtwRerank = dtwRerank;
    runOptions.dtwBand = dtwBand;
    runOptions.dtwRateWeight = params->dtwRateWeight;
    QFile dump(parser.value("dump-label-scores"));
    if (parser.isSet("dump-label-scores")) {
        if (!dump.open(QIODevice::WriteOnly | QIODevice::Truncate)) {
            err() << "error: cannot write " << dump.fileName() << ": " << dump.errorString() << "\n";
            return 1;
        }
        runOptions.onLabelScores = [&](const EvaluationOptions::LabelScores &scores) {
            QJsonObject o;
            o["library_take"] = scores.libraryTake;
            o["take"] = qint64(scores.take);
            o["label"] = QString::fromStdString(scores.label);
            o["enrolled"] = scores.enrolled;
            QJsonArray best;
            for (std::size_t i = 0; i < scores.best.size(); ++i) {
                QJsonArray entry{QString::fromStdString(scores.best[i].first)};
                for (double psi : scores.top3[i])
                    entry.append(psi);
                best.append(entry);
            }
            o["best"] = best;
            dump.write(QJsonDocument(o).toJson(QJsonDocument::Compact) + '\n');
        };
    }
    QStringList excluded;
    for (const std::string &label : evaluation.excludedLabels(excludeLabels))
        excluded << QString::fromStdString(label);
    std::set<std::string> labelSet;
    for (const Take &take : library.takes)
        labelSet.insert(take.label);
    const int labelCount = int(labelSet.size());
    out() << "takes: " << evaluation.takeCount() << " (library "
          << evaluation.takeCount() - (heldOut.empty() ? 0 : evaluation.queryCount()) << ", queries "
          << evaluation.queryCount() << ")   skipped files: " << library.failures.size() << "   labels: " << labelCount
          << "   attributes: " << library.takes.front().attributeCount()
          << "   moments: " << QString::number(evaluation.momentsMicrosecondsPerTake(), 'f', 1) << " µs/take"
          << "   normalise: " << normalisationName(params->normalisation)
          << "   search: " << searchModeName(params->search) << "\n";
    if (!excluded.isEmpty())
        out() << "labels left out of the library: " << excluded.join(", ") << "\n";
    out() << "\n";

    QJsonArray rows;
    std::vector<double> epsilons = *epsilonList;
    if (parser.isSet("target-recall")) {
        bool ok = false;
        const double target = parser.value("target-recall").toDouble(&ok);
        if (!ok || !(target > 0.0 && target <= 1.0)) {
            err() << "error: --target-recall wants a recall in (0, 1], got '" << parser.value("target-recall") << "'\n";
            return 2;
        }
        // Tuned on the library alone: held-out queries never choose their own setting.
        std::vector<Take> libraryTakes;
        for (std::size_t t = 0; t < library.takes.size(); ++t)
            if (heldOut.empty() || !heldOut[t])
                libraryTakes.push_back(library.takes[t]);
        IndexParams base = *params;
        base.levels = levelsList->front();
        const RecallChoice choice = chooseForRecall(Evaluation(libraryTakes), base, target);
        params->delta = choice.params.delta;
        epsilons = {choice.params.epsilon};
        out() << QStringLiteral("chosen for %1% recall on the library: δ %2, ε = %3 (recall %4%, pruning %5%)\n\n")
                     .arg(100 * target)
                     .arg(choice.params.delta.estimator == DeltaEstimator::Quantile
                              ? QStringLiteral("quantile %1").arg(choice.params.delta.quantile)
                              : QStringLiteral("largest spread"))
                     .arg(choice.params.epsilon)
                     .arg(100 * choice.recall, 0, 'f', 2)
                     .arg(100 * choice.pruningRate, 0, 'f', 2);
    }
    out() << QStringLiteral("%1 %2 %3 %4 %5 %6 %7 %8 %9 %10 %11 | %12 %13 %14 %15 %16 | %17 %18 %19 %20   %21\n")
                 .arg("levels", 6)
                 .arg("ε", 5)
                 .arg("prune%", 7)
                 .arg("recall%", 8)
                 .arg("full-rec%", 9)
                 .arg("cands", 7)
                 .arg("top1-idx%", 9)
                 .arg("top1-all%", 9)
                 .arg("kept%", 6)
                 .arg("search-µs", 9)
                 .arg("insert-µs", 9)
                 .arg("top1%", 6)
                 .arg("=scan%", 6)
                 .arg("psi%", 6)
                 .arg("q-µs", 7)
                 .arg("scan-µs", 7)
                 .arg("match%", 6)
                 .arg("wrong%", 6)
                 .arg("unsure%", 7)
                 .arg("FA%", 6)
                 .arg("entries/level");
    for (int levels : *levelsList) {
        for (double epsilon : epsilons) {
            IndexParams p = *params;
            p.levels = levels;
            p.epsilon = epsilon;
            EvaluationRow row;
            try {
                row = evaluation.run(p, runOptions);
            } catch (const std::invalid_argument &error) {
                err() << "error: " << error.what() << "\n";
                return 1;
            }
            QStringList entries;
            for (int e : row.index.entriesPerLevel)
                entries << QString::number(e);
            out() << QStringLiteral(
                         "%1 %2 %3 %4 %5 %6 %7 %8 %9 %10 %11 | %12 %13 %14 %15 %16 | %17 %18 %19 %20   %21\n")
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
                         .arg(100 * row.top1LabelAccuracy, 6, 'f', 1)
                         .arg(100 * row.topkEqualFullScan, 6, 'f', 1)
                         .arg(100 * row.psiEvaluatedFraction, 6, 'f', 2)
                         .arg(row.queryUs, 7, 'f', 1)
                         .arg(row.fullScanQueryUs, 7, 'f', 1)
                         .arg(100 * row.verdictAcceptedCorrect, 6, 'f', 1)
                         .arg(100 * row.verdictAcceptedWrong, 6, 'f', 2)
                         .arg(100 * row.verdictUncertain, 7, 'f', 1)
                         .arg(row.unknownQueries ? QString::number(100 * row.verdictFalseAccept, 'f', 2)
                                                 : QStringLiteral("–"),
                              6)
                         .arg(entries.join(','));
            if (row.dtwRerank > 0)
                out()
                    << QStringLiteral(
                           "       the best %1 reordered by DTW (band %2, rates ×%10): top-1 %3% (Ψ: %4%), match %5%, "
                           "wrong %6%, unsure %9%, FA %7, %8 µs per query\n")
                           .arg(row.dtwRerank)
                           .arg(dtwBand)
                           .arg(100 * row.top1DtwRerank, 0, 'f', 1)
                           .arg(100 * row.top1LabelAccuracy, 0, 'f', 1)
                           .arg(100 * row.dtwVerdictAcceptedCorrect, 0, 'f', 1)
                           .arg(100 * row.dtwVerdictAcceptedWrong, 0, 'f', 2)
                           .arg(row.unknownQueries ? QString::number(100 * row.dtwVerdictFalseAccept, 'f', 2) + '%'
                                                   : QStringLiteral("–"))
                           .arg(row.dtwRerankUs, 0, 'f', 1)
                           .arg(100 * row.dtwVerdictUncertain, 0, 'f', 1)
                           .arg(params->dtwRateWeight);
            out().flush();
            rows.append(
                toJson(row, p, evaluation.momentsMicrosecondsPerTake(), labelCount, excluded, calibrationGroup));
        }
    }
    if (parser.isSet("json") && !writeJson(parser.value("json"), rows))
        return 1;
    return 0;
}

} // namespace motiondex::cli
