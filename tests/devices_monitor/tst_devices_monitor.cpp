// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

// DeviceMonitor against a fake enumerator (the hardware boundary: this
// machine has neither HID devices nor /dev/uhid): the initial list, changes
// found by rescanNow() and by the poll, silence when nothing changed, the
// enumeration's thread, failures reported once, and stopping or destroying
// the monitor while an enumeration runs. One test goes through real hidapi.

#include <device_monitor.h>
#include <hidapi_transport.h>

#include <QMutex>
#include <QMutexLocker>
#include <QPointer>
#include <QSignalSpy>
#include <QTest>
#include <QThread>

#include <atomic>
#include <memory>

using namespace motiondex;

namespace {

HidDeviceInfo device(const QString &path, quint16 vendor, quint16 product, const QString &serial = {})
{
    HidDeviceInfo info;
    info.path = path;
    info.vendorId = vendor;
    info.productId = product;
    info.serialNumber = serial;
    info.product = QStringLiteral("Test glove");
    info.interfaceNumber = 0;
    return info;
}

// What the fake "bus" holds; the monitor's thread reads it, the test changes it.
struct FakeBus
{
    QMutex mutex;
    std::vector<HidDeviceInfo> devices;
    QString error;
    int delayMs = 0;
    QList<QThread *> threads;
    std::atomic<int> calls{0}; // enumerations that returned
    std::atomic<bool> inside{false};

    void set(std::vector<HidDeviceInfo> list)
    {
        QMutexLocker locker(&mutex);
        devices = std::move(list);
    }
    void add(const HidDeviceInfo &info)
    {
        QMutexLocker locker(&mutex);
        devices.push_back(info);
    }
    void setError(const QString &text)
    {
        QMutexLocker locker(&mutex);
        error = text;
    }
    void setDelay(int ms)
    {
        QMutexLocker locker(&mutex);
        delayMs = ms;
    }

    std::vector<HidDeviceInfo> enumerate(QString *errorOut)
    {
        inside = true;
        std::vector<HidDeviceInfo> result;
        QString failure;
        int delay = 0;
        {
            QMutexLocker locker(&mutex);
            threads.append(QThread::currentThread());
            result = devices;
            failure = error;
            delay = delayMs;
        }
        if (delay > 0)
            QThread::msleep(ulong(delay));
        inside = false;
        ++calls;
        if (!failure.isEmpty()) {
            if (errorOut)
                *errorOut = failure;
            return {};
        }
        return result;
    }
};

DeviceMonitor::Enumerator enumeratorOf(const std::shared_ptr<FakeBus> &bus)
{
    // The enumerator shares the bus, so it outlives neither test nor thread.
    return [bus](QString *error) { return bus->enumerate(error); };
}

QList<HidDeviceInfo> listAt(const QSignalSpy &spy, int i)
{
    return spy.at(i).at(0).value<QList<HidDeviceInfo>>();
}

QStringList paths(const QList<HidDeviceInfo> &list)
{
    QStringList out;
    for (const HidDeviceInfo &d : list)
        out << d.path;
    out.sort();
    return out;
}

// Waits until `count` more enumerations have returned, then lets their
// results reach the monitor, so that "nothing was emitted" means something.
bool waitForScans(FakeBus &bus, int count)
{
    const int target = bus.calls + count;
    if (!QTest::qWaitFor([&] { return bus.calls >= target; }, 5000))
        return false;
    QTest::qWait(50);
    return true;
}

} // namespace

class TestDevicesMonitor : public QObject
{
    Q_OBJECT

private slots:
    void initialListArrives()
    {
        auto bus = std::make_shared<FakeBus>();
        bus->set({device(QStringLiteral("/dev/hidraw0"), 0x0d7f, 0x0100, QStringLiteral("A1"))});
        DeviceMonitor monitor(enumeratorOf(bus));
        monitor.setPollInterval(0);
        QSignalSpy changed(&monitor, &DeviceMonitor::devicesChanged);
        QVERIFY(monitor.devices().isEmpty());
        monitor.start();
        QVERIFY(monitor.isRunning());
        QTRY_COMPARE(changed.count(), 1);
        const QList<HidDeviceInfo> list = listAt(changed, 0);
        QCOMPARE(list.size(), 1);
        QCOMPARE(list[0].path, QStringLiteral("/dev/hidraw0"));
        QCOMPARE(list[0].vendorId, quint16(0x0d7f));
        QCOMPARE(list[0].serialNumber, QStringLiteral("A1"));
        QCOMPARE(paths(monitor.devices()), QStringList{QStringLiteral("/dev/hidraw0")});
    }

