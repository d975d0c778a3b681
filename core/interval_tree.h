#pragma once

#include "level_partition.h"

#include <Eigen/Core>

#include <cstdint>
#include <span>
#include <vector>

namespace motiondex {

// The index tree of section 5, as the paper draws it: level i (0-based here)
// splits feature component i into the entries of its LevelPartition; a take's
// slot is inserted into every entry within εδᵢ of its component (multi-insertion)
// and so lands in up to 3ʳ leaves; a search follows exactly one entry per level.
//
// Only entries with something below them have a child, so a node stores its
// occupied entries as a sorted edge list. Each node counts the takes below it,
// which is what the traversal trace shows.
class IntervalTree
{
public:
    using Slot = std::uint32_t;

    struct TraceStep
    {
        int level = 0;            // 1-based, as in the paper
        double value = 0.0;       // the query's component at this level
        int entry = 0;            // 0-based entry taken
        double lower = 0.0;       // its interval
        double upper = 0.0;
        int nodeEntries = 0;      // entries in the node (the level's partition)
        int occupiedEntries = 0;  // of those, how many lead anywhere
        std::size_t reachable = 0; // takes still reachable below the entry taken
    };

    IntervalTree() = default;
    explicit IntervalTree(std::vector<LevelPartition> levels);

    int levels() const { return int(m_partitions.size()); }
    const std::vector<LevelPartition> &partitions() const { return m_partitions; }

    // How many leaves insert() would put this feature in.
    std::uint64_t replicationOf(const Eigen::VectorXd &feature) const;
    void insert(Slot slot, const Eigen::VectorXd &feature);
    // `feature` must be the one the slot was inserted with.
    void remove(Slot slot, const Eigen::VectorXd &feature);

    // The take slots in the leaf the query reaches (empty when its path ends early).
    std::span<const Slot> search(const Eigen::VectorXd &feature) const;
    std::vector<TraceStep> trace(const Eigen::VectorXd &feature) const;

    std::size_t nodeCount() const;
    std::size_t leafCount() const { return m_leaves.size(); }
    std::size_t leafSlotCount() const { return m_leafSlots; }
    std::size_t memoryBytes() const;

private:
    struct Edge
    {
        std::uint32_t entry;
        std::uint32_t child; // node index in the next level, or leaf index below the last level
    };
    struct Node
    {
        std::vector<Edge> edges; // sorted by entry
        std::uint32_t reach = 0; // takes in this subtree
    };

    const Edge *findEdge(const Node &node, std::uint32_t entry) const;
    std::uint32_t childFor(int level, std::uint32_t node, std::uint32_t entry);
    void insertBelow(int level, std::uint32_t node, Slot slot, const Eigen::VectorXd &feature);
    void removeBelow(int level, std::uint32_t node, Slot slot, const Eigen::VectorXd &feature);

    std::vector<LevelPartition> m_partitions;
    std::vector<std::vector<Node>> m_nodes; // [level][node]; m_nodes[0][0] is the root
    std::vector<std::vector<Slot>> m_leaves;
    std::size_t m_leafSlots = 0;
};

} // namespace motiondex
