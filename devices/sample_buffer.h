// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include "timed_frame.h"

#include <QMutex>

#include <cstddef>
#include <limits>
#include <vector>

namespace motiondex {

// Ring buffer between a producer thread (a device read loop) and a consumer
// that drains it on a timer (the GUI). It is sized so that a GUI stalled for
// minutes loses nothing; if it does overflow, the oldest frames go first (the
// live view stays current) and every dropped frame is counted.
class SampleBuffer
{
public:
    explicit SampleBuffer(std::size_t capacity = 1 << 16);

    void push(qint64 timestampNs, const double *values, std::size_t count);
    void push(const TimedFrame &frame) { push(frame.timestampNs, frame.values.data(), frame.values.size()); }

    // Oldest first; at most maxFrames.
    std::vector<TimedFrame> drain(std::size_t maxFrames = std::numeric_limits<std::size_t>::max());
    void clear();

    std::size_t size() const;
    std::size_t capacity() const { return m_slots.size(); }
    quint64 droppedCount() const;
    quint64 pushedCount() const;

private:
    mutable QMutex m_mutex;
    std::vector<TimedFrame> m_slots;
    std::size_t m_head = 0; // index of the oldest frame
    std::size_t m_size = 0;
    quint64 m_dropped = 0;
    quint64 m_pushed = 0;
};

} // namespace motiondex