    void emptyInitialListArrives()
    {
        auto bus = std::make_shared<FakeBus>();
        DeviceMonitor monitor(enumeratorOf(bus));
        monitor.setPollInterval(0);
        QSignalSpy changed(&monitor, &DeviceMonitor::devicesChanged);
        monitor.start();
        QTRY_COMPARE(changed.count(), 1);
        QVERIFY(listAt(changed, 0).isEmpty());
    }

    void rescanNowReportsPlugAndUnplug()
    {
        auto bus = std::make_shared<FakeBus>();
        bus->set({device(QStringLiteral("/dev/hidraw0"), 0x0d7f, 0x0100)});
        DeviceMonitor monitor(enumeratorOf(bus));
        monitor.setPollInterval(0); // only rescanNow() can find the change
        QSignalSpy changed(&monitor, &DeviceMonitor::devicesChanged);
        monitor.start();
        QTRY_COMPARE(changed.count(), 1);

        bus->add(device(QStringLiteral("/dev/hidraw1"), 0x2341, 0x8036, QStringLiteral("SN1")));
        QTest::qWait(300);
        QCOMPARE(changed.count(), 1); // no poll: nothing has looked yet
        monitor.rescanNow();
        QTRY_COMPARE(changed.count(), 2);
        QCOMPARE(paths(listAt(changed, 1)), (QStringList{"/dev/hidraw0", "/dev/hidraw1"}));
        QCOMPARE(paths(monitor.devices()), (QStringList{"/dev/hidraw0", "/dev/hidraw1"}));

        bus->set({device(QStringLiteral("/dev/hidraw1"), 0x2341, 0x8036, QStringLiteral("SN1"))});
        monitor.rescanNow();
        QTRY_COMPARE(changed.count(), 3);
        QCOMPARE(paths(listAt(changed, 2)), QStringList{"/dev/hidraw1"});
    }

    void pollReportsPlug()
    {
        auto bus = std::make_shared<FakeBus>();
        DeviceMonitor monitor(enumeratorOf(bus));
        monitor.setPollInterval(100);
        QSignalSpy changed(&monitor, &DeviceMonitor::devicesChanged);
        monitor.start();
        QTRY_COMPARE(changed.count(), 1);
        bus->add(device(QStringLiteral("/dev/hidraw4"), 0x1209, 0x4d44));
        QTRY_COMPARE(changed.count(), 2); // no rescanNow(): the poll found it
        QCOMPARE(paths(listAt(changed, 1)), QStringList{"/dev/hidraw4"});
    }

    void pollIntervalChangesWhileRunning()
    {
        auto bus = std::make_shared<FakeBus>();
        DeviceMonitor monitor(enumeratorOf(bus));
        monitor.setPollInterval(0);
        QSignalSpy changed(&monitor, &DeviceMonitor::devicesChanged);
        monitor.start();
        QTRY_COMPARE(changed.count(), 1);
        bus->add(device(QStringLiteral("/dev/hidraw4"), 0x1209, 0x4d44));
        QTest::qWait(200);
        QCOMPARE(changed.count(), 1);
        monitor.setPollInterval(50);
        QCOMPARE(monitor.pollInterval(), 50);
        QTRY_COMPARE(changed.count(), 2);
    }

