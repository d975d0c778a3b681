// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include <QtGlobal>

#include <atomic>

namespace motiondex {

// Frames per second over the last half second or so. tick() is called by the
// producer thread only; rate() may be read from any thread.
class RateMeter
{
public:
    void tick(qint64 timestampNs);
    void reset();
    // 0 when no frame arrived for a while (a silent device has no rate).
    double rate(qint64 nowNs) const;

private:
    static constexpr qint64 WindowNs = 500'000'000;
    qint64 m_windowStartNs = 0;
    quint64 m_windowCount = 0;
    std::atomic<double> m_rate{0.0};
    std::atomic<qint64> m_lastNs{0};
};

} // namespace motiondex
