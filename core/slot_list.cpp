// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "slot_list.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace motiondex {

void SlotList::append(Slot slot)
{
    if (m_size > 0 && slot <= m_last)
        throw std::invalid_argument("slots must be appended in ascending order");
    if (m_size % kBlock == 0) {
        // A block's offset is 32 bits: 4 GiB of gaps in one bucket, billions of
        // slots, is past any index that fits in memory, but must not wrap silently.
        if (m_gaps.size() > std::numeric_limits<std::uint32_t>::max())
            throw std::length_error("a slot list's gaps outgrew their 32-bit offsets");
        m_blocks.push_back(Block{slot, std::uint32_t(m_gaps.size())});
    } else {
        Slot gap = slot - m_last;
        while (gap >= 0x80) {
            m_gaps.push_back(std::uint8_t(gap | 0x80));
            gap >>= 7;
        }
        m_gaps.push_back(std::uint8_t(gap));
    }
    m_last = slot;
    ++m_size;
}

std::size_t SlotList::decodeBlock(std::size_t block, Slot *out) const
{
    const std::size_t count = std::min(kBlock, m_size - block * kBlock);
    const std::uint8_t *gaps = m_gaps.data() + m_blocks[block].gapsOffset;
    Slot slot = m_blocks[block].first;
    out[0] = slot;
    for (std::size_t i = 1; i < count; ++i) {
        Slot gap = 0;
        int shift = 0;
        std::uint8_t byte = 0;
        do {
            byte = *gaps++;
            gap |= Slot(byte & 0x7f) << shift;
            shift += 7;
        } while (byte & 0x80);
        slot += gap;
        out[i] = slot;
    }
    return count;
}

std::size_t SlotList::find(Slot slot) const
{
    // The last block starting at or before `slot`.
    const auto after = std::upper_bound(m_blocks.begin(), m_blocks.end(), slot,
                                        [](Slot s, const Block &b) { return s < b.first; });
    if (after == m_blocks.begin())
        return m_size;
    const std::size_t block = std::size_t(after - m_blocks.begin()) - 1;
    Slot decoded[kBlock];
    const std::size_t count = decodeBlock(block, decoded);
    const Slot *hit = std::lower_bound(decoded, decoded + count, slot);
    return hit != decoded + count && *hit == slot ? block * kBlock + std::size_t(hit - decoded) : m_size;
}

void SlotList::erase(std::size_t position)
{
    if (position >= m_size)
        throw std::out_of_range("no slot at that position");
    // Re-encode from the block of `position` on: rare (the application's
    // index is rebuilt rather than edited), and the tail is a bucket's.
    const std::size_t block = position / kBlock;
    std::vector<Slot> tail(m_size - block * kBlock);
    for (std::size_t b = block, at = 0; b < m_blocks.size(); ++b)
        at += decodeBlock(b, tail.data() + at);
    tail.erase(tail.begin() + std::ptrdiff_t(position - block * kBlock));
    m_gaps.resize(m_blocks[block].gapsOffset);
    m_blocks.resize(block);
    m_size = block * kBlock;
    if (block > 0) {
        Slot decoded[kBlock];
        m_last = decoded[decodeBlock(block - 1, decoded) - 1];
    }
    for (Slot slot : tail)
        append(slot);
}

std::vector<SlotList::Slot> SlotList::toVector() const
{
    std::vector<Slot> slots(m_size);
    for (std::size_t b = 0, at = 0; b < m_blocks.size(); ++b)
        at += decodeBlock(b, slots.data() + at);
    return slots;
}

void SlotList::mapPositions(std::vector<Slot> &positions) const
{
    Slot decoded[kBlock];
    std::size_t loaded = m_blocks.size(); // none yet
    for (Slot &position : positions) {
        const std::size_t block = position / kBlock;
        if (block != loaded) {
            decodeBlock(block, decoded);
            loaded = block;
        }
        position = decoded[position % kBlock];
    }
}

void SlotList::shrinkToFit()
{
    m_gaps.shrink_to_fit();
    m_blocks.shrink_to_fit();
}

std::size_t SlotList::memoryBytes() const
{
    return m_gaps.capacity() + m_blocks.capacity() * sizeof(Block);
}

} // namespace motiondex
