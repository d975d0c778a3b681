// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include <QList>
#include <QMetaType>
#include <QString>
#include <QtGlobal>

#include <optional>

namespace motiondex {

// What enumeration tells about one HID interface.
struct HidDeviceInfo
{
    QString path; // e.g. /dev/hidraw3
    quint16 vendorId = 0;
    quint16 productId = 0;
    QString serialNumber;
    QString manufacturer;
    QString product;
    quint16 usagePage = 0; // of the top-level collection
    quint16 usage = 0;
    int interfaceNumber = -1;

    QString displayName() const;
};

// How the user names a device: a hidraw path, or VID:PID[:serial] in hex
// ("1209:4d44", "0d7f:0100:A1B2"). The VID:PID form survives replugging,
// which renumbers hidraw nodes.
struct HidDeviceAddress
{
    QString path;
    quint16 vendorId = 0;
    quint16 productId = 0;
    QString serialNumber; // empty: any

    bool isPath() const { return !path.isEmpty(); }
    bool matches(const HidDeviceInfo &info) const;
    QString toString() const;

    static std::optional<HidDeviceAddress> parse(const QString &text);
    static HidDeviceAddress fromInfo(const HidDeviceInfo &info);
};

} // namespace motiondex

// Here rather than beside DeviceMonitor, whose signals carry them across
// threads: every file that names the type sees the same declaration.
Q_DECLARE_METATYPE(motiondex::HidDeviceInfo)
Q_DECLARE_METATYPE(QList<motiondex::HidDeviceInfo>)
