// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include "device_profile.h"
#include "hid_transport.h"
#include "motion_source.h"
#include "report_descriptor_parser.h"

#include <atomic>
#include <memory>
#include <optional>

class QThread;

namespace motiondex {

// A HID device (data glove, joystick, gamepad, a microcontroller presenting
// itself as one) as a MotionSource.
//
// open() picks the decoder: a forced profile, else the best-matching profile
// of the library (VID:PID beats device kind), else the device's own report
// descriptor. start() runs the read loop (hid_read_timeout) on its own thread.
// A read error is taken as an unplug: state Disconnected, the buffer is kept,
// and the device is looked for again by VID:PID[:serial] every
// reconnectInterval until it returns (state Running again).
class HidGloveSource final : public MotionSource
{
    Q_OBJECT

public:
    struct Statistics
    {
        quint64 reports = 0;      // decoded into frames
        quint64 shortReports = 0; // shorter than the layout needs: ignored
        quint64 otherReports = 0; // report ids without channels: ignored
        quint64 disconnects = 0;
        quint64 reconnects = 0;
    };

    // Through hidapi.
    explicit HidGloveSource(const HidDeviceAddress &address, QObject *parent = nullptr);
    HidGloveSource(std::unique_ptr<HidTransport> transport, const HidDeviceAddress &address,
                   QObject *parent = nullptr);
    ~HidGloveSource() override;

    // Before open(). Default: DeviceProfileLibrary::standard().
    void setProfileLibrary(DeviceProfileLibrary library);
    // Before open(): use this profile whatever the device says.
    void setProfile(const DeviceProfile &profile) { m_forcedProfile = profile; }
    void setReconnectInterval(int milliseconds) { m_reconnectIntervalMs = milliseconds; }
    void setReadTimeout(int milliseconds) { m_readTimeoutMs = milliseconds; }

    // Opens the device and builds the decoder; channelNames() is valid after
    // it. start() calls it when needed. Not while running.
    bool open();
    bool isOpen() const { return m_opened; }

    QString name() const override;
    QStringList channelNames() const override { return m_decoder.channelNames(); }
    // The profile's rate; 0 when no profile names one (see measuredRate()).
    double nominalRate() const override;
    bool start() override;
    void stop() override;

    HidDeviceInfo deviceInfo() const { return m_info; }
    // Empty when the decoder comes from the report descriptor alone.
    QString profileName() const { return m_profile ? m_profile->name : QString(); }
    const ReportDecoder &decoder() const { return m_decoder; }
    const std::optional<ReportDescriptor> &reportDescriptor() const { return m_descriptor; }
    Statistics statistics() const;

signals:
    void disconnected();
    void reconnected();

private:
    void readLoop();
    bool failOpen(const QString &message);

    std::unique_ptr<HidTransport> m_transport;
    HidDeviceAddress m_address;
    HidDeviceAddress m_reconnectAddress;
    std::optional<DeviceProfileLibrary> m_library;
    std::optional<DeviceProfile> m_forcedProfile;
    std::optional<DeviceProfile> m_profile;
    std::optional<ReportDescriptor> m_descriptor;
    ReportDecoder m_decoder;
    HidDeviceInfo m_info;
    bool m_opened = false;
    int m_reconnectIntervalMs = 1000;
    int m_readTimeoutMs = 50;

    QThread *m_thread = nullptr;
    std::atomic<bool> m_stopRequested{false};
    std::atomic<quint64> m_reports{0};
    std::atomic<quint64> m_shortReports{0};
    std::atomic<quint64> m_otherReports{0};
    std::atomic<quint64> m_disconnects{0};
    std::atomic<quint64> m_reconnects{0};
};

} // namespace motiondex
