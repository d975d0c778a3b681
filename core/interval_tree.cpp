#include "interval_tree.h"

#include <algorithm>
#include <stdexcept>

namespace motiondex {

IntervalTree::IntervalTree(std::vector<LevelPartition> levels)
    : m_partitions(std::move(levels))
{
    if (m_partitions.empty())
        throw std::invalid_argument("an index tree needs at least one level");
    m_nodes.resize(m_partitions.size());
    m_nodes[0].emplace_back();
}

std::uint64_t IntervalTree::replicationOf(const Eigen::VectorXd &feature) const
{
    std::uint64_t leaves = 1;
    for (int i = 0; i < levels(); ++i) {
        const auto [lo, hi] = m_partitions[std::size_t(i)].insertionRange(feature(i));
        leaves *= std::uint64_t(hi - lo + 1);
    }
    return leaves;
}

const IntervalTree::Edge *IntervalTree::findEdge(const Node &node, std::uint32_t entry) const
{
    const auto it = std::lower_bound(node.edges.begin(), node.edges.end(), entry,
                                     [](const Edge &e, std::uint32_t value) { return e.entry < value; });
    return it != node.edges.end() && it->entry == entry ? &*it : nullptr;
}

std::uint32_t IntervalTree::childFor(int level, std::uint32_t node, std::uint32_t entry)
{
    auto &edges = m_nodes[std::size_t(level)][node].edges;
    auto it = std::lower_bound(edges.begin(), edges.end(), entry,
                               [](const Edge &e, std::uint32_t value) { return e.entry < value; });
    if (it != edges.end() && it->entry == entry)
        return it->child;
    std::uint32_t child = 0;
    if (level + 1 < levels()) {
        child = std::uint32_t(m_nodes[std::size_t(level) + 1].size());
        m_nodes[std::size_t(level) + 1].emplace_back(); // may reallocate: `edges` is re-fetched below
    } else {
        child = std::uint32_t(m_leaves.size());
        m_leaves.emplace_back();
    }
    auto &fresh = m_nodes[std::size_t(level)][node].edges;
    fresh.insert(std::lower_bound(fresh.begin(), fresh.end(), entry,
                                  [](const Edge &e, std::uint32_t value) { return e.entry < value; }),
                 Edge{entry, child});
    return child;
}

void IntervalTree::insert(Slot slot, const Eigen::VectorXd &feature)
{
    if (feature.size() < levels())
        throw std::invalid_argument("the feature vector is shorter than the tree is deep");
    insertBelow(0, 0, slot, feature);
}

void IntervalTree::insertBelow(int level, std::uint32_t node, Slot slot, const Eigen::VectorXd &feature)
{
    ++m_nodes[std::size_t(level)][node].reach;
    const auto [lo, hi] = m_partitions[std::size_t(level)].insertionRange(feature(level));
    for (int k = lo; k <= hi; ++k) {
        const std::uint32_t child = childFor(level, node, std::uint32_t(k));
        if (level + 1 < levels()) {
            insertBelow(level + 1, child, slot, feature);
        } else {
            m_leaves[child].push_back(slot);
            ++m_leafSlots;
        }
    }
}

void IntervalTree::remove(Slot slot, const Eigen::VectorXd &feature)
{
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
        bool empty = false;
        if (level + 1 < levels()) {
            removeBelow(level + 1, child, slot, feature);
            empty = m_nodes[std::size_t(level) + 1][child].reach == 0;
        } else {
            auto &leaf = m_leaves[child];
            const auto it = std::find(leaf.begin(), leaf.end(), slot);
            if (it != leaf.end()) {
                leaf.erase(it);
                --m_leafSlots;
            }
            empty = leaf.empty();
        }
        // An emptied child is unlinked so searches end there; its storage is
        // reclaimed by the next rebuild.
        if (empty) {
            auto &edges = m_nodes[std::size_t(level)][node].edges;
            edges.erase(std::find_if(edges.begin(), edges.end(), [&](const Edge &e) { return e.entry == std::uint32_t(k); }));
        }
    }
}

std::span<const IntervalTree::Slot> IntervalTree::search(const Eigen::VectorXd &feature) const
{
    std::uint32_t node = 0;
    for (int level = 0; level < levels(); ++level) {
        const int entry = m_partitions[std::size_t(level)].entryCovering(feature(level));
        const Edge *edge = findEdge(m_nodes[std::size_t(level)][node], std::uint32_t(entry));
        if (!edge)
            return {};
        node = edge->child;
    }
    return m_leaves[node];
}

std::vector<IntervalTree::TraceStep> IntervalTree::trace(const Eigen::VectorXd &feature) const
{
    std::vector<TraceStep> steps;
    std::uint32_t node = 0;
    for (int level = 0; level < levels(); ++level) {
        const LevelPartition &p = m_partitions[std::size_t(level)];
        const Node &current = m_nodes[std::size_t(level)][node];
        TraceStep step;
        step.level = level + 1;
        step.value = feature(level);
        step.entry = p.entryCovering(step.value);
        step.lower = p.lowerBound(step.entry);
        step.upper = p.upperBound(step.entry);
        step.nodeEntries = p.entries;
        step.occupiedEntries = int(current.edges.size());
        const Edge *edge = findEdge(current, std::uint32_t(step.entry));
        if (edge) {
            step.reachable = level + 1 < levels() ? m_nodes[std::size_t(level) + 1][edge->child].reach
                                                  : m_leaves[edge->child].size();
        }
        steps.push_back(step);
        if (!edge)
            break;
        node = edge->child;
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
    bytes += m_leaves.capacity() * sizeof(std::vector<Slot>);
    for (const auto &leaf : m_leaves)
        bytes += leaf.capacity() * sizeof(Slot);
    return bytes;
}

} // namespace motiondex
