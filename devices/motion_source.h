// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include "call_inbox.h"
#include "rate_meter.h"
#include "sample_buffer.h"

#include <QObject>
#include <QStringList>

#include <atomic>

namespace motiondex {

// Anything that produces timestamped frames: a HID glove, a replayed take.
//
// Threading: the object lives in the GUI thread and emits its signals there.
// Frames are produced on a worker thread into buffer(); framesAvailable() is a
// coalesced "there is something to drain" notification (at most one pending
// at a time, never one signal per sample), so consumers call drain() on it or
// on their own timer.
class MotionSource : public QObject
{
    Q_OBJECT

public:
    enum class State { Stopped, Running, Disconnected, Error };
    Q_ENUM(State)

    explicit MotionSource(QObject *parent = nullptr);
    ~MotionSource() override;

    virtual QString name() const = 0;
    virtual QStringList channelNames() const = 0;
    virtual double nominalRate() const = 0; // frames per second

    // Returns false (and emits errorOccurred) when the source cannot start.
    virtual bool start() = 0;
    // Blocks until the worker thread has finished; frames already produced
    // stay in the buffer.
    virtual void stop() = 0;

    State state() const { return m_state; }
    QString errorString() const { return m_errorString; }

    SampleBuffer &buffer() { return m_buffer; }
    std::vector<TimedFrame> drain(std::size_t maxFrames = std::numeric_limits<std::size_t>::max())
    {
        return m_buffer.drain(maxFrames);
    }
    quint64 droppedFrames() const { return m_buffer.droppedCount(); }
    double measuredRate() const;

signals:
    void stateChanged(motiondex::MotionSource::State state);
    void errorOccurred(const QString &message);
    void framesAvailable();
    // Emitted (coalesced) when the buffer overflowed; total since creation.
    void framesDropped(quint64 total);

protected:
    // Worker thread: store a frame and schedule one notification.
    void pushFrame(qint64 timestampNs, const double *values, std::size_t count);
    // Any thread: the change is applied and signalled in the object's thread.
    void postState(State state);
    void postError(const QString &message);
    // Any thread: `call` runs in the object's thread (call_inbox.h).
    void post(CallInbox::Call call) { m_inbox->post(std::move(call)); }
    // Object's thread only.
    void setState(State state);
    void reportError(const QString &message);
    void resetRate() { m_rate.reset(); }

private:
    void deliverFrames();

    CallInbox *m_inbox; // a child: the producing thread is joined before it goes
    SampleBuffer m_buffer;
    RateMeter m_rate;
    State m_state = State::Stopped;
    QString m_errorString;
    std::atomic<bool> m_notifyPending{false};
    quint64 m_reportedDrops = 0;
};

} // namespace motiondex