    void unchangedListEmitsNothing()
    {
        auto bus = std::make_shared<FakeBus>();
        const HidDeviceInfo a = device(QStringLiteral("/dev/hidraw0"), 0x0d7f, 0x0100, QStringLiteral("A1"));
        const HidDeviceInfo b = device(QStringLiteral("/dev/hidraw1"), 0x2341, 0x8036);
        bus->set({a, b});
        DeviceMonitor monitor(enumeratorOf(bus));
        monitor.setPollInterval(20);
        QSignalSpy changed(&monitor, &DeviceMonitor::devicesChanged);
        monitor.start();
        QTRY_COMPARE(changed.count(), 1);

        QVERIFY(waitForScans(*bus, 5));
        QCOMPARE(changed.count(), 1);

        // The same set in another order, or with other names, is the same set.
        HidDeviceInfo renamed = a;
        renamed.manufacturer = QStringLiteral("Essential Reality");
        bus->set({b, renamed});
        monitor.rescanNow();
        QVERIFY(waitForScans(*bus, 3));
        QCOMPARE(changed.count(), 1);

        // Same path, another serial: another device.
        HidDeviceInfo swapped = a;
        swapped.serialNumber = QStringLiteral("B2");
        bus->set({swapped, b});
        QTRY_COMPARE(changed.count(), 2);
        // Same path and serial, another interface: another device too.
        swapped.interfaceNumber = 1;
        bus->set({swapped, b});
        QTRY_COMPARE(changed.count(), 3);
        QVERIFY(waitForScans(*bus, 3));
        QCOMPARE(changed.count(), 3);
    }

    void enumeratesOffTheMainThread()
    {
        auto bus = std::make_shared<FakeBus>();
        DeviceMonitor monitor(enumeratorOf(bus));
        monitor.setPollInterval(20);
        QSignalSpy changed(&monitor, &DeviceMonitor::devicesChanged);
        monitor.start();
        QTRY_COMPARE(changed.count(), 1);
        QVERIFY(waitForScans(*bus, 3));
        monitor.rescanNow();
        QVERIFY(waitForScans(*bus, 1));
        monitor.stop();
        QMutexLocker locker(&bus->mutex);
        QVERIFY(bus->threads.size() >= 4);
        for (QThread *thread : std::as_const(bus->threads)) {
            QVERIFY(thread != nullptr);
            QVERIFY(thread != QThread::currentThread());
            QVERIFY(thread != qApp->thread());
            QCOMPARE(thread, bus->threads.first()); // one thread of its own, not a pool
        }
    }

    void signalsArriveInTheOwnersThread()
    {
        auto bus = std::make_shared<FakeBus>();
        bus->setError(QStringLiteral("boom"));
        DeviceMonitor monitor(enumeratorOf(bus));
        monitor.setPollInterval(0);
        QThread *changedIn = nullptr;
        QThread *failedIn = nullptr;
        // Direct connections: the slot runs in whichever thread emits.
        connect(
            &monitor, &DeviceMonitor::enumerationFailed, this, [&] { failedIn = QThread::currentThread(); },
            Qt::DirectConnection);
        connect(
            &monitor, &DeviceMonitor::devicesChanged, this, [&] { changedIn = QThread::currentThread(); },
            Qt::DirectConnection);
        monitor.start();
        QTRY_VERIFY(failedIn != nullptr);
        bus->setError({});
        monitor.rescanNow();
        QTRY_VERIFY(changedIn != nullptr);
        QCOMPARE(failedIn, QThread::currentThread());
        QCOMPARE(changedIn, QThread::currentThread());
    }

    void failureIsReportedOnce()
    {
        auto bus = std::make_shared<FakeBus>();
        bus->setError(QStringLiteral("hidapi could not initialise: test"));
        DeviceMonitor monitor(enumeratorOf(bus));
        monitor.setPollInterval(20);
        QSignalSpy changed(&monitor, &DeviceMonitor::devicesChanged);
        QSignalSpy failed(&monitor, &DeviceMonitor::enumerationFailed);
        monitor.start();
        QTRY_COMPARE(failed.count(), 1);
        QVERIFY(waitForScans(*bus, 5));
        QCOMPARE(failed.count(), 1);
        QCOMPARE(failed.at(0).at(0).toString(), QStringLiteral("hidapi could not initialise: test"));
        QCOMPARE(changed.count(), 0); // a failure is not an (empty) list

        // It recovers: the first good list is the initial one.
        bus->set({device(QStringLiteral("/dev/hidraw0"), 0x0d7f, 0x0100)});
        bus->setError({});
        QTRY_COMPARE(changed.count(), 1);
        QCOMPARE(paths(listAt(changed, 0)), QStringList{"/dev/hidraw0"});

        // A new failure after a success is news again, and keeps the list.
        bus->setError(QStringLiteral("gone again"));
        QTRY_COMPARE(failed.count(), 2);
        QVERIFY(waitForScans(*bus, 5));
        QCOMPARE(failed.count(), 2);
        QCOMPARE(changed.count(), 1);
        QCOMPARE(paths(monitor.devices()), QStringList{"/dev/hidraw0"});
    }

