// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include "level_partition.h"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace motiondex {

// A compact structure with exactly the tree's candidate sets. Every node of a
// tree level shares that level's partition, and a take is inserted along every
// combination of its per-level entry ranges, so the leaf a query reaches holds
// precisely the takes whose range at each level i contains the query's entry
// kᵢ. Here one bitset per (level, entry) marks the takes whose range contains
// that entry, and a search ANDs one bitset per level: memory is
// Σᵢ entriesᵢ · N bits, linear in N, instead of N · Πᵢ|rangeᵢ| leaf slots.
// tst_interval_tree checks the equivalence on random and real data.
class CandidateFilter
{
public:
    using Slot = std::uint32_t;

    CandidateFilter() = default;
    // `levels` filter feature components firstComponent, firstComponent + 1, ...
    explicit CandidateFilter(std::vector<LevelPartition> levels, int firstComponent = 0);

    int levels() const { return int(m_partitions.size()); }
    void insert(Slot slot, const Eigen::VectorXd &feature);
    void remove(Slot slot, const Eigen::VectorXd &feature);

    // Ascending slots.
    std::vector<Slot> candidates(const Eigen::VectorXd &feature) const;
    std::size_t candidateCount(const Eigen::VectorXd &feature) const;
    // After each level: how many takes are still candidates (the trace's column).
    std::vector<std::size_t> reachablePerLevel(const Eigen::VectorXd &feature) const;
    // The first level (0-based) at which `slot` is not in the query's entry, or -1 if it survives.
    int pruningLevel(Slot slot, const Eigen::VectorXd &feature) const;

    std::size_t memoryBytes() const;
    // Gives back the spare words that growth by inserting leaves (after a build).
    void shrinkToFit();

private:
    const std::uint64_t *bits(int level, int entry) const;
    std::uint64_t *bits(int level, int entry);
    void reserveSlot(Slot slot);
    void setWords(std::size_t words); // keeps the bits of the first min(words, m_words) words

    std::vector<LevelPartition> m_partitions;
    std::vector<std::vector<std::uint64_t>> m_bits; // [level][entry * m_words + word]
    std::size_t m_words = 0;
    std::size_t m_slotLimit = 0; // 1 + the largest slot inserted
    int m_offset = 0;
};

} // namespace motiondex
