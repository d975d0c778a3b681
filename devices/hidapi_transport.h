// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include "hid_transport.h"

#include <vector>

struct hid_device_;

namespace motiondex {

// HidTransport over hidapi (the hidraw backend on Linux).
class HidapiTransport final : public HidTransport
{
public:
    HidapiTransport();
    ~HidapiTransport() override;

    // Every HID interface hidapi sees; empty (with `error` set) if hidapi
    // cannot initialise.
    static std::vector<HidDeviceInfo> enumerate(QString *error = nullptr);

    bool open(const HidDeviceAddress &address) override;
    void close() override;
    bool isOpen() const override { return m_device != nullptr; }
    int readTimeout(std::uint8_t *buffer, std::size_t size, int timeoutMs) override;
    QByteArray reportDescriptor() override;
    QString reportDescriptorOrigin() const override { return m_descriptorOrigin; }
    QString path() const override { return m_info.path; }
    HidDeviceInfo deviceInfo() const override { return m_info; }
    QString errorString() const override { return m_error; }

private:
    QString deviceError() const;

    hid_device_ *m_device = nullptr;
    HidDeviceInfo m_info;
    QString m_error;
    QString m_descriptorOrigin;
};

} // namespace motiondex
