// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "rate_meter.h"

namespace motiondex {

void RateMeter::tick(qint64 timestampNs)
{
    m_lastNs.store(timestampNs, std::memory_order_relaxed);
    if (m_windowStartNs == 0) {
        // The first frame opens the window; the rate counts intervals after it.
        m_windowStartNs = timestampNs;
        return;
    }
    ++m_windowCount;
    const qint64 elapsed = timestampNs - m_windowStartNs;
    if (elapsed >= WindowNs) {
        m_rate.store(double(m_windowCount) * 1e9 / double(elapsed), std::memory_order_relaxed);
        m_windowStartNs = timestampNs;
        m_windowCount = 0;
    }
}

void RateMeter::reset()
{
    m_windowStartNs = 0;
    m_windowCount = 0;
    m_rate.store(0.0);
    m_lastNs.store(0);
}

double RateMeter::rate(qint64 nowNs) const
{
    const qint64 last = m_lastNs.load(std::memory_order_relaxed);
    if (last == 0 || nowNs - last > 4 * WindowNs)
        return 0.0;
    return m_rate.load(std::memory_order_relaxed);
}

} // namespace motiondex
