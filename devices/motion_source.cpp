// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "motion_source.h"

namespace motiondex {

MotionSource::MotionSource(QObject *parent)
    : QObject(parent)
    , m_inbox(new CallInbox(this))
{}

MotionSource::~MotionSource() = default;

double MotionSource::measuredRate() const
{
    return m_rate.rate(monotonicNowNs());
}

void MotionSource::pushFrame(qint64 timestampNs, const double *values, std::size_t count)
{
    m_buffer.push(timestampNs, values, count);
    m_rate.tick(timestampNs);
    // One queued call in flight at most: a GUI that is busy for a second
    // receives one notification, not a second's worth of them.
    if (!m_notifyPending.exchange(true, std::memory_order_acq_rel))
        post([this] { deliverFrames(); });
}

void MotionSource::deliverFrames()
{
    m_notifyPending.store(false, std::memory_order_release);
    const quint64 dropped = m_buffer.droppedCount();
    if (dropped != m_reportedDrops) {
        m_reportedDrops = dropped;
        emit framesDropped(dropped);
    }
    emit framesAvailable();
}

void MotionSource::postState(State state)
{
    post([this, state] { setState(state); });
}

void MotionSource::postError(const QString &message)
{
    post([this, message] { reportError(message); });
}

void MotionSource::setState(State state)
{
    if (m_state == state)
        return;
    m_state = state;
    emit stateChanged(state);
}

void MotionSource::reportError(const QString &message)
{
    m_errorString = message;
    emit errorOccurred(message);
}

} // namespace motiondex
