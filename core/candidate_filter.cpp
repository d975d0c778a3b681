// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "candidate_filter.h"

#include <bit>
#include <stdexcept>

namespace motiondex {

CandidateFilter::CandidateFilter(std::vector<LevelPartition> levels, int firstComponent)
    : m_partitions(std::move(levels))
    , m_bits(m_partitions.size())
    , m_offset(firstComponent)
{
    if (m_partitions.empty())
        throw std::invalid_argument("a candidate filter needs at least one level");
}

const std::uint64_t *CandidateFilter::bits(int level, int entry) const
{
    return m_bits[std::size_t(level)].data() + std::size_t(entry) * m_words;
}

std::uint64_t *CandidateFilter::bits(int level, int entry)
{
    return m_bits[std::size_t(level)].data() + std::size_t(entry) * m_words;
}

void CandidateFilter::reserveSlot(Slot slot)
{
    m_slotLimit = std::max(m_slotLimit, std::size_t(slot) + 1);
    if (std::size_t(slot) < m_words * 64)
        return;
    std::size_t words = std::max<std::size_t>(m_words * 2, 1);
    while (words * 64 <= std::size_t(slot))
        words *= 2;
    setWords(words);
}

void CandidateFilter::setWords(std::size_t words)
{
    for (int level = 0; level < levels(); ++level) {
        const int entries = m_partitions[std::size_t(level)].entries;
        std::vector<std::uint64_t> resized(std::size_t(entries) * words, 0);
        for (int e = 0; e < entries; ++e)
            std::copy_n(bits(level, e), std::min(words, m_words), resized.data() + std::size_t(e) * words);
        m_bits[std::size_t(level)] = std::move(resized);
    }
    m_words = words;
}

void CandidateFilter::shrinkToFit()
{
    const std::size_t needed = (m_slotLimit + 63) / 64;
    if (needed < m_words)
        setWords(needed);
}

void CandidateFilter::insert(Slot slot, const Eigen::VectorXd &feature)
{
    if (feature.size() < m_offset + levels())
        throw std::invalid_argument("the feature vector is shorter than the filter is deep");
    reserveSlot(slot);
    const std::uint64_t mask = std::uint64_t(1) << (slot % 64);
    for (int level = 0; level < levels(); ++level) {
        const auto [lo, hi] = m_partitions[std::size_t(level)].insertionRange(feature(m_offset + level));
        for (int k = lo; k <= hi; ++k)
            bits(level, k)[slot / 64] |= mask;
    }
}

void CandidateFilter::remove(Slot slot, const Eigen::VectorXd &feature)
{
    if (std::size_t(slot) >= m_words * 64)
        return;
    const std::uint64_t mask = ~(std::uint64_t(1) << (slot % 64));
    for (int level = 0; level < levels(); ++level) {
        const auto [lo, hi] = m_partitions[std::size_t(level)].insertionRange(feature(m_offset + level));
        for (int k = lo; k <= hi; ++k)
            bits(level, k)[slot / 64] &= mask;
    }
}

std::vector<CandidateFilter::Slot> CandidateFilter::candidates(const Eigen::VectorXd &feature) const
{
    std::vector<Slot> result;
    if (m_words == 0)
        return result;
    std::vector<const std::uint64_t *> rows(static_cast<std::size_t>(levels()));
    for (int level = 0; level < levels(); ++level)
        rows[std::size_t(level)] = bits(level,
                                        m_partitions[std::size_t(level)].entryCovering(feature(m_offset + level)));
    for (std::size_t w = 0; w < m_words; ++w) {
        std::uint64_t word = rows[0][w];
        for (std::size_t level = 1; level < rows.size() && word; ++level)
            word &= rows[level][w];
        while (word) {
            result.push_back(Slot(w * 64 + std::size_t(std::countr_zero(word))));
            word &= word - 1;
        }
    }
    return result;
}

std::size_t CandidateFilter::candidateCount(const Eigen::VectorXd &feature) const
{
    std::size_t count = 0;
    const int last = levels() - 1;
    if (m_words == 0 || last < 0)
        return 0;
    const std::uint64_t *rows[64];
    const int used = std::min(levels(), 64);
    for (int level = 0; level < used; ++level)
        rows[level] = bits(level, m_partitions[std::size_t(level)].entryCovering(feature(m_offset + level)));
    for (std::size_t w = 0; w < m_words; ++w) {
        std::uint64_t word = rows[0][w];
        for (int level = 1; level < used && word; ++level)
            word &= rows[level][w];
        count += std::size_t(std::popcount(word));
    }
    return count;
}

std::vector<std::size_t> CandidateFilter::reachablePerLevel(const Eigen::VectorXd &feature) const
{
    std::vector<std::size_t> counts(std::size_t(levels()), 0);
    std::vector<std::uint64_t> running(m_words, ~std::uint64_t(0));
    for (int level = 0; level < levels(); ++level) {
        const std::uint64_t *row = bits(level,
                                        m_partitions[std::size_t(level)].entryCovering(feature(m_offset + level)));
        std::size_t count = 0;
        for (std::size_t w = 0; w < m_words; ++w) {
            running[w] &= row[w];
            count += std::size_t(std::popcount(running[w]));
        }
        counts[std::size_t(level)] = count;
    }
    return counts;
}

int CandidateFilter::pruningLevel(Slot slot, const Eigen::VectorXd &feature) const
{
    if (std::size_t(slot) >= m_words * 64)
        return 0;
    const std::uint64_t mask = std::uint64_t(1) << (slot % 64);
    for (int level = 0; level < levels(); ++level) {
        const int entry = m_partitions[std::size_t(level)].entryCovering(feature(m_offset + level));
        if (!(bits(level, entry)[slot / 64] & mask))
            return level;
    }
    return -1;
}

std::size_t CandidateFilter::memoryBytes() const
{
    std::size_t bytes = sizeof(*this);
    for (const auto &level : m_bits)
        bytes += level.capacity() * sizeof(std::uint64_t);
    return bytes;
}

} // namespace motiondex
