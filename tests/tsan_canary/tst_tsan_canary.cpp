// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

// A deliberate data race, built only into the tsan preset, where CTest expects
// it to fail (WILL_FAIL). It proves that the TSan setup the other suites pass
// under -- Debian's uninstrumented Qt, ignore_noninstrumented_modules=1,
// tsan.supp -- still reports a race in project code reached through Qt's event
// loop: a suite that passes there is clean, not unobserved.
#include "call_inbox.h"

#include <QTest>
#include <QThread>

#include <atomic>

class TestTsanCanary : public QObject
{
    Q_OBJECT

private slots:
    void raceThroughAQueuedCall()
    {
        QThread thread;
        QObject worker;
        auto *inbox = new motiondex::CallInbox(&worker); // the hand-off itself is ordered
        worker.moveToThread(&thread);
        thread.start();
        int value = 1;
        std::atomic<int> seen{0};
        inbox->post([&] { seen = value; });
        value = 2; // written after the post, unordered with the worker's read: a real race
        QTRY_VERIFY(seen != 0);
        thread.quit();
        thread.wait();
    }
};

QTEST_GUILESS_MAIN(TestTsanCanary)
#include "tst_tsan_canary.moc"
