// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include <algorithm>
#include <cmath>
#include <utility>

namespace motiondex {

// The entries of one tree level (section 5). Every node of a level holds the
// same intervals: entry k covers the closed interval [start + k·width,
// start + (k+1)·width]. A value on a shared boundary is resolved to the upper
// entry; insertion asks the same function for both ends of its range, so every
// value a search can bring within εδ of a stored component reaches that take.
struct LevelPartition
{
    double start = 0.0;     // xᵢ, the smallest component value of the library
    double width = 1.0;     // εδᵢ, or wider when the entry count is capped
    int entries = 1;        // ⌈(yᵢ − xᵢ)/(εδᵢ)⌉, at most the cap
    double halfWidth = 0.0; // εδᵢ: a take is inserted into every entry meeting [c − εδᵢ, c + εδᵢ]

    // x = xᵢ, y = yᵢ, maxEntries ≥ 1.
    static LevelPartition make(double x, double y, double epsilon, double delta, int maxEntries)
    {
        LevelPartition p;
        p.start = x;
        p.halfWidth = std::max(0.0, epsilon * delta);
        const double range = y - x;
        if (!(range > 0.0)) {
            p.entries = 1;
            p.width = std::max(p.halfWidth, 1e-12);
            return p;
        }
        const double wanted = p.halfWidth > 0.0 ? std::ceil(range / p.halfWidth) : double(maxEntries);
        if (wanted > double(maxEntries)) {
            p.entries = std::max(1, maxEntries);
            p.width = range / double(p.entries);
        } else {
            p.entries = std::max(1, int(wanted));
            p.width = p.halfWidth;
        }
        return p;
    }

    // The entry whose interval covers c; values outside [xᵢ, yᵢ] take the nearest end entry.
    int entryCovering(double c) const
    {
        const double k = std::floor((c - start) / width);
        if (!(k > 0.0)) // also catches NaN
            return 0;
        return k >= double(entries - 1) ? entries - 1 : int(k);
    }

    // The entries a take with component c is inserted into (inclusive).
    std::pair<int, int> insertionRange(double c) const
    {
        return {entryCovering(c - halfWidth), entryCovering(c + halfWidth)};
    }

    double lowerBound(int k) const { return start + double(k) * width; }
    double upperBound(int k) const { return start + double(k + 1) * width; }
};

} // namespace motiondex