    void destroyingWhileEnumeratingIsClean()
    {
        auto bus = std::make_shared<FakeBus>();
        bus->set({device(QStringLiteral("/dev/hidraw0"), 0x0d7f, 0x0100)});
        bus->setDelay(300);
        int delivered = 0;
        auto *monitor = new DeviceMonitor(enumeratorOf(bus));
        QPointer<DeviceMonitor> guard(monitor);
        // Context `this`, not the monitor: these would still run if a signal
        // came after the monitor was gone.
        connect(monitor, &DeviceMonitor::devicesChanged, this, [&] { ++delivered; });
        connect(monitor, &DeviceMonitor::enumerationFailed, this, [&] { ++delivered; });
        monitor->start();
        QTRY_VERIFY(bus->inside.load());
        delete monitor;
        QVERIFY(guard.isNull());
        // The destructor joined the thread: the enumeration has returned.
        QVERIFY(!bus->inside.load());
        QCOMPARE(bus->calls.load(), 1);
        QTest::qWait(500);
        QCOMPARE(delivered, 0);
        QCOMPARE(bus->calls.load(), 1); // and nothing scans any more
    }

    void stopDropsTheResultInFlight()
    {
        auto bus = std::make_shared<FakeBus>();
        DeviceMonitor monitor(enumeratorOf(bus));
        monitor.setPollInterval(0);
        QSignalSpy changed(&monitor, &DeviceMonitor::devicesChanged);
        monitor.start();
        QTRY_COMPARE(changed.count(), 1);

        bus->setDelay(300);
        bus->add(device(QStringLiteral("/dev/hidraw2"), 0x1209, 0x0001));
        monitor.rescanNow();
        QTRY_VERIFY(bus->inside.load());
        monitor.stop();
        QVERIFY(!monitor.isRunning());
        QVERIFY(!bus->inside.load());
        QTest::qWait(400);
        QCOMPARE(changed.count(), 1); // the result queued before stop() is dropped

        // Started again, it sends its initial list again.
        bus->setDelay(0);
        monitor.start();
        QTRY_COMPARE(changed.count(), 2);
        QCOMPARE(paths(listAt(changed, 1)), QStringList{"/dev/hidraw2"});
    }

    void realHidapiEnumeration()
    {
        // This machine may have no HID device at all: an empty list is fine,
        // what counts is that the real enumeration completes off this thread.
        std::atomic<QThread *> ranIn{nullptr};
        DeviceMonitor monitor([&ranIn](QString *error) {
            ranIn = QThread::currentThread();
            return HidapiTransport::enumerate(error);
        });
        monitor.setPollInterval(0);
        QSignalSpy changed(&monitor, &DeviceMonitor::devicesChanged);
        QSignalSpy failed(&monitor, &DeviceMonitor::enumerationFailed);
        monitor.start();
        QTRY_VERIFY_WITH_TIMEOUT(changed.count() + failed.count() > 0, 10000);
        if (!failed.isEmpty())
            QFAIL(qPrintable(failed.at(0).at(0).toString()));
        QCOMPARE(changed.count(), 1);
        QVERIFY(ranIn.load() != nullptr);
        QVERIFY(ranIn.load() != QThread::currentThread());
        QCOMPARE(monitor.devices().size(), listAt(changed, 0).size());
        qInfo("hidapi sees %d HID interface(s)", int(monitor.devices().size()));

        // The default constructor goes through the same function.
        DeviceMonitor standard;
        QSignalSpy standardChanged(&standard, &DeviceMonitor::devicesChanged);
        standard.start();
        QTRY_COMPARE_WITH_TIMEOUT(standardChanged.count(), 1, 10000);
    }
};

QTEST_GUILESS_MAIN(TestDevicesMonitor)
#include "tst_devices_monitor.moc"
