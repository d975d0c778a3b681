#include "evaluation.h"

#include "keep_alive.h"

#include <algorithm>
#include <chrono>
#include <map>
#include <stdexcept>

namespace motiondex {

Evaluation::Evaluation(const std::vector<Take> &takes, int psiK, std::vector<std::string> groups,
                       std::vector<char> heldOut)
{
    if (takes.empty())
        throw std::invalid_argument("the evaluation needs at least one take");
    if (!groups.empty() && groups.size() != takes.size())
        throw std::invalid_argument("the evaluation needs one group per take");
    if (!heldOut.empty() && heldOut.size() != takes.size())
        throw std::invalid_argument("the evaluation needs one held-out flag per take");
    const auto start = std::chrono::steady_clock::now();
    for (std::size_t t = 0; t < takes.size(); ++t)
        m_inputs.push_back({std::int64_t(t), takes[t].label, computeSignature(takes[t].frames)});
    m_signatureUs = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count()
                    / double(takes.size());

    m_queriesInLibrary = std::find(heldOut.begin(), heldOut.end(), char(1)) == heldOut.end();
    for (std::size_t t = 0; t < takes.size(); ++t) {
        const bool query = m_queriesInLibrary || heldOut[t];
        if (query)
            m_queries.push_back(t);
        if (m_queriesInLibrary || !heldOut[t])
            m_library.push_back(m_inputs[t]);
    }
    if (m_library.empty())
        throw std::invalid_argument("every take is held out: the library is empty");

    std::map<std::string, int> ids;
    for (const auto &input : m_inputs)
        m_labelIds.push_back(ids.try_emplace(input.label, int(ids.size())).first->second);
    std::map<std::string, int> groupIds;
    for (std::size_t t = 0; t < takes.size(); ++t)
        m_groupIds.push_back(groups.empty() ? int(t) : groupIds.try_emplace(groups[t], int(groupIds.size())).first->second);

    // Relevant = a library take of the same label from another group; the
    // query's own group (the query itself, its sibling windows) does not count.
    std::map<std::pair<int, int>, std::size_t> perLabelAndGroup;
    std::vector<std::size_t> perLabel(ids.size(), 0);
    std::map<int, std::size_t> perGroup;
    for (const auto &input : m_library) {
        const auto t = std::size_t(input.id);
        ++perLabel[std::size_t(m_labelIds[t])];
        ++perLabelAndGroup[{m_labelIds[t], m_groupIds[t]}];
        ++perGroup[m_groupIds[t]];
    }
    m_labelCounts.assign(takes.size(), 0);
    m_countedTakes.assign(takes.size(), 0);
    for (std::size_t q : m_queries) {
        m_labelCounts[q] = perLabel[std::size_t(m_labelIds[q])] - perLabelAndGroup[{m_labelIds[q], m_groupIds[q]}];
        m_countedTakes[q] = m_library.size() - perGroup[m_groupIds[q]];
    }
    computeFullScan(psiK);
}

void Evaluation::computeFullScan(int psiK)
{
    for (const auto &input : m_inputs)
        m_profiles.push_back(PsiProfile::fromSignature(input.signature, psiK));
    m_fullScanTop1.assign(m_inputs.size(), -1);
    for (std::size_t q : m_queries) {
        double best = -1.0;
        for (const auto &input : m_library) {
            const auto p = std::size_t(input.id);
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
    const MotionIndex index = MotionIndex::build(m_library, params);

    EvaluationRow row;
    row.levels = index.featureSpace().components();
    row.epsilon = params.epsilon;
    row.takes = m_library.size();
    row.queries = m_queries.size();
    row.index = index.stats();
    row.insertUs = 1000.0 * row.index.insertMs / double(m_library.size());

    // A query in the library searches with its stored feature; a held-out one
    // is projected with the library's Z, as a new take would be.
    std::vector<Eigen::VectorXd> features;
    for (std::size_t q : m_queries)
        features.push_back(m_queriesInLibrary ? index.featureOfSlot(MotionIndex::Slot(q))
                                              : index.featureOf(m_inputs[q].signature));

    std::size_t queriesWithRelevant = 0;
    std::size_t queriesWithIrrelevant = 0;
    std::vector<char> kept(m_inputs.size(), 0);
    for (std::size_t i = 0; i < m_queries.size(); ++i) {
        const std::size_t q = m_queries[i];
        std::vector<std::size_t> candidates;
        for (auto slot : index.candidateSlots(features[i]))
            candidates.push_back(std::size_t(index.idOf(slot)));
        std::size_t relevantKept = 0;
        std::size_t irrelevantKept = 0;
        int best = -1;
        double bestScore = -1.0;
        for (std::size_t c : candidates) {
            kept[c] = 1;
            if (m_groupIds[c] == m_groupIds[q])
                continue;
            (m_labelIds[c] == m_labelIds[q] ? relevantKept : irrelevantKept)++;
            const double score = psiSimilarity(m_profiles[q], m_profiles[c]);
            if (score > bestScore) {
                bestScore = score;
                best = int(c);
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
        row.top1Indexed += best >= 0 && m_labelIds[std::size_t(best)] == m_labelIds[q] ? 1.0 : 0.0;
        const int fullTop1 = m_fullScanTop1[q];
        row.top1FullScan += fullTop1 >= 0 && m_labelIds[std::size_t(fullTop1)] == m_labelIds[q] ? 1.0 : 0.0;
        row.fullScanTop1Kept += fullTop1 >= 0 && kept[std::size_t(fullTop1)] ? 1.0 : 0.0;
        for (std::size_t c : candidates)
            kept[c] = 0;
    }
    const double queries = double(m_queries.size());
    row.recall = queriesWithRelevant ? row.recall / double(queriesWithRelevant) : 1.0;
    row.fullRecallShare = queriesWithRelevant ? row.fullRecallShare / double(queriesWithRelevant) : 1.0;
    row.pruningRate = queriesWithIrrelevant ? row.pruningRate / double(queriesWithIrrelevant) : 0.0;
    row.meanCandidates /= queries;
    row.top1Indexed /= queries;
    row.top1FullScan /= queries;
    row.fullScanTop1Kept /= queries;

    // The paper times one root-to-leaf descent. Repeat the whole query set until
    // the loop is long enough for the clock (≥ 20 ms) and report the mean.
    std::size_t sink = 0;
    std::size_t rounds = 0;
    const auto start = std::chrono::steady_clock::now();
    double elapsedUs = 0.0;
    do {
        for (const auto &f : features)
            sink += index.treeSearch(f);
        ++rounds;
        elapsedUs = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
    } while (elapsedUs < 20000.0);
    keepAlive(sink);
    row.searchUs = elapsedUs / double(rounds * features.size());
    return row;
}

} // namespace motiondex
