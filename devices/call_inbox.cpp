// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "call_inbox.h"

#include <QCoreApplication>
#include <QEvent>
#include <QPointer>

namespace motiondex {

namespace {

QEvent::Type wakeEventType()
{
    static const auto type = QEvent::Type(QEvent::registerEventType());
    return type;
}

} // namespace

struct CallInbox::Poster::Queue
{
    std::mutex mutex;
    std::deque<Call> calls;
    CallInbox *target = nullptr; // null once the inbox is gone
    bool wakePosted = false;
};

void CallInbox::Poster::post(Call call) const
{
    if (!m_queue)
        return;
    std::unique_lock lock(m_queue->mutex);
    if (!m_queue->target) {
        lock.unlock(); // the call's captures are destroyed outside the lock
        return;
    }
    m_queue->calls.push_back(std::move(call));
    if (!m_queue->wakePosted) {
        m_queue->wakePosted = true;
        // Under the lock: the inbox cannot be destroyed before the event is
        // posted, and ~QObject removes an event it did not deliver.
        QCoreApplication::postEvent(m_queue->target, new QEvent(wakeEventType()));
    }
}

CallInbox::CallInbox(QObject *owner)
    : QObject(owner)
    , m_poster(std::make_shared<Poster::Queue>())
{
    m_poster.m_queue->target = this;
}

CallInbox::~CallInbox()
{
    std::deque<Call> dropped;
    {
        std::lock_guard lock(m_poster.m_queue->mutex);
        m_poster.m_queue->target = nullptr;
        dropped.swap(m_poster.m_queue->calls);
    }
}

bool CallInbox::event(QEvent *event)
{
    // The wake event was allocated under the lock in the posting thread:
    // taking it orders that before reading the event.
    {
        std::lock_guard lock(m_poster.m_queue->mutex);
    }
    if (event->type() != wakeEventType())
        return QObject::event(event);
    runPending();
    return true;
}

void CallInbox::runPending()
{
    // One call at a time: a call may delete this inbox (a slot that closes
    // the session owning it), and then the rest are not run.
    const QPointer<CallInbox> alive(this);
    const std::shared_ptr<Poster::Queue> queue = m_poster.m_queue;
    while (alive) {
        Call call;
        {
            std::lock_guard lock(queue->mutex);
            if (queue->calls.empty()) {
                queue->wakePosted = false;
                return;
            }
            call = std::move(queue->calls.front());
            queue->calls.pop_front();
        }
        call();
    }
}

} // namespace motiondex
