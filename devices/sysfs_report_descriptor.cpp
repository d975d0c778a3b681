// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "sysfs_report_descriptor.h"

#include <QFile>
#include <QFileInfo>

namespace motiondex {

QByteArray readSysfsReportDescriptor(const QString &hidrawPath, QString *sysfsFile)
{
    // hidapi's hidraw paths are /dev/hidrawN; the sysfs class entry has the
    // same name whether the node is reached through a symlink or not.
    const QString node = QFileInfo(QFileInfo(hidrawPath).canonicalFilePath().isEmpty()
                                       ? hidrawPath
                                       : QFileInfo(hidrawPath).canonicalFilePath())
                             .fileName();
    if (!node.startsWith(QLatin1String("hidraw")))
        return {};
    const QString file = QStringLiteral("/sys/class/hidraw/%1/device/report_descriptor").arg(node);
    if (sysfsFile)
        *sysfsFile = file;
    QFile f(file);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    // sysfs reports a size of 4096 for every attribute; read until EOF.
    return f.readAll();
}

} // namespace motiondex
