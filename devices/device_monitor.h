// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include "call_inbox.h"
#include "hid_device_info.h" // also declares the metatypes of HidDeviceInfo and its QList

#include <QList>
#include <QObject>
#include <QString>

#include <functional>
#include <vector>

class QThread;

namespace motiondex {

// Keeps the list of HID devices current without blocking the caller's thread.
//
// The monitor lives in the thread that creates it (the GUI thread) and emits
// its signals there; enumeration runs on a thread of its own. A rescan is
// triggered by udev "hidraw" events (debounced, one plug makes several), by a
// slow periodic poll for systems without udev events (containers; also the
// only trigger when built without libudev), and by rescanNow().
//
// devicesChanged() is emitted once after start() with the first list (even if
// empty), then whenever the set of devices differs from the last one sent
// (compared by path, VID, PID, serial and interface; order does not matter).
// A failed enumeration leaves the list as it was and is reported once through
// enumerationFailed() until an enumeration succeeds again.
//
// stop() and the destructor join the thread: they wait for an enumeration in
// progress to end (hid_enumerate cannot be interrupted; it takes milliseconds),
// and no signal is delivered afterwards.
class DeviceMonitor final : public QObject
{
    Q_OBJECT

public:
    // Runs on the monitor's thread; returns every device, or an empty list with
    // `error` set when enumeration is impossible. Tests substitute a fake.
    using Enumerator = std::function<std::vector<HidDeviceInfo>(QString *error)>;

    // Through HidapiTransport::enumerate.
    explicit DeviceMonitor(QObject *parent = nullptr);
    DeviceMonitor(Enumerator enumerator, QObject *parent = nullptr);
    ~DeviceMonitor() override;

    void start();
    void stop();
    bool isRunning() const { return m_thread != nullptr; }
    // Enumerates again as soon as the monitor's thread is free. Ignored when stopped.
    void rescanNow();
    // The last list sent with devicesChanged().
    QList<HidDeviceInfo> devices() const { return m_devices; }

    // Fallback rescan period; 0 disables it. Default 3000 ms. May be changed while running.
    void setPollInterval(int milliseconds);
    int pollInterval() const { return m_pollIntervalMs; }

    static constexpr int DefaultPollIntervalMs = 3000;
    static constexpr int DebounceMs = 200;

signals:
    void devicesChanged(const QList<motiondex::HidDeviceInfo> &devices);
    void enumerationFailed(const QString &message);

private:
    class Worker;

    void onScanned(quint64 generation, const QList<HidDeviceInfo> &devices, const QString &error);

    Enumerator m_enumerate;
    int m_pollIntervalMs = DefaultPollIntervalMs;
    QThread *m_thread = nullptr;
    Worker *m_worker = nullptr; // lives in m_thread; deleted there when it finishes
    CallInbox::Poster m_toWorker;
    CallInbox *m_fromWorker; // the worker's scans, delivered here
    // Results of an earlier start() that were still queued are told apart by this.
    quint64 m_generation = 0;
    QList<HidDeviceInfo> m_devices;
    bool m_sentInitial = false;
    bool m_failureReported = false;
};

} // namespace motiondex
