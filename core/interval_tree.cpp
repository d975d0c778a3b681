// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "interval_tree.h"

#include <algorithm>
#include <stdexcept>

namespace motiondex {

namespace {

bool entryLess(const auto &edge, std::uint32_t entry)
{
    return edge.entry < entry;
}

} // namespace

IntervalTree::IntervalTree(std::vector<LevelPartition> partitions, int materialisedLevels)
    : m_partitions(std::move(partitions))
{
    if (m_partitions.empty())
        throw std::invalid_argument("an index tree needs at least one level");
    m_materialised = materialisedLevels < 0 ? levels() : std::min(materialisedLevels, levels());
    m_nodes.resize(std::size_t(m_materialised));
    if (m_materialised > 0)
        m_nodes[0].emplace_back();
    else
        newBucket();
}

std::uint64_t IntervalTree::replicationOf(const Eigen::VectorXd &feature, int depth) const
{
    const int levelsCounted = depth < 0 ? m_materialised : std::min(depth, levels());
    std::uint64_t copies = 1;
    for (int i = 0; i < levelsCounted; ++i) {
        const auto [lo, hi] = m_partitions[std::size_t(i)].insertionRange(feature(i));
        copies *= std::uint64_t(hi - lo + 1);
    }
    return copies;
}

const IntervalTree::Edge *IntervalTree::findEdge(const Node &node, std::uint32_t entry) const
{
    const auto it = std::lower_bound(node.edges.begin(), node.edges.end(), entry, entryLess<Edge>);
    return it != node.edges.end() && it->entry == entry ? &*it : nullptr;
}

std::uint32_t IntervalTree::newBucket()
{
    Bucket bucket;
    if (m_materialised < levels()) {
        bucket.filter = CandidateFilter(
            std::vector<LevelPartition>(m_partitions.begin() + m_materialised, m_partitions.end()), m_materialised);
    }
    m_buckets.push_back(std::move(bucket));
    return std::uint32_t(m_buckets.size() - 1);
}

std::uint32_t IntervalTree::childFor(int level, std::uint32_t node, std::uint32_t entry)
{
    {
        const auto &edges = m_nodes[std::size_t(level)][node].edges;
        const auto it = std::lower_bound(edges.begin(), edges.end(), entry, entryLess<Edge>);
        if (it != edges.end() && it->entry == entry)
            return it->child;
    }
    std::uint32_t child = 0;
    if (level + 1 < m_materialised) {
        child = std::uint32_t(m_nodes[std::size_t(level) + 1].size());
        m_nodes[std::size_t(level) + 1].emplace_back();
    } else {
        child = newBucket();
    }
    auto &edges = m_nodes[std::size_t(level)][node].edges; // re-fetched: the level may have grown
    edges.insert(std::lower_bound(edges.begin(), edges.end(), entry, entryLess<Edge>), Edge{entry, child});
    return child;
}

void IntervalTree::insert(Slot slot, const Eigen::VectorXd &feature)
{
    if (feature.size() < levels())
        throw std::invalid_argument("the feature vector is shorter than the tree is deep");
    if (m_materialised == 0)
        insertIntoBucket(0, slot, feature);
    else
        insertBelow(0, 0, slot, feature);
}

void IntervalTree::insertIntoBucket(std::uint32_t bucket, Slot slot, const Eigen::VectorXd &feature)
{
    Bucket &b = m_buckets[bucket];
    const auto local = CandidateFilter::Slot(b.members.size());
    b.members.append(slot); // throws unless ascending
    if (m_materialised < levels())
        b.filter.insert(local, feature);
    ++b.reach;
    ++m_bucketSlots;
}

void IntervalTree::insertBelow(int level, std::uint32_t node, Slot slot, const Eigen::VectorXd &feature)
{
    ++m_nodes[std::size_t(level)][node].reach;
    const auto [lo, hi] = m_partitions[std::size_t(level)].insertionRange(feature(level));
    for (int k = lo; k <= hi; ++k) {
        const std::uint32_t child = childFor(level, node, std::uint32_t(k));
        if (level + 1 < m_materialised)
            insertBelow(level + 1, child, slot, feature);
        else
            insertIntoBucket(child, slot, feature);
    }
}

bool IntervalTree::removeFromBucket(std::uint32_t bucket, Slot slot, const Eigen::VectorXd &feature)
{
    Bucket &b = m_buckets[bucket];
    const std::size_t position = b.members.find(slot);
    if (position == b.members.size())
        return b.reach == 0;
    if (m_materialised < levels()) {
        // Local indices are bit positions: keep the place, clear the bits.
        // A take's bits are set at its own entries, so a cleared one was removed before.
        const auto local = CandidateFilter::Slot(position);
        if (b.filter.pruningLevel(local, feature) != -1)
            return b.reach == 0;
        b.filter.remove(local, feature);
    } else {
        b.members.erase(position);
    }
    --b.reach;
    --m_bucketSlots;
    return b.reach == 0;
}

void IntervalTree::remove(Slot slot, const Eigen::VectorXd &feature)
{
    if (m_materialised == 0)
        removeFromBucket(0, slot, feature);
    else
        removeBelow(0, 0, slot, feature);
}

void IntervalTree::removeBelow(int level, std::uint32_t node, Slot slot, const Eigen::VectorXd &feature)
{
    Node &self = m_nodes[std::size_t(level)][node];
    if (self.reach > 0)
        --self.reach;
    const auto [lo, hi] = m_partitions[std::size_t(level)].insertionRange(feature(level));
    for (int k = lo; k <= hi; ++k) {
        const Edge *edge = findEdge(m_nodes[std::size_t(level)][node], std::uint32_t(k));
        if (!edge)
            continue;
        const std::uint32_t child = edge->child;
        bool emptied = false;
        if (level + 1 < m_materialised) {
            removeBelow(level + 1, child, slot, feature);
            emptied = m_nodes[std::size_t(level) + 1][child].reach == 0;
        } else {
            emptied = removeFromBucket(child, slot, feature);
        }
        // An emptied child is unlinked so searches end there; its storage is
        // reclaimed by the next rebuild.
        if (emptied) {
            auto &edges = m_nodes[std::size_t(level)][node].edges;
            edges.erase(
                std::find_if(edges.begin(), edges.end(), [&](const Edge &e) { return e.entry == std::uint32_t(k); }));
        }
    }
}

long IntervalTree::bucketFor(const Eigen::VectorXd &feature) const
{
    std::uint32_t node = 0;
    for (int level = 0; level < m_materialised; ++level) {
        const int entry = m_partitions[std::size_t(level)].entryCovering(feature(level));
        const Edge *edge = findEdge(m_nodes[std::size_t(level)][node], std::uint32_t(entry));
        if (!edge)
            return -1;
        node = edge->child;
    }
    return long(node);
}

std::vector<IntervalTree::Slot> IntervalTree::search(const Eigen::VectorXd &feature) const
{
    const long bucket = bucketFor(feature);
    if (bucket < 0)
        return {};
    const Bucket &b = m_buckets[std::size_t(bucket)];
    if (m_materialised == levels())
        return b.members.toVector();
    std::vector<Slot> result = b.filter.candidates(feature);
    b.members.mapPositions(result);
    return result;
}

std::size_t IntervalTree::candidateCount(const Eigen::VectorXd &feature) const
{
    const long bucket = bucketFor(feature);
    if (bucket < 0)
        return 0;
    const Bucket &b = m_buckets[std::size_t(bucket)];
    return m_materialised == levels() ? b.members.size() : b.filter.candidateCount(feature);
}

std::vector<IntervalTree::TraceStep> IntervalTree::trace(const Eigen::VectorXd &feature) const
{
    std::vector<TraceStep> steps;
    auto stepAt = [&](int level) {
        const LevelPartition &p = m_partitions[std::size_t(level)];
        TraceStep step;
        step.level = level + 1;
        step.value = feature(level);
        step.entry = p.entryCovering(step.value);
        step.lower = p.lowerBound(step.entry);
        step.upper = p.upperBound(step.entry);
        step.nodeEntries = p.entries;
        return step;
    };
    std::uint32_t node = 0;
    for (int level = 0; level < m_materialised; ++level) {
        const Node &current = m_nodes[std::size_t(level)][node];
        TraceStep step = stepAt(level);
        step.occupiedEntries = int(current.edges.size());
        const Edge *edge = findEdge(current, std::uint32_t(step.entry));
        if (edge)
            step.reachable = level + 1 < m_materialised ? m_nodes[std::size_t(level) + 1][edge->child].reach
                                                        : m_buckets[edge->child].reach;
        steps.push_back(step);
        if (!edge)
            return steps;
        node = edge->child;
    }
    if (m_materialised == levels())
        return steps;
    const auto counts = m_buckets[node].filter.reachablePerLevel(feature);
    for (int level = m_materialised; level < levels(); ++level) {
        TraceStep step = stepAt(level);
        step.reachable = counts[std::size_t(level - m_materialised)];
        steps.push_back(step);
        if (step.reachable == 0)
            break;
    }
    return steps;
}

std::size_t IntervalTree::nodeCount() const
{
    std::size_t count = 0;
    for (const auto &level : m_nodes)
        count += level.size();
    return count;
}

std::size_t IntervalTree::memoryBytes() const
{
    std::size_t bytes = sizeof(*this) + m_partitions.capacity() * sizeof(LevelPartition);
    for (const auto &level : m_nodes) {
        bytes += level.capacity() * sizeof(Node);
        for (const auto &node : level)
            bytes += node.edges.capacity() * sizeof(Edge);
    }
    bytes += m_buckets.capacity() * sizeof(Bucket);
    for (const auto &bucket : m_buckets)
        bytes += bucket.members.memoryBytes() + bucket.filter.memoryBytes() - sizeof(CandidateFilter);
    return bytes;
}

void IntervalTree::shrinkToFit()
{
    for (auto &bucket : m_buckets) {
        bucket.members.shrinkToFit();
        bucket.filter.shrinkToFit();
    }
    m_buckets.shrink_to_fit();
}

} // namespace motiondex
