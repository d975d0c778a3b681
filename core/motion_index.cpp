#include "motion_index.h"

#include "psi_similarity.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <queue>
#include <stdexcept>

namespace motiondex {

namespace {

double millisecondsSince(std::chrono::steady_clock::time_point start)
{
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

void checkParams(const IndexParams &params)
{
    if (params.levels < 1)
        throw std::invalid_argument("the tree needs at least one level");
    if (!std::isfinite(params.epsilon) || params.epsilon <= 0)
        throw std::invalid_argument("ε must be a positive number");
    if (params.maxEntriesPerNode < 1 || params.maxEntriesPerNode > 65535)
        throw std::invalid_argument("the maximum number of entries per node must be between 1 and 65535");
    if (params.psiK < 1)
        throw std::invalid_argument("k of Psi must be at least 1");
    if (params.delta.estimator == DeltaEstimator::Quantile
        && !(params.delta.quantile >= 0.0 && params.delta.quantile <= 1.0))
        throw std::invalid_argument("the δ quantile must lie in [0, 1]");
}

} // namespace

MotionIndex MotionIndex::build(const std::vector<Input> &takes, const IndexParams &params)
{
    checkParams(params);
    MotionIndex index;
    index.m_params = params;
    if (takes.empty())
        return index;

    index.m_attributes = takes.front().signature.attributes();
    std::vector<Eigen::VectorXd> firstVectors;
    std::vector<std::string> labels;
    firstVectors.reserve(takes.size());
    labels.reserve(takes.size());
    for (const Input &take : takes) {
        if (take.signature.attributes() != index.m_attributes)
            throw std::invalid_argument("take " + std::to_string(take.id) + " has "
                                        + std::to_string(take.signature.attributes()) + " attributes; the library has "
                                        + std::to_string(index.m_attributes));
        firstVectors.push_back(take.signature.firstVector());
        labels.push_back(take.label);
    }

    const auto svdStart = std::chrono::steady_clock::now();
    index.m_space = FeatureSpace::fromFirstVectors(firstVectors, params.levels);
    std::vector<Eigen::VectorXd> features;
    features.reserve(takes.size());
    for (const auto &v : firstVectors)
        features.push_back(index.m_space.project(v));
    index.m_featureSpaceMs = millisecondsSince(svdStart);

    index.configure(features, labels);

    const auto insertStart = std::chrono::steady_clock::now();
    for (std::size_t t = 0; t < takes.size(); ++t) {
        const Slot slot = index.appendSlot(takes[t], features[t]);
        index.m_tree.insert(slot, features[t]);
    }
    index.m_insertMs = millisecondsSince(insertStart);
    return index;
}

void MotionIndex::configure(const std::vector<Eigen::VectorXd> &features, const std::vector<std::string> &labels)
{
    const int levels = m_space.components();
    m_delta = estimateDelta(features, labels, levels, m_params.delta).delta;
    m_partitions.clear();
    for (int i = 0; i < levels; ++i) {
        double low = features.front()(i);
        double high = low;
        for (const auto &f : features) {
            low = std::min(low, f(i));
            high = std::max(high, f(i));
        }
        m_partitions.push_back(LevelPartition::make(low, high, m_params.epsilon, m_delta[std::size_t(i)],
                                                    m_params.maxEntriesPerNode));
    }
    m_tree = IntervalTree(m_partitions, levelsWithinBudget(features));
    for (const auto &f : features)
        m_maxReplication = std::max(m_maxReplication, m_tree.replicationOf(f, levels));
}

int MotionIndex::levelsWithinBudget(const std::vector<Eigen::VectorXd> &features) const
{
    // An upper estimate of the tree's bytes with L materialised levels: nodes
    // (one per replicated path prefix at worst), buckets (a bitset row per entry
    // of every remaining level), and per bucket slot its index and its bits.
    const int levels = int(m_partitions.size());
    std::vector<double> slotsAtDepth(std::size_t(levels) + 1, 0.0); // Σ replication over the first d levels
    for (const auto &f : features) {
        double copies = 1.0;
        slotsAtDepth[0] += 1.0;
        for (int i = 0; i < levels; ++i) {
            const auto [lo, hi] = m_partitions[std::size_t(i)].insertionRange(f(i));
            copies *= double(hi - lo + 1);
            slotsAtDepth[std::size_t(i) + 1] += copies;
        }
    }
    const double budget = double(m_params.memoryBudgetBase)
                          + double(m_params.memoryBudgetPerTake) * double(std::max<std::size_t>(features.size(), 1));
    double nodeBytes = 0.0;
    double entryProduct = 1.0;
    for (int depth = 0; depth <= levels; ++depth) {
        double remainingEntries = 0.0;
        for (int i = depth; i < levels; ++i)
            remainingEntries += m_partitions[std::size_t(i)].entries;
        const double buckets = std::min(slotsAtDepth[std::size_t(depth)], entryProduct);
        const double bytes = nodeBytes + buckets * (96.0 + 8.0 * remainingEntries)
                             + slotsAtDepth[std::size_t(depth)] * (4.0 + remainingEntries / 4.0);
        const double meanReplication = slotsAtDepth[std::size_t(depth)] / double(std::max<std::size_t>(features.size(), 1));
        if (bytes > budget || meanReplication > m_params.maxMeanReplication)
            return std::max(0, depth - 1);
        if (depth < levels) {
            nodeBytes += std::min(slotsAtDepth[std::size_t(depth)], entryProduct) * 48.0
                         + slotsAtDepth[std::size_t(depth) + 1] * 8.0;
            entryProduct *= m_partitions[std::size_t(depth)].entries;
        }
    }
    return levels;
}

MotionIndex::Slot MotionIndex::appendSlot(const Input &take, Eigen::VectorXd feature)
{
    const Slot slot = Slot(m_ids.size());
    m_ids.push_back(take.id);
    m_labels.push_back(take.label);
    m_features.push_back(std::move(feature));
    m_aliveFlags.push_back(1);
    m_slotById[take.id] = slot;

    m_k = int(std::clamp<Eigen::Index>(m_params.psiK, 1, m_attributes));
    const PsiProfile profile = PsiProfile::fromSignature(take.signature, m_k);
    m_psiVectors.insert(m_psiVectors.end(), profile.vectors.data(), profile.vectors.data() + profile.vectors.size());
    m_psiWeights.insert(m_psiWeights.end(), profile.weights.data(), profile.weights.data() + profile.weights.size());
    ++m_alive;
    return slot;
}

void MotionIndex::insert(const Input &take)
{
    if (m_space.isEmpty() || m_alive == 0) {
        // Nothing to project with yet (or nothing left): start a library from this take.
        *this = build({take}, m_params);
        return;
    }
    if (take.signature.attributes() != m_attributes)
        throw std::invalid_argument("take " + std::to_string(take.id) + " has " + std::to_string(take.signature.attributes())
                                    + " attributes; the library has " + std::to_string(m_attributes));
    remove(take.id);
    Eigen::VectorXd feature = m_space.project(take.signature.firstVector());
    const auto start = std::chrono::steady_clock::now();
    m_maxReplication = std::max(m_maxReplication, m_tree.replicationOf(feature, m_tree.levels()));
    const Slot slot = appendSlot(take, feature);
    m_tree.insert(slot, feature);
    m_insertMs += millisecondsSince(start);
}

bool MotionIndex::remove(std::int64_t id)
{
    const auto it = m_slotById.find(id);
    if (it == m_slotById.end())
        return false;
    const Slot slot = it->second;
    m_slotById.erase(it);
    m_tree.remove(slot, m_features[slot]);
    m_aliveFlags[slot] = 0;
    --m_alive;
    return true;
}

std::optional<MotionIndex::Slot> MotionIndex::slotOf(std::int64_t id) const
{
    const auto it = m_slotById.find(id);
    if (it == m_slotById.end())
        return std::nullopt;
    return it->second;
}

Eigen::VectorXd MotionIndex::featureOf(const MotionSignature &signature) const
{
    if (m_space.isEmpty())
        throw std::invalid_argument("the index is empty");
    return m_space.project(signature.firstVector());
}

std::vector<MotionIndex::Slot> MotionIndex::candidateSlots(const Eigen::VectorXd &feature) const
{
    if (m_space.isEmpty())
        return {};
    return m_tree.search(feature);
}

std::size_t MotionIndex::treeSearch(const Eigen::VectorXd &feature) const
{
    return m_space.isEmpty() ? 0 : m_tree.candidateCount(feature);
}

PsiProfile MotionIndex::psiProfile(const MotionSignature &signature) const
{
    return PsiProfile::fromSignature(signature, m_k);
}

double MotionIndex::psi(const PsiProfile &query, Slot slot) const
{
    const Eigen::Index n = m_attributes;
    const Eigen::Map<const Eigen::MatrixXd> vectors(m_psiVectors.data() + std::size_t(slot) * std::size_t(n * m_k), n, m_k);
    const double *weights = m_psiWeights.data() + std::size_t(slot) * std::size_t(m_k);
    double sum = 0.0;
    const Eigen::Index k = std::min<Eigen::Index>(m_k, query.weights.size());
    for (Eigen::Index i = 0; i < k; ++i)
        sum += (query.weights(i) + weights[i]) * std::abs(query.vectors.col(i).dot(vectors.col(i)));
    return 0.5 * sum;
}

std::vector<Match> MotionIndex::rankSlots(const PsiProfile &query, const std::vector<Slot> &slots, int topK) const
{
    using Scored = std::pair<double, Slot>;
    // A min-heap of the best topK so far: O(N log K) and no full sort.
    std::priority_queue<Scored, std::vector<Scored>, std::greater<>> best;
    const auto keep = std::size_t(std::max(topK, 0));
    for (Slot slot : slots) {
        if (!m_aliveFlags[slot])
            continue;
        const double score = psi(query, slot);
        if (best.size() < keep) {
            best.emplace(score, slot);
        } else if (keep > 0 && score > best.top().first) {
            best.pop();
            best.emplace(score, slot);
        }
    }
    std::vector<Match> matches(best.size());
    for (std::size_t i = matches.size(); i-- > 0;) {
        matches[i] = Match{m_ids[best.top().second], m_labels[best.top().second], best.top().first};
        best.pop();
    }
    return matches;
}

QueryResult MotionIndex::query(const MotionSignature &signature, int topK, bool withTrace) const
{
    QueryResult result;
    if (m_space.isEmpty() || m_alive == 0)
        return result;
    result.feature = featureOf(signature);
    const std::vector<Slot> slots = candidateSlots(result.feature);
    result.candidateCount = slots.size();
    result.matches = rankSlots(psiProfile(signature), slots, topK);
    if (withTrace)
        result.trace = trace(result.feature);
    return result;
}

std::vector<Match> MotionIndex::fullScan(const MotionSignature &signature, int topK) const
{
    if (m_alive == 0)
        return {};
    std::vector<Slot> all(m_ids.size());
    for (Slot s = 0; s < Slot(all.size()); ++s)
        all[s] = s;
    return rankSlots(psiProfile(signature), all, topK);
}

std::vector<TraceStep> MotionIndex::trace(const Eigen::VectorXd &feature) const
{
    if (m_space.isEmpty())
        return {};
    return m_tree.trace(feature);
}

std::optional<PruneExplanation> MotionIndex::explain(std::int64_t id, const Eigen::VectorXd &queryFeature) const
{
    const auto slot = slotOf(id);
    if (!slot)
        return std::nullopt;
    // Pruned at the first level whose query entry lies outside the take's insertion range.
    PruneExplanation why;
    int level = 0;
    for (; level < int(m_partitions.size()); ++level) {
        const auto [first, last] = m_partitions[std::size_t(level)].insertionRange(m_features[*slot](level));
        const int entry = m_partitions[std::size_t(level)].entryCovering(queryFeature(level));
        if (entry < first || entry > last)
            break;
    }
    if (level == int(m_partitions.size()))
        return why;
    const LevelPartition &p = m_partitions[std::size_t(level)];
    const double c = m_features[*slot](level);
    const auto [first, last] = p.insertionRange(c);
    why.level = level + 1;
    why.takeValue = c;
    why.takeLower = c - p.halfWidth;
    why.takeUpper = c + p.halfWidth;
    why.takeFirstEntry = first;
    why.takeLastEntry = last;
    why.queryValue = queryFeature(level);
    why.queryEntry = p.entryCovering(why.queryValue);
    why.queryLower = p.lowerBound(why.queryEntry);
    why.queryUpper = p.upperBound(why.queryEntry);
    return why;
}

IndexStats MotionIndex::stats() const
{
    IndexStats s;
    s.takes = m_alive;
    s.levels = int(m_partitions.size());
    for (const auto &p : m_partitions)
        s.entriesPerLevel.push_back(p.entries);
    s.delta = m_delta;
    s.materialisedLevels = m_tree.materialisedLevels();
    s.treeMaterialised = s.levels > 0 && s.materialisedLevels == s.levels;
    s.treeNodes = m_tree.nodeCount();
    s.treeLeaves = m_tree.bucketCount();
    s.treeLeafSlots = m_tree.bucketSlotCount();
    s.treeBytes = m_tree.memoryBytes();
    s.meanReplication = m_alive ? double(s.treeLeafSlots) / double(m_alive) : 0.0;
    s.signatureBytes = (m_psiVectors.capacity() + m_psiWeights.capacity()) * sizeof(double);
    s.maxReplication = m_maxReplication;
    s.featureSpaceMs = m_featureSpaceMs;
    s.insertMs = m_insertMs;
    return s;
}

} // namespace motiondex
