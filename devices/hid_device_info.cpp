// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "hid_device_info.h"

#include <QStringList>

namespace motiondex {

QString HidDeviceInfo::displayName() const
{
    QString name = (manufacturer + QLatin1Char(' ') + product).trimmed();
    if (name.isEmpty())
        name = QStringLiteral("HID device");
    return QStringLiteral("%1 (%2:%3)")
        .arg(name)
        .arg(vendorId, 4, 16, QLatin1Char('0'))
        .arg(productId, 4, 16, QLatin1Char('0'));
}

bool HidDeviceAddress::matches(const HidDeviceInfo &info) const
{
    if (isPath())
        return info.path == path;
    return info.vendorId == vendorId && info.productId == productId
           && (serialNumber.isEmpty() || serialNumber == info.serialNumber);
}

QString HidDeviceAddress::toString() const
{
    if (isPath())
        return path;
    QString text = QStringLiteral("%1:%2").arg(vendorId, 4, 16, QLatin1Char('0')).arg(productId, 4, 16, QLatin1Char('0'));
    if (!serialNumber.isEmpty())
        text += QLatin1Char(':') + serialNumber;
    return text;
}

std::optional<HidDeviceAddress> HidDeviceAddress::parse(const QString &text)
{
    const QString trimmed = text.trimmed();
    if (trimmed.isEmpty())
        return std::nullopt;
    HidDeviceAddress address;
    if (trimmed.startsWith(QLatin1Char('/'))) {
        address.path = trimmed;
        return address;
    }
    const QStringList parts = trimmed.split(QLatin1Char(':'));
    if (parts.size() < 2 || parts.size() > 3)
        return std::nullopt;
    bool okVendor = false;
    bool okProduct = false;
    const uint vendor = parts[0].toUInt(&okVendor, 16);
    const uint product = parts[1].toUInt(&okProduct, 16);
    if (!okVendor || !okProduct || vendor > 0xFFFF || product > 0xFFFF)
        return std::nullopt;
    address.vendorId = quint16(vendor);
    address.productId = quint16(product);
    if (parts.size() == 3)
        address.serialNumber = parts[2];
    return address;
}

HidDeviceAddress HidDeviceAddress::fromInfo(const HidDeviceInfo &info)
{
    HidDeviceAddress address;
    address.vendorId = info.vendorId;
    address.productId = info.productId;
    address.serialNumber = info.serialNumber;
    return address;
}

} // namespace motiondex
