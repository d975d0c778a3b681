// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include "hid_device_info.h"
#include "report_decoder.h"

#include <QByteArray>
#include <QString>

#include <optional>
#include <utility>
#include <vector>

namespace motiondex {

// A device's input report described in JSON (format in devices/README.md):
// either an explicit channel list (byte offset, bits, signedness, endianness,
// scale, offset, name) or "layout": "descriptor" with a usage filter, for
// families of devices that describe themselves (joysticks, gamepads).
struct DeviceProfile
{
    enum class Layout { Channels, Descriptor };

    QString name;
    QString documentation; // where the report format is documented
    QString file;          // where the profile was loaded from
    std::optional<quint16> vendorId;
    std::optional<quint16> productId;
    std::vector<std::pair<quint16, quint16>> applicationUsages; // (usage page, usage)
    double nominalRate = 0.0;
    Layout layout = Layout::Channels;
    std::vector<ChannelLayout> channels;
    ReportDecoder::DescriptorFilter filter;

    // Throws InputError naming `file` and the JSON field. Bounded: at most
    // 1 MiB of JSON, limits::kMaxDeviceChannels channels within
    // limits::kMaxReportBytes, names of limits::kMaxNameLength bytes, 256
    // match usages and 256 include ranges.
    static DeviceProfile fromJson(const QByteArray &json, const QString &file);
    static DeviceProfile load(const QString &file);

    // 0: does not apply; 1: matches the kind of device; 2: matches VID:PID.
    int matchScore(const HidDeviceInfo &info, const ReportDescriptor *descriptor) const;
    // Throws InputError when a descriptor layout has no descriptor to work on.
    ReportDecoder makeDecoder(const ReportDescriptor *descriptor) const;
};

// Built-in profiles (embedded as Qt resources, so nothing has to be found on
// disk), then the user's folder and $MOTIONDEX_DEVICE_PROFILES, which are
// consulted first so that a user profile overrides a built-in one.
class DeviceProfileLibrary
{
public:
    // Paths in lookup order: $MOTIONDEX_DEVICE_PROFILES (':'-separated),
    // userProfileDirectory(), ":/motiondex/devices".
    static QStringList searchPaths();
    static QString userProfileDirectory(); // <AppDataLocation>/devices
    static const QString BuiltinDirectory;

    // Loads every *.json of searchPaths(); bad files go to errors().
    static DeviceProfileLibrary standard();

    void loadDirectory(const QString &directory);
    void add(DeviceProfile profile) { m_profiles.push_back(std::move(profile)); }

    const std::vector<DeviceProfile> &profiles() const { return m_profiles; }
    const QStringList &errors() const { return m_errors; }
    const DeviceProfile *find(const QString &name) const;
    // Highest score wins; on a tie the earlier (user) profile wins. nullptr
    // when none applies: the device is then decoded from its descriptor.
    const DeviceProfile *bestMatch(const HidDeviceInfo &info, const ReportDescriptor *descriptor) const;

private:
    std::vector<DeviceProfile> m_profiles;
    QStringList m_errors;
};

} // namespace motiondex
