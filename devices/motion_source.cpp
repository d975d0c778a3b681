#include "motion_source.h"

#include <QMetaObject>

namespace motiondex {

MotionSource::MotionSource(QObject *parent)
    : QObject(parent)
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
        QMetaObject::invokeMethod(this, &MotionSource::deliverFrames, Qt::QueuedConnection);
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
    QMetaObject::invokeMethod(this, [this, state] { setState(state); }, Qt::QueuedConnection);
}

void MotionSource::postError(const QString &message)
{
    QMetaObject::invokeMethod(this, [this, message] { reportError(message); }, Qt::QueuedConnection);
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
