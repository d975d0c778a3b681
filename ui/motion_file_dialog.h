// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include <QString>
#include <QStringList>

class QWidget;

namespace motiondex {

// The dialogs that choose motion to read: files to import, a take to replay, a
// recording to compare, attempts to grade. They share the readers' filter and
// open where the last of them left off, also after a restart: a teacher grades
// one session's attempts after another from the same folder, and importing
// tctodd1 then tctodd2 should not start from the working directory each time.
QString motionFileFilter(); // "Motion takes (*.tsd *.c3d …);;All files (*)"
QString chooseMotionFile(QWidget *parent, const QString &title);
QStringList chooseMotionFiles(QWidget *parent, const QString &title);
QString chooseMotionFolder(QWidget *parent, const QString &title);

// Where the next of those dialogs opens (empty: the working directory; a folder
// since removed is the dialog's to handle), and what a choice changes: the
// folder that holds the chosen file or folder (after importing tctodd1 the next
// import is likely its sibling). Kept in QSettings; nothing is read from disk.
QString lastMotionFolder();
void rememberMotionChoice(const QString &chosen);

} // namespace motiondex
