// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include "motion_index.h"
#include "take.h"
#include "take_moments.h"

#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <tuple>
#include <vector>

namespace motiondex {

// What one evaluation run measures. The first block is section 6 of the
// paper (the interval tree's pruning, counted as the paper does); the second
// the search the application ships (exact, tree or scan, with Ψ on the
// normalised takes) and its verdict.
struct EvaluationRow
{
    int levels = 0;
    double epsilon = 0.0;
    std::size_t takes = 0;         // in the library
    std::size_t queries = 0;       // = takes unless some are held out
    std::size_t skipped = 0;       // takes with no signature under this normalisation (a still take, centred)
    double pruningRate = 0.0;      // mean over queries of N_pr / N_ir
    double recall = 0.0;           // mean over queries of same-label takes kept / same-label takes
    double fullRecallShare = 0.0;  // queries that kept every same-label take
    double meanCandidates = 0.0;   // candidates per query, the query itself excluded
    double top1Indexed = 0.0;      // Psi top-1 among the candidates has the query's label
    double top1FullScan = 0.0;     // Psi top-1 over the whole library has the query's label
    double fullScanTop1Kept = 0.0; // the full scan's top-1 survives the pruning
    double searchUs = 0.0;         // tree descent per query
    double insertUs = 0.0;         // tree insertion per take
    IndexStats index;

    SearchMode search = SearchMode::Exact;
    Normalisation normalisation = Normalisation::None;
    int topK = 10;
    double topkEqualFullScan = 0.0;      // queries whose top-k equals the full scan's, in the same order
    double psiEvaluatedFraction = 0.0;   // mean share of the library Ψ-scored per query
    double queryUs = 0.0;                // end to end from the frames (signature included), this mode
    double fullScanQueryUs = 0.0;        // the same with a full scan
    double top1LabelAccuracy = 0.0;      // queries of enrolled labels whose top-1 (this mode) has their label
    std::size_t enrolledQueries = 0;     // queries whose label the library holds
    std::size_t unknownQueries = 0;      // queries whose label was left out of the library
    double verdictAcceptedCorrect = 0.0; // enrolled: "match" with the right label
    double verdictAcceptedWrong = 0.0;   // enrolled: "match" with a wrong label
    double verdictUncertain = 0.0;       // enrolled: "uncertain"
    double verdictFalseAccept = 0.0;     // unknown: "match" with any label
    double calibrationAccuracy = 0.0;    // the verdict calibration's leave-one-out top-1
    double matchThreshold = 0.0;         // the pooled match threshold

