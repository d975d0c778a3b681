// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace motiondex {

// An ascending list of slots, stored as the gaps between them. A bucket of
// the index tree holds a few hundred of a library's slots, so neighbours are
// typically thousands apart: a gap takes one to three bytes (LEB128) where a
// slot takes four, and the tree's buckets are most of its memory (a million
// takes, each copied into 256 buckets). Every 64th slot is kept whole with the
// byte offset of the gaps that follow it, so one 64-bit word of a bucket's
// candidate bitset maps to slots by decoding one block.
class SlotList
{
public:
    using Slot = std::uint32_t;
    static constexpr std::size_t kBlock = 64;

    std::size_t size() const { return m_size; }
    bool empty() const { return m_size == 0; }
    // Each slot appended must be larger than every slot appended before.
    void append(Slot slot);
    // The position of `slot`, or size() if it is not in the list.
    std::size_t find(Slot slot) const;
    void erase(std::size_t position);
    std::vector<Slot> toVector() const;
    // Replaces ascending positions by the slots at them.
    void mapPositions(std::vector<Slot> &positions) const;
    // Gives back the spare capacity that growth by appending leaves.
    void shrinkToFit();
    std::size_t memoryBytes() const;

private:
    struct Block
    {
        Slot first;               // the slot at position 64·j
        std::uint32_t gapsOffset; // where the gaps of positions 64·j + 1 … begin
    };
    // Decodes block j into `out` (at most kBlock slots).
    std::size_t decodeBlock(std::size_t block, Slot *out) const;

    std::vector<std::uint8_t> m_gaps;
    std::vector<Block> m_blocks;
    std::size_t m_size = 0;
    Slot m_last = 0;
};

} // namespace motiondex
