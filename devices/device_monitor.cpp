// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "device_monitor.h"

#include "hidapi_transport.h"

#include <QSocketNotifier>
#include <QThread>
#include <QTimer>

#include <algorithm>
#include <tuple>

#ifdef MOTIONDEX_HAVE_LIBUDEV
#include <libudev.h>
#endif

namespace motiondex {

namespace {

// What makes two lists the same set of devices: names and usages of an
// interface do not change while it stays plugged in, so they are left out.
bool sameDevices(const QList<HidDeviceInfo> &a, const QList<HidDeviceInfo> &b)
{
    if (a.size() != b.size())
        return false;
    using Key = std::tuple<QString, quint16, quint16, QString, int>;
    const auto keys = [](const QList<HidDeviceInfo> &list) {
        std::vector<Key> k;
        k.reserve(std::size_t(list.size()));
        for (const HidDeviceInfo &d : list)
            k.emplace_back(d.path, d.vendorId, d.productId, d.serialNumber, d.interfaceNumber);
        std::sort(k.begin(), k.end()); // hidapi's order is not a promise
        return k;
    };
    return keys(a) == keys(b);
}

} // namespace

// Lives in the monitor's thread: everything here, the timers, the udev socket
// and the enumeration, runs there, so none of it needs a lock.
class DeviceMonitor::Worker final : public QObject
{
    Q_OBJECT

public:
    Worker(Enumerator enumerate, int pollIntervalMs, quint64 generation)
        : m_enumerate(std::move(enumerate))
        , m_pollIntervalMs(pollIntervalMs)
        , m_generation(generation)
    {}

    ~Worker() override
    {
#ifdef MOTIONDEX_HAVE_LIBUDEV
        delete m_notifier; // before the monitor closes the fd it watches
        if (m_udevMonitor)
            udev_monitor_unref(m_udevMonitor);
        if (m_udev)
            udev_unref(m_udev);
#endif
    }

    // Connected to QThread::started, so it runs in the new thread, where the
    // timers and the notifier must be created.
    void begin()
    {
        m_poll = new QTimer(this);
        connect(m_poll, &QTimer::timeout, this, &Worker::scan);
        setPollInterval(m_pollIntervalMs);
        // One timer for every request: however many arrive, one scan follows.
        m_pending = new QTimer(this);
        m_pending->setSingleShot(true);
        connect(m_pending, &QTimer::timeout, this, &Worker::scan);
        watchUdev();
        scan(); // the initial list
    }

    void setPollInterval(int milliseconds)
    {
        if (milliseconds > 0)
            m_poll->start(milliseconds);
        else
            m_poll->stop();
    }

    void requestScan(int delayMs)
    {
        m_pending->start(delayMs);
    }

    void scan()
    {
        QString error;
        const std::vector<HidDeviceInfo> found = m_enumerate(&error);
        emit scanned(m_generation, QList<HidDeviceInfo>(found.begin(), found.end()), error);
    }

signals:
    void scanned(quint64 generation, const QList<motiondex::HidDeviceInfo> &devices, const QString &error);

private:
    void watchUdev()
    {
#ifdef MOTIONDEX_HAVE_LIBUDEV
        // Events the udev daemon sends once its rules have run. Where no daemon
        // runs (containers) the monitor stays silent and the poll takes over.
        m_udev = udev_new();
        if (!m_udev)
            return;
        m_udevMonitor = udev_monitor_new_from_netlink(m_udev, "udev");
        if (!m_udevMonitor || udev_monitor_filter_add_match_subsystem_devtype(m_udevMonitor, "hidraw", nullptr) < 0
            || udev_monitor_enable_receiving(m_udevMonitor) < 0)
            return;
        m_notifier = new QSocketNotifier(udev_monitor_get_fd(m_udevMonitor), QSocketNotifier::Read, this);
        connect(m_notifier, &QSocketNotifier::activated, this, [this] {
            // The socket is non-blocking; drain it or the notifier fires again at once.
            while (udev_device *device = udev_monitor_receive_device(m_udevMonitor))
                udev_device_unref(device);
            // One plug adds a hidraw node per interface, a few events in a
            // burst: enumerate once, after they settle.
            requestScan(DebounceMs);
        });
#endif
    }