    // A second opinion on the label (EvaluationOptions::dtwRerank): this mode's
    // `dtwRerank` best matches reordered by DTW (core/dtw_distance.h), and the
    // verdict on the label it picks (Ψ's ratio for that label, the same thresholds).
    int dtwRerank = 0;
    double top1DtwRerank = 0.0;             // enrolled queries whose DTW-reordered top-1 has their label
    double dtwVerdictAcceptedCorrect = 0.0; // enrolled: "match" with the right label, after the reordering
    double dtwVerdictAcceptedWrong = 0.0;   // enrolled: "match" with a wrong label, after it
    double dtwVerdictUncertain = 0.0;       // enrolled: "uncertain", after it
    double dtwVerdictFalseAccept = 0.0;     // unknown: "match" with any label, after it
    double dtwRerankUs = 0.0;               // the reordering per query (normalising the frames and the DTWs)
};

struct EvaluationOptions
{
    SearchMode search = SearchMode::Exact;
    int topK = 10;
    // Leave this many labels (chosen reproducibly) out of the library; their
    // takes still query it, as unknown motions.
    int excludeLabels = 0;
    // Queries timed end to end (from their frames) for queryUs / fullScanQueryUs.
    std::size_t timedQueries = 200;
    // Only the paper's section-6 counts (pruning, recall, top-1 over the
    // candidates): no exact, scan or verdict queries. What the sweep charts need.
    bool sectionSixOnly = false;
    // At most this many queries, spread evenly over the takes (0: all).
    std::size_t maxQueries = 0;
    bool timeTreeSearch = true; // the paper's search-time loop (≥ 20 ms)
    // Reorder this many of the mode's best matches (at most topK) by DTW on the
    // normalised frames, within a Sakoe–Chiba band of `dtwBand`, and count the
    // top-1 label and the verdict on it again (EvaluationRow::top1DtwRerank and
    // the dtwVerdict fields). 0: not measured. Needs an Evaluation that kept its
    // takes' frames.
    int dtwRerank = 0;
    double dtwBand = 0.1;
    double dtwRateWeight = 0.0; // IndexParams::dtwRateWeight
    // For analysing verdicts: called for every query, and for every library take
    // querying the rest (its group left out, as the calibration does), with the
    // best Ψ of each label, best first (`best`), and its three best (`top3`, same order).
    struct LabelScores
    {
        bool libraryTake = false;
        std::size_t take = 0;
        std::string label;
        bool enrolled = false; // the library holds this label (outside the take's group)
        std::vector<std::pair<std::string, double>> best;
        std::vector<std::vector<double>> top3;
    };
    std::function<void(const LabelScores &)> onLabelScores;
};

class Evaluation
{
public:
    // Computes every take's moments once; all takes must share a channel count.
    // `groups` (one per take, or empty) names where a take came from: windows
    // cut from one recording share a group, and a query ignores the other takes
    // of its group in every count, so that a window is not "found" by its
    // overlapping neighbours. The index is given these groups as well: its
    // verdict calibration never lets a take's group vouch for it.
    //
    // `heldOut` (one flag per take, or empty) turns the experiment into a
    // held-out one: flagged takes only query, the others form the library
    // (and give the normalisation, Z, the ranges and δ), as when a student's
    // attempt meets a teacher's enrolled references.
    //
    // `keepFrames` keeps a copy of every take's frames, which only
    // EvaluationOptions::dtwRerank needs (a library of windows would hold
    // every frame many times over).
    explicit Evaluation(const std::vector<Take> &takes, std::vector<std::string> groups = {},
                        std::vector<char> heldOut = {}, bool keepFrames = false);
    // The same from takes a library already reduced to their moments (an empty
    // TakeMoments is a take without a signature). Nothing is timed end to end.
    Evaluation(std::vector<TakeMoments> moments, std::vector<std::string> labels, std::vector<std::string> groups = {},
               std::vector<char> heldOut = {});

    std::size_t takeCount() const { return m_moments.size(); }
    std::size_t queryCount() const { return m_queries.size(); }
    double momentsMicrosecondsPerTake() const { return m_momentsUs; }

    // The labels --exclude-labels N leaves out: a reproducible choice among the library's labels.
    std::vector<std::string> excludedLabels(int count) const;

    EvaluationRow run(const IndexParams &params, const EvaluationOptions &options = {}) const;

private:
    void setUp(std::vector<std::string> labels, std::vector<std::string> groups, std::vector<char> heldOut);

    struct Prepared
    {
        InputNormalisation normalisation;
        std::vector<PsiProfile> profiles; // per take; empty where it has no signature
        std::vector<char> usable;
    };
    const Prepared &prepare(Normalisation kind, int psiK, const std::vector<char> &inLibrary) const;
    std::vector<TakeMoments> m_moments;
    std::vector<std::string> m_labels;
    std::vector<std::string> m_groups;
    std::vector<int> m_labelIds;
    std::vector<int> m_groupIds;        // per take; takes of one group do not count for each other
    std::vector<char> m_inLibrary;      // before any labels are excluded
    std::vector<std::size_t> m_queries; // takes that query
    bool m_queriesInLibrary = true;
    std::vector<Eigen::MatrixXd> m_timedFrames;                   // frames of the first queries, for end-to-end timing
    std::vector<std::shared_ptr<const Eigen::MatrixXf>> m_frames; // every take's, when kept (DTW)
    double m_momentsUs = 0.0;

    mutable std::mutex m_cacheMutex;
    mutable std::map<std::tuple<int, int, std::vector<char>>, Prepared> m_cache;
};

} // namespace motiondex
