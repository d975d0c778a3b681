#include "evaluation.h"

#include "keep_alive.h"

#include <chrono>
#include <map>
#include <stdexcept>

namespace motiondex {

Evaluation::Evaluation(const std::vector<Take> &takes, int psiK, std::vector<std::string> groups)
{
    if (takes.empty())
        throw std::invalid_argument("the evaluation needs at least one take");
    if (!groups.empty() && groups.size() != takes.size())
        throw std::invalid_argument("the evaluation needs one group per take");
    const auto start = std::chrono::steady_clock::now();
    for (std::size_t t = 0; t < takes.size(); ++t)
        m_inputs.push_back({std::int64_t(t), takes[t].label, computeSignature(takes[t].frames)});
    m_signatureUs = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count()
                    / double(takes.size());

    std::map<std::string, int> ids;
    for (const auto &input : m_inputs)
        m_labelIds.push_back(ids.try_emplace(input.label, int(ids.size())).first->second);
    std::map<std::string, int> groupIds;
    for (std::size_t t = 0; t < takes.size(); ++t)
        m_groupIds.push_back(groups.empty() ? int(t) : groupIds.try_emplace(groups[t], int(groupIds.size())).first->second);
    // Relevant = same label, other group; the query's own group does not count.
    std::map<std::pair<int, int>, std::size_t> perLabelAndGroup;
    std::vector<std::size_t> perLabel(ids.size(), 0);
    for (std::size_t t = 0; t < takes.size(); ++t) {
        ++perLabel[std::size_t(m_labelIds[t])];
        ++perLabelAndGroup[{m_labelIds[t], m_groupIds[t]}];
    }
    std::map<int, std::size_t> perGroup;
    for (int g : m_groupIds)
        ++perGroup[g];
    for (std::size_t t = 0; t < takes.size(); ++t) {
        m_labelCounts.push_back(perLabel[std::size_t(m_labelIds[t])] - perLabelAndGroup[{m_labelIds[t], m_groupIds[t]}]);
        m_countedTakes.push_back(takes.size() - perGroup[m_groupIds[t]]);
    }
    computeFullScan(psiK);
}

void Evaluation::computeFullScan(int psiK)
{
    for (const auto &input : m_inputs)
        m_profiles.push_back(PsiProfile::fromSignature(input.signature, psiK));
    const std::size_t n = m_inputs.size();
    m_fullScanTop1.assign(n, -1);
    for (std::size_t q = 0; q < n; ++q) {
        double best = -1.0;
        for (std::size_t p = 0; p < n; ++p) {
            if (m_groupIds[p] == m_groupIds[q])
                continue;
            const double score = psiSimilarity(m_profiles[q], m_profiles[p]);
            if (score > best) {
                best = score;
                m_fullScanTop1[q] = int(p);
            }
        }
    }
}

EvaluationRow Evaluation::run(const IndexParams &params) const
{
    const MotionIndex index = MotionIndex::build(m_inputs, params);
    const std::size_t n = m_inputs.size();

    EvaluationRow row;
    row.levels = index.featureSpace().components();
    row.epsilon = params.epsilon;
    row.takes = n;
    row.index = index.stats();
    row.insertUs = 1000.0 * row.index.insertMs / double(n);

    std::size_t queriesWithRelevant = 0;
    std::size_t queriesWithIrrelevant = 0;
    std::vector<char> kept(n, 0);
    for (std::size_t q = 0; q < n; ++q) {
        const auto slot = MotionIndex::Slot(q);
        const std::vector<MotionIndex::Slot> candidates = index.candidateSlots(index.featureOfSlot(slot));
        std::size_t relevantKept = 0;
        std::size_t irrelevantKept = 0;
        int bestSlot = -1;
        double bestScore = -1.0;
        for (auto c : candidates) {
            kept[c] = 1;
            if (m_groupIds[c] == m_groupIds[q])
                continue;
            (m_labelIds[c] == m_labelIds[q] ? relevantKept : irrelevantKept)++;
            const double score = index.psi(m_profiles[q], c);
            if (score > bestScore) {
                bestScore = score;
                bestSlot = int(c);
            }
        }
        const std::size_t relevant = m_labelCounts[q];
        const std::size_t irrelevant = m_countedTakes[q] - relevant;
        if (relevant > 0) {
            ++queriesWithRelevant;
            row.recall += double(relevantKept) / double(relevant);
            row.fullRecallShare += relevantKept == relevant ? 1.0 : 0.0;
        }
        if (irrelevant > 0) {
            ++queriesWithIrrelevant;
            row.pruningRate += double(irrelevant - irrelevantKept) / double(irrelevant);
        }
        row.meanCandidates += double(relevantKept + irrelevantKept);
        row.top1Indexed += bestSlot >= 0 && m_labelIds[std::size_t(bestSlot)] == m_labelIds[q] ? 1.0 : 0.0;
        const int fullTop1 = m_fullScanTop1[q];
        row.top1FullScan += fullTop1 >= 0 && m_labelIds[std::size_t(fullTop1)] == m_labelIds[q] ? 1.0 : 0.0;
        row.fullScanTop1Kept += fullTop1 >= 0 && kept[std::size_t(fullTop1)] ? 1.0 : 0.0;
        for (auto c : candidates)
            kept[c] = 0;
    }
    row.recall = queriesWithRelevant ? row.recall / double(queriesWithRelevant) : 1.0;
    row.fullRecallShare = queriesWithRelevant ? row.fullRecallShare / double(queriesWithRelevant) : 1.0;
    row.pruningRate = queriesWithIrrelevant ? row.pruningRate / double(queriesWithIrrelevant) : 0.0;
    row.meanCandidates /= double(n);
    row.top1Indexed /= double(n);
    row.top1FullScan /= double(n);
    row.fullScanTop1Kept /= double(n);

    // The paper times one root-to-leaf descent. Repeat the whole query set until
    // the loop is long enough for the clock (≥ 20 ms) and report the mean.
    std::size_t sink = 0;
    std::size_t rounds = 0;
    const auto start = std::chrono::steady_clock::now();
    double elapsedUs = 0.0;
    do {
        for (std::size_t q = 0; q < n; ++q)
            sink += index.treeSearch(index.featureOfSlot(MotionIndex::Slot(q)));
        ++rounds;
        elapsedUs = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
    } while (elapsedUs < 20000.0);
    keepAlive(sink);
    row.searchUs = elapsedUs / double(rounds * n);
    return row;
}

} // namespace motiondex
