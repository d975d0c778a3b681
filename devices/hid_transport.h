// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include "hid_device_info.h"

#include <QByteArray>
#include <QString>

#include <cstddef>
#include <cstdint>

namespace motiondex {

// The few operations the read loop needs from a HID device. HidapiTransport
// is the real one; tests substitute a fake to script reads, errors and
// unplugging. A transport is used by one thread at a time.
class HidTransport
{
public:
    virtual ~HidTransport() = default;

    // Opens the first device matching `address`; false with errorString() set.
    virtual bool open(const HidDeviceAddress &address) = 0;
    virtual void close() = 0;
    virtual bool isOpen() const = 0;

    // Reads one input report. Returns its length, 0 on timeout, -1 on error
    // (for hidraw, an unplugged device reads as an error).
    virtual int readTimeout(std::uint8_t *buffer, std::size_t size, int timeoutMs) = 0;

    // The raw report descriptor of the open device; empty when unknown.
    virtual QByteArray reportDescriptor() = 0;
    // Where the descriptor came from, for error messages.
    virtual QString reportDescriptorOrigin() const { return path() + QStringLiteral(" report descriptor"); }

    virtual QString path() const = 0;
    virtual HidDeviceInfo deviceInfo() const = 0;
    virtual QString errorString() const = 0;
};

} // namespace motiondex
