// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include "library_types.h"

#include <QUndoCommand>

namespace motiondex {

class LibrarySession;

// The library's edits as undo commands (model: Tiled's ChangeProperties).
// Each belongs to one session's undo stack and dies with it, so an undo can
// never reach into another library.

// Relabels takes (one, a selection, or every take of a label).
class RelabelCommand : public QUndoCommand
{
public:
    RelabelCommand(LibrarySession *session, QList<qint64> ids, QStringList oldLabels, QString newLabel,
                   QString text = {});
    void redo() override;
    void undo() override;

private:
    LibrarySession *m_session;
    QList<qint64> m_ids;
    QStringList m_old;
    QString m_new;
};

// Sets the signs of a lesson (adds or removes some, makes or removes the
// lesson); undo sets the signs it had back.
class SetLessonCommand : public QUndoCommand
{
public:
    SetLessonCommand(LibrarySession *session, QString name, QStringList oldLabels, QStringList newLabels, QString text);
    void redo() override;
    void undo() override;

private:
    LibrarySession *m_session;
    QString m_name;
    QStringList m_old;
    QStringList m_new;
};

// Removes takes; undo puts them back under their ids from what the worker kept.
class DeleteTakesCommand : public QUndoCommand
{
public:
    DeleteTakesCommand(LibrarySession *session, QList<qint64> ids);
    void redo() override;
    void undo() override;

private:
    LibrarySession *m_session;
    QList<qint64> m_ids;
    UndoPayload m_payload;
};

// An import (or an enroll) that has happened: pushed once it finished, so its
// first redo does nothing; undo removes the takes it added, redo restores them.
class ImportCommand : public QUndoCommand
{
public:
    ImportCommand(LibrarySession *session, QList<qint64> ids, QString text);
    void redo() override;
    void undo() override;

private:
    LibrarySession *m_session;
    QList<qint64> m_ids;
    UndoPayload m_payload;
    bool m_done = true;
};

// Applies index parameters (the Tuning tab's Apply); undo applies the ones
// that were applied before. Either way the library stores them and rebuilds.
class ChangeParamsCommand : public QUndoCommand
{
public:
    ChangeParamsCommand(LibrarySession *session, IndexParams oldParams, IndexParams newParams);
    void redo() override;
    void undo() override;

private:
    LibrarySession *m_session;
    IndexParams m_old;
    IndexParams m_new;
};

} // namespace motiondex
