// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include <QObject>

#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <type_traits>

namespace motiondex {

// Calls handed from any thread to the thread of one object, run there in the
// order they were posted.
//
// Qt's queued connections and QMetaObject::invokeMethod do the same, but the
// lock that orders a posted call's data before its delivery lives inside the
// uninstrumented Qt libraries (a futex), so ThreadSanitizer sees a write in one
// thread and a read in another and reports every such hand-off as a race. Here
// the calls and their data pass through a std::mutex, which TSan sees; Qt only
// carries a wake-up event holding nothing of ours. Every hand-off of data
// between the project's threads goes through an inbox (or a QFuture, whose
// result store Qt guards with header-inline, TSan-annotated QMutex locks), so
// the tsan preset can tell a real race from Qt's invisible locking.
class CallInbox final : public QObject
{
public:
    using Call = std::function<void()>;

    // The calls run in the thread `owner` lives in: the inbox is its child and
    // moves to another thread with it.
    explicit CallInbox(QObject *owner);
    // Calls not yet run are dropped, and so is whatever is posted afterwards.
    ~CallInbox() override;

    // A handle to post with that stays safe to use after the inbox is gone.
    class Poster
    {
    public:
        Poster() = default;
        void post(Call call) const;

    private:
        friend class CallInbox;
        struct Queue;
        explicit Poster(std::shared_ptr<Queue> queue)
            : m_queue(std::move(queue))
        {}
        std::shared_ptr<Queue> m_queue;
    };

    // Any thread.
    void post(Call call) const { m_poster.post(std::move(call)); }
    Poster poster() const { return m_poster; }

    // Delivers `signal` of `sender` (an object of another thread) as a call of
    // `slot` with copies of the signal's arguments in this inbox's thread: the
    // queued connection, through the inbox.
    template<typename Sender, typename... Args, typename Slot>
    QMetaObject::Connection relay(const Sender *sender, void (Sender::*signal)(Args...), Slot slot) const
    {
        // Direct: the copies are made in the emitting thread, before the
        // inbox's lock, and the sender is the connection's context, so the
        // connection goes when the sender does.
        return QObject::connect(
            sender, signal, sender,
            [poster = m_poster, slot](Args... args) {
                poster.post([slot, ... copies = std::decay_t<Args>(args)]() mutable { slot(copies...); });
            },
            Qt::DirectConnection);
    }

protected:
    bool event(QEvent *event) override;

private:
    void runPending();

    Poster m_poster;
};

} // namespace motiondex
