// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "sample_buffer.h"

#include <QMutexLocker>

#include <algorithm>

namespace motiondex {

SampleBuffer::SampleBuffer(std::size_t capacity)
    : m_slots(std::max<std::size_t>(capacity, 1))
{}

void SampleBuffer::push(qint64 timestampNs, const double *values, std::size_t count)
{
    QMutexLocker locker(&m_mutex);
    ++m_pushed;
    std::size_t index;
    if (m_size == m_slots.size()) {
        index = m_head;
        m_head = (m_head + 1) % m_slots.size();
        ++m_dropped;
    } else {
        index = (m_head + m_size) % m_slots.size();
        ++m_size;
    }
    TimedFrame &slot = m_slots[index];
    slot.timestampNs = timestampNs;
    // assign() reuses the slot's allocation once it has one: no allocation per
    // sample in the steady state unless the consumer took the vector away.
    slot.values.assign(values, values + count);
}

std::vector<TimedFrame> SampleBuffer::drain(std::size_t maxFrames)
{
    QMutexLocker locker(&m_mutex);
    const std::size_t n = std::min(maxFrames, m_size);
    std::vector<TimedFrame> out;
    out.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        out.push_back(std::move(m_slots[m_head]));
        m_head = (m_head + 1) % m_slots.size();
    }
    m_size -= n;
    return out;
}

void SampleBuffer::clear()
{
    QMutexLocker locker(&m_mutex);
    m_head = 0;
    m_size = 0;
}

std::size_t SampleBuffer::size() const
{
    QMutexLocker locker(&m_mutex);
    return m_size;
}

quint64 SampleBuffer::droppedCount() const
{
    QMutexLocker locker(&m_mutex);
    return m_dropped;
}

quint64 SampleBuffer::pushedCount() const
{
    QMutexLocker locker(&m_mutex);
    return m_pushed;
}

} // namespace motiondex
