// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "hidapi_transport.h"

#include "sysfs_report_descriptor.h"

#include <hidapi.h>

#include <QMutex>
#include <QMutexLocker>

namespace motiondex {

namespace {

// hid_init() and hid_enumerate() are not safe to call concurrently; the GUI
// enumerates while a reconnecting read thread looks for its device.
QMutex &hidapiMutex()
{
    static QMutex mutex;
    return mutex;
}

bool ensureInit(QString *error)
{
    static bool initialised = false;
    if (initialised)
        return true;
    if (hid_init() != 0) {
        if (error)
            *error = QStringLiteral("hidapi could not initialise: %1").arg(QString::fromWCharArray(hid_error(nullptr)));
        return false;
    }
    initialised = true;
    return true;
}

QString fromWide(const wchar_t *text)
{
    return text ? QString::fromWCharArray(text) : QString();
}

std::vector<HidDeviceInfo> enumerateLocked(QString *error)
{
    std::vector<HidDeviceInfo> devices;
    if (!ensureInit(error))
        return devices;
    hid_device_info *list = hid_enumerate(0, 0);
    for (hid_device_info *d = list; d; d = d->next) {
        HidDeviceInfo info;
        info.path = QString::fromLocal8Bit(d->path);
        info.vendorId = d->vendor_id;
        info.productId = d->product_id;
        info.serialNumber = fromWide(d->serial_number);
        info.manufacturer = fromWide(d->manufacturer_string);
        info.product = fromWide(d->product_string);
        info.usagePage = d->usage_page;
        info.usage = d->usage;
        info.interfaceNumber = d->interface_number;
        devices.push_back(info);
    }
    hid_free_enumeration(list);
    return devices;
}

} // namespace

HidapiTransport::HidapiTransport() = default;

HidapiTransport::~HidapiTransport()
{
    close();
}

std::vector<HidDeviceInfo> HidapiTransport::enumerate(QString *error)
{
    QMutexLocker locker(&hidapiMutex());
    return enumerateLocked(error);
}

bool HidapiTransport::open(const HidDeviceAddress &address)
{
    close();
    QMutexLocker locker(&hidapiMutex());
    const std::vector<HidDeviceInfo> devices = enumerateLocked(&m_error);
    const HidDeviceInfo *found = nullptr;
    for (const HidDeviceInfo &info : devices) {
        if (address.matches(info)) {
            found = &info;
            break;
        }
    }
    if (!found) {
        m_error = QStringLiteral("no HID device %1").arg(address.toString());
        return false;
    }
    m_device = hid_open_path(found->path.toLocal8Bit().constData());
    if (!m_device) {
        m_error = QStringLiteral("cannot open %1: %2 (is the udev rule installed? see devices/README.md)")
                      .arg(found->path, fromWide(hid_error(nullptr)));
        return false;
    }
    m_info = *found;
    m_error.clear();
    return true;
}

void HidapiTransport::close()
{
    if (m_device) {
        hid_close(m_device);
        m_device = nullptr;
    }
}

int HidapiTransport::readTimeout(std::uint8_t *buffer, std::size_t size, int timeoutMs)
{
    if (!m_device) {
        m_error = QStringLiteral("device is not open");
        return -1;
    }
    const int n = hid_read_timeout(m_device, buffer, size, timeoutMs);
    if (n < 0)
        m_error = deviceError();
    return n;
}

QByteArray HidapiTransport::reportDescriptor()
{
    QString file;
    const QByteArray descriptor = readSysfsReportDescriptor(m_info.path, &file);
    m_descriptorOrigin = file.isEmpty() ? m_info.path + QStringLiteral(" report descriptor") : file;
    return descriptor;
}

QString HidapiTransport::deviceError() const
{
    const QString text = fromWide(hid_error(m_device));
    return text.isEmpty() ? QStringLiteral("read failed") : text;
}

} // namespace motiondex
