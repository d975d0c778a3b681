// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

// CallInbox: calls from other threads run in the owner's thread, in order,
// with their data; nothing runs after the inbox is gone. The tsan preset runs
// this suite: the hand-offs here are the ones the sessions and devices use.
#include "call_inbox.h"

#include <QSignalSpy>
#include <QTest>
#include <QThread>

#include <thread>
#include <vector>

using namespace motiondex;

namespace {

class Emitter : public QObject
{
    Q_OBJECT

signals:
    void produced(int serial, const QList<int> &values, const QString &note);
};

} // namespace

class TestCallInbox : public QObject
{
    Q_OBJECT

private slots:
    void callsFromAnotherThreadRunHereInOrder()
    {
        QObject owner;
        CallInbox inbox(&owner);
        std::vector<int> seen;
        bool payloadsIntact = true;
        bool allInThisThread = true;
        const Qt::HANDLE here = QThread::currentThreadId();
        std::thread producer([&] {
            for (int i = 0; i < 500; ++i) {
                std::vector<int> payload(64, i); // written in this thread, read in the owner's
                inbox.post([&, i, payload = std::move(payload)] {
                    payloadsIntact = payloadsIntact && payload == std::vector<int>(64, i);
                    allInThisThread = allInThisThread && QThread::currentThreadId() == here;
                    seen.push_back(i);
                });
            }
        });
        producer.join();
        QVERIFY(seen.empty()); // nothing runs before the owner's thread gets to its events
        QTRY_COMPARE(seen.size(), std::size_t(500));
        for (int i = 0; i < 500; ++i)
            QCOMPARE(seen[std::size_t(i)], i);
        QVERIFY(payloadsIntact);
        QVERIFY(allInThisThread);
    }

    void relayCopiesTheSignalsArguments()
    {
        QObject owner;
        CallInbox inbox(&owner);
        Emitter emitter;
        QList<int> received;
        QString note;
        int calls = 0;
        inbox.relay(&emitter, &Emitter::produced, [&](int serial, const QList<int> &values, const QString &n) {
            QCOMPARE(QThread::currentThread(), owner.thread());
            QCOMPARE(serial, calls);
            ++calls;
            received = values;
            note = n;
        });
        // Emitted from another thread, as a worker does.
        std::thread producer([&emitter] {
            for (int i = 0; i < 3; ++i) {
                QList<int> values{i, i + 1, i + 2};
                QString text = QStringLiteral("serial %1").arg(i);
                emit emitter.produced(i, values, text);
                values[0] = -1; // the relayed copy is not this list
                text.clear();
            }
        });
        producer.join();
        QCOMPARE(calls, 0); // delivered in the owner's thread, not during the emit
        QTRY_COMPARE(calls, 3);
        QCOMPARE(received, (QList<int>{2, 3, 4}));
        QCOMPARE(note, QStringLiteral("serial 2"));
    }

    void nothingRunsOnceTheInboxIsGone()
    {
        int ran = 0;
        CallInbox::Poster poster;
        {
            QObject owner;
            auto *inbox = new CallInbox(&owner);
            poster = inbox->poster();
            poster.post([&ran] { ++ran; });
        } // the inbox goes with its owner, its call not run
        poster.post([&ran] { ++ran; });
        QTest::qWait(20);
        QCOMPARE(ran, 0);
        CallInbox::Poster().post([&ran] { ++ran; }); // an empty poster drops too
        QCOMPARE(ran, 0);
    }

    void aCallThatDeletesTheInboxStopsTheRest()
    {
        auto *owner = new QObject;
        auto *inbox = new CallInbox(owner);
        int ran = 0;
        inbox->post([&] {
            ++ran;
            delete owner;
        });
        inbox->post([&ran] { ++ran; });
        QTRY_COMPARE(ran, 1);
        QTest::qWait(20);
        QCOMPARE(ran, 1);
    }
};

QTEST_GUILESS_MAIN(TestCallInbox)
#include "tst_call_inbox.moc"
