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
        index.m_filter.insert(slot, features[t]);
        if (index.m_tree)
            index.m_tree->insert(slot, features[t]);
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
    m_filter = CandidateFilter(m_partitions);
    m_tree.emplace(m_partitions);
    std::uint64_t slots = 0;
    for (const auto &f : features) {
        const std::uint64_t r = m_tree->replicationOf(f);
        m_maxReplication = std::max(m_maxReplication, r);
        slots += r;
    }
    if (slots > m_params.treeSlotBudget)
        m_tree.reset();
}

MotionIndex::Slot MotionIndex::appendSlot(const Input &take, Eigen::VectorXd feature)
{
    const Slot slot = Slot(m_ids.size());
    m_ids.push_back(take.id);
    m_labels.push_back(take.label);
    m_firstVectors.push_back(take.signature.firstVector());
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

void MotionIndex::dropTreeIfOverBudget(std::uint64_t extraSlots)
{
    if (m_tree && m_tree->leafSlotCount() + extraSlots > m_params.treeSlotBudget)
        m_tree.reset();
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
    if (m_tree) {
        const std::uint64_t replication = m_tree->replicationOf(feature);
        m_maxReplication = std::max(m_maxReplication, replication);
        dropTreeIfOverBudget(replication);
    }
    const Slot slot = appendSlot(take, feature);
    m_filter.insert(slot, feature);
    if (m_tree)
        m_tree->insert(slot, feature);
    m_insertMs += millisecondsSince(start);
}

bool MotionIndex::remove(std::int64_t id)
{
    const auto it = m_slotById.find(id);
    if (it == m_slotById.end())
        return false;
    const Slot slot = it->second;
    m_slotById.erase(it);
    m_filter.remove(slot, m_features[slot]);
    if (m_tree)
        m_tree->remove(slot, m_features[slot]);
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
    if (m_tree) {
        const auto leaf = m_tree->search(feature);
        std::vector<Slot> slots(leaf.begin(), leaf.end());
        std::sort(slots.begin(), slots.end());
        return slots;
    }
    return m_filter.candidates(feature);
}

std::size_t MotionIndex::treeSearch(const Eigen::VectorXd &feature) const
{
    return m_tree ? m_tree->search(feature).size() : m_filter.candidates(feature).size();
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
    if (m_tree)
        return m_tree->trace(feature);
    // Same figures from the compact filter (it does not know which entries are occupied).
    std::vector<TraceStep> steps;
    const auto reachable = m_filter.reachablePerLevel(feature);
    for (int level = 0; level < int(m_partitions.size()); ++level) {
        const LevelPartition &p = m_partitions[std::size_t(level)];
        TraceStep step;
        step.level = level + 1;
        step.value = feature(level);
        step.entry = p.entryCovering(step.value);
        step.lower = p.lowerBound(step.entry);
        step.upper = p.upperBound(step.entry);
        step.nodeEntries = p.entries;
        step.occupiedEntries = -1;
        step.reachable = reachable[std::size_t(level)];
        steps.push_back(step);
        if (step.reachable == 0)
            break;
    }
    return steps;
}

std::optional<PruneExplanation> MotionIndex::explain(std::int64_t id, const Eigen::VectorXd &queryFeature) const
{
    const auto slot = slotOf(id);
    if (!slot)
        return std::nullopt;
    PruneExplanation why;
    const int level = m_filter.pruningLevel(*slot, queryFeature);
    if (level < 0)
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
    s.treeMaterialised = m_tree.has_value();
    if (m_tree) {
        s.treeNodes = m_tree->nodeCount();
        s.treeLeaves = m_tree->leafCount();
        s.treeLeafSlots = m_tree->leafSlotCount();
        s.treeBytes = m_tree->memoryBytes();
        s.meanReplication = m_alive ? double(s.treeLeafSlots) / double(m_alive) : 0.0;
    }
    s.filterBytes = m_filter.memoryBytes();
    s.signatureBytes = (m_psiVectors.capacity() + m_psiWeights.capacity()) * sizeof(double);
    s.maxReplication = m_maxReplication;
    s.featureSpaceMs = m_featureSpaceMs;
    s.insertMs = m_insertMs;
    return s;
}

} // namespace motiondex
