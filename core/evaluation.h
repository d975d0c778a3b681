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
    std::size_t takes = 0;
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
    // Computes every take's signature once; all takes must share an attribute count.
    Evaluation(const std::vector<Take> &takes, int psiK);

    std::size_t takeCount() const { return m_inputs.size(); }
    double featureMicrosecondsPerTake() const { return m_signatureUs; }
    const std::vector<MotionIndex::Input> &inputs() const { return m_inputs; }

    EvaluationRow run(const IndexParams &params) const;

private:
    void computeFullScan(int psiK);

    std::vector<MotionIndex::Input> m_inputs;
    std::vector<PsiProfile> m_profiles;
    std::vector<std::size_t> m_labelCounts; // per take: how many takes share its label (itself included)
    std::vector<int> m_labelIds;
    std::vector<int> m_fullScanTop1;         // per take: its Psi nearest neighbour over the library
    double m_signatureUs = 0.0;
};

} // namespace motiondex