    Enumerator m_enumerate;
    int m_pollIntervalMs;
    quint64 m_generation;
    QTimer *m_poll = nullptr;
    QTimer *m_pending = nullptr;
#ifdef MOTIONDEX_HAVE_LIBUDEV
    udev *m_udev = nullptr;
    udev_monitor *m_udevMonitor = nullptr;
    QSocketNotifier *m_notifier = nullptr;
#endif
};

DeviceMonitor::DeviceMonitor(QObject *parent)
    : DeviceMonitor(Enumerator(), parent)
{}

DeviceMonitor::DeviceMonitor(Enumerator enumerator, QObject *parent)
    : QObject(parent)
    , m_enumerate(enumerator ? std::move(enumerator) : Enumerator(&HidapiTransport::enumerate))
    , m_fromWorker(new CallInbox(this))
{
    // Lists of devices are signal arguments (devicesChanged).
    qRegisterMetaType<motiondex::HidDeviceInfo>();
    qRegisterMetaType<QList<motiondex::HidDeviceInfo>>();
}

DeviceMonitor::~DeviceMonitor()
{
    // Joins the thread while this object is still whole; results it queued are
    // then dropped by ~QObject, which removes events posted to this object.
    stop();
}

void DeviceMonitor::start()
{
    if (m_thread)
        return;
    m_sentInitial = false;
    m_failureReported = false;
    // Not a child of this object: stop() deletes it, after joining it.
    m_thread = new QThread;
    m_thread->setObjectName(QStringLiteral("hid-monitor"));
    m_worker = new Worker(m_enumerate, m_pollIntervalMs, ++m_generation);
    m_toWorker = (new CallInbox(m_worker))->poster(); // moves with the worker
    m_worker->moveToThread(m_thread);
    connect(m_thread, &QThread::started, m_worker, &Worker::begin);
    // Deferred deletions still run as the thread finishes, in that thread,
    // which is where the timers and the notifier have to be destroyed.
    connect(m_thread, &QThread::finished, m_worker, &QObject::deleteLater);
    m_fromWorker->relay(m_worker, &Worker::scanned,
                        [this](quint64 generation, const QList<HidDeviceInfo> &devices, const QString &error) {
                            onScanned(generation, devices, error);
                        });
    m_thread->start();
}

void DeviceMonitor::stop()
{
    if (!m_thread)
        return;
    // An enumeration in progress finishes first; the event loop then exits and
    // the worker is deleted, all before wait() returns.
    m_thread->quit();
    m_thread->wait();
    delete m_thread;
    m_thread = nullptr;
    m_worker = nullptr;
    m_toWorker = {};
}

void DeviceMonitor::rescanNow()
{
    if (m_worker)
        m_toWorker.post([w = m_worker] { w->requestScan(0); });
}

void DeviceMonitor::setPollInterval(int milliseconds)
{
    m_pollIntervalMs = std::max(0, milliseconds);
    if (m_worker)
        m_toWorker.post([w = m_worker, ms = m_pollIntervalMs] { w->setPollInterval(ms); });
}

void DeviceMonitor::onScanned(quint64 generation, const QList<HidDeviceInfo> &devices, const QString &error)
{
    // Queued before stop(), or by the worker of an earlier start().
    if (!m_thread || generation != m_generation)
        return;
    if (!error.isEmpty()) {
        // A failed enumeration says nothing about which devices are there:
        // keep the list, and say it once rather than at every poll.
        if (!m_failureReported) {
            m_failureReported = true;
            emit enumerationFailed(error);
        }
        return;
    }
    m_failureReported = false;
    if (m_sentInitial && sameDevices(devices, m_devices))
        return;
    m_sentInitial = true;
    m_devices = devices;
    emit devicesChanged(m_devices);
}

} // namespace motiondex

#include "device_monitor.moc"
