// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include "candidate_filter.h"
#include "level_partition.h"
#include "slot_list.h"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace motiondex {

// The index tree of section 5. Level i (0-based here) splits feature
// component i into the entries of its LevelPartition; a take is inserted into
// every entry within εδᵢ of its component (multi-insertion); a search follows
// exactly one entry per level.
//
// Fully materialised, as the paper draws it, a take lands in up to 3ʳ leaves,
// which is fine for a few hundred takes on coarse partitions and hopeless for
// 10⁵ takes on fine ones. So only the first `materialisedLevels` (L) levels are
// nodes; each node at depth L is a bucket whose takes carry a CandidateFilter
// over the remaining levels. A search still takes one entry per level: L node
// steps, then one bitset per remaining level inside the bucket. With L = r the
// buckets are the paper's leaves; with any L the candidates are exactly the
// paper's (a take is a candidate iff every level's query entry lies in its
// insertion range), which tst_core_index checks against L = r.
class IntervalTree
{
public:
    using Slot = std::uint32_t;

    struct TraceStep
    {
        int level = 0;      // 1-based, as in the paper
        double value = 0.0; // the query's component at this level
        int entry = 0;      // 0-based entry taken
        double lower = 0.0; // its interval
        double upper = 0.0;
        int nodeEntries = 0;       // entries in the node (the level's partition)
        int occupiedEntries = -1;  // of those, how many lead anywhere (-1 inside a bucket: not stored)
        std::size_t reachable = 0; // takes still reachable below the entry taken
    };

    IntervalTree() = default;
    // materialisedLevels: 0..levels.size(); -1 = all (the paper's tree).
    explicit IntervalTree(std::vector<LevelPartition> levels, int materialisedLevels = -1);

    int levels() const { return int(m_partitions.size()); }
    int materialisedLevels() const { return m_materialised; }
    const std::vector<LevelPartition> &partitions() const { return m_partitions; }

    // How many buckets (leaves when fully materialised) insert() puts a take
    // in: the product of its insertion-range sizes over the first `depth` levels.
    std::uint64_t replicationOf(const Eigen::VectorXd &feature, int depth = -1) const;
    // Each slot inserted must be larger than every slot inserted before.
    void insert(Slot slot, const Eigen::VectorXd &feature);
    // `feature` must be the one the slot was inserted with.
    void remove(Slot slot, const Eigen::VectorXd &feature);

    // The candidates, ascending (slots are inserted in ascending order, so every
    // leaf and bucket list already is).
    std::vector<Slot> search(const Eigen::VectorXd &feature) const;
    // The search without listing: how many candidates the query's leaf holds.
    std::size_t candidateCount(const Eigen::VectorXd &feature) const;
    std::vector<TraceStep> trace(const Eigen::VectorXd &feature) const;

    std::size_t nodeCount() const;
    std::size_t bucketCount() const { return m_buckets.size(); }
    std::size_t bucketSlotCount() const { return m_bucketSlots; } // Σ replication
    std::size_t memoryBytes() const;
    // Gives back the spare capacity that growth by inserting leaves (after a build).
    void shrinkToFit();

private:
    struct Edge
    {
        std::uint32_t entry;
        std::uint32_t child; // node in the next level, or a bucket below depth L
    };
    struct Node
    {
        std::vector<Edge> edges; // sorted by entry
        std::uint32_t reach = 0; // takes in this subtree
    };
    struct Bucket
    {
        SlotList members;       // local index -> slot (kept where removed: the filter's bits are cleared)
        CandidateFilter filter; // over levels L..r-1 (none when L = r)
        std::uint32_t reach = 0;
    };
    const Edge *findEdge(const Node &node, std::uint32_t entry) const;
    std::uint32_t childFor(int level, std::uint32_t node, std::uint32_t entry);
    void insertBelow(int level, std::uint32_t node, Slot slot, const Eigen::VectorXd &feature);
    void removeBelow(int level, std::uint32_t node, Slot slot, const Eigen::VectorXd &feature);
    // The bucket a query reaches, or -1 when its path ends early.
    long bucketFor(const Eigen::VectorXd &feature) const;
    std::uint32_t newBucket();
    void insertIntoBucket(std::uint32_t bucket, Slot slot, const Eigen::VectorXd &feature);
    bool removeFromBucket(std::uint32_t bucket, Slot slot, const Eigen::VectorXd &feature); // true when emptied

    std::vector<LevelPartition> m_partitions;
    int m_materialised = 0;
    std::vector<std::vector<Node>> m_nodes; // [level][node] for levels < L; m_nodes[0][0] is the root
    std::vector<Bucket> m_buckets;          // with L = 0, bucket 0 is the root
    std::size_t m_bucketSlots = 0;
};

} // namespace motiondex
