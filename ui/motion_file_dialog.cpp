// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "motion_file_dialog.h"

#include "readers/reader_registry.h"

#include <QFileDialog>
#include <QFileInfo>
#include <QSettings>

namespace motiondex {

namespace {

constexpr char kFolderKey[] = "files/motionFolder";

} // namespace

QString motionFileFilter()
{
    QStringList patterns;
    for (const auto &reader : ReaderRegistry::instance().readers())
        for (const std::string &ext : reader->extensions())
            patterns << QStringLiteral("*") + QString::fromStdString(ext);
    patterns.removeDuplicates();
    return QObject::tr("Motion takes (%1);;All files (*)").arg(patterns.join(QLatin1Char(' ')));
}

QString lastMotionFolder()
{
    return QSettings().value(QLatin1String(kFolderKey)).toString();
}

void rememberMotionChoice(const QString &chosen)
{
    if (!chosen.isEmpty())
        QSettings().setValue(QLatin1String(kFolderKey), QFileInfo(chosen).absolutePath());
}

QString chooseMotionFile(QWidget *parent, const QString &title)
{
    const QString file = QFileDialog::getOpenFileName(parent, title, lastMotionFolder(), motionFileFilter());
    rememberMotionChoice(file);
    return file;
}

QStringList chooseMotionFiles(QWidget *parent, const QString &title)
{
    const QStringList files = QFileDialog::getOpenFileNames(parent, title, lastMotionFolder(), motionFileFilter());
    rememberMotionChoice(files.value(0));
    return files;
}

QString chooseMotionFolder(QWidget *parent, const QString &title)
{
    const QString folder = QFileDialog::getExistingDirectory(parent, title, lastMotionFolder());
    rememberMotionChoice(folder);
    return folder;
}

} // namespace motiondex
