// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include <QByteArray>
#include <QString>

namespace motiondex {

// The report descriptor of a hidraw node, read from
// /sys/class/hidraw/<node>/device/report_descriptor. Debian's hidapi (0.13)
// predates hid_get_report_descriptor(), and sysfs has it for every hidraw
// device without opening it. Empty when `hidrawPath` is not a hidraw node.
QByteArray readSysfsReportDescriptor(const QString &hidrawPath, QString *sysfsFile = nullptr);

} // namespace motiondex
