#pragma once

#include "motion_index.h"
#include "take.h"

#include <string>
#include <vector>

namespace motiondex {

// Section 6 of the paper: every take queries the library holding all takes
// (itself included in the index, excluded from every count); irrelevant =
// another label.
struct EvaluationRow
{
    int levels = 0;
    double epsilon = 0.0;
    std::size_t takes = 0;         // in the library
    std::size_t queries = 0;       // = takes unless some are held out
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
};

class Evaluation
{
public:
    // Computes every take's signature once; all takes must share an attribute
    // count. `groups` (one per take, or empty) names where a take came from:
    // windows cut from one recording share a group, and a query ignores the
    // other takes of its group in every count, so that a window is not
    // "found" by its overlapping neighbours.
    //
    // `heldOut` (one flag per take, or empty) turns the experiment into a
    // held-out one: flagged takes only query, the others form the library
    // (and give Z, the ranges and δ), as when a student's attempt meets a
    // teacher's enrolled references.
    Evaluation(const std::vector<Take> &takes, int psiK, std::vector<std::string> groups = {},
               std::vector<char> heldOut = {});

    std::size_t takeCount() const { return m_inputs.size(); }
    std::size_t queryCount() const { return m_queries.size(); }
    double featureMicrosecondsPerTake() const { return m_signatureUs; }
    const std::vector<MotionIndex::Input> &inputs() const { return m_inputs; }

    EvaluationRow run(const IndexParams &params) const;

private:
    void computeFullScan(int psiK);

    std::vector<MotionIndex::Input> m_inputs;  // every take; Input::id is its index here
    std::vector<MotionIndex::Input> m_library; // the takes the index holds
    std::vector<std::size_t> m_queries;        // takes that query
    bool m_queriesInLibrary = true;
    std::vector<PsiProfile> m_profiles;
    std::vector<std::size_t> m_labelCounts;  // per take: same-label library takes outside its group
    std::vector<std::size_t> m_countedTakes; // per take: library takes outside its group
    std::vector<int> m_labelIds;
    std::vector<int> m_groupIds;             // per take; takes of one group do not count for each other
    std::vector<int> m_fullScanTop1;         // per take: its Psi nearest neighbour in the library (take index)
    double m_signatureUs = 0.0;
};

} // namespace motiondex
