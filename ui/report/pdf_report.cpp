// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "pdf_report.h"

#include <QGuiApplication>
#include <QPdfWriter>
#include <QSaveFile>

namespace motiondex::report {

QString writePdf(const QString &path, const QString &title, const std::function<void(QPagedPaintDevice &)> &paint)
{
    if (!qobject_cast<QGuiApplication *>(QCoreApplication::instance()))
        return path + QStringLiteral(": a report needs a QGuiApplication to lay out its text");
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        return path + QStringLiteral(": cannot be written: ") + file.errorString();
    {
        QPdfWriter writer(&file);
        writer.setResolution(300);
        writer.setTitle(title);
        writer.setCreator(QStringLiteral("MotionDex"));
        paint(writer);
    } // the writer finishes the document here
    if (file.error() != QFileDevice::NoError || file.size() == 0) {
        file.cancelWriting();
        return path + QStringLiteral(": the report could not be written: ") + file.errorString();
    }
    if (!file.commit())
        return path + QStringLiteral(": cannot be written: ") + file.errorString();
    return {};
}

} // namespace motiondex::report
