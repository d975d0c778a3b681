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

// An edit the library's worker carries out: redo() and undo() post requests
// and return at once. The worker may refuse a redo (its store could not write
// it, or the values are out of range); the library is then as before, and the
// edit must not stay on the stack as if it had happened (dropIfRefused).
class LibraryEdit : public QUndoCommand
{
public:
    void redo() final { m_applied = apply(); }
    void undo() final { revert(); }
    // `request` was refused by the worker: when it is this edit's last redo,
    // the edit becomes obsolete (QUndoStack then removes it without undoing it)
    // and the answer is true.
    bool dropIfRefused(quint64 request);

protected:
    explicit LibraryEdit(LibrarySession *session)
        : m_session(session)
    {}
    virtual quint64 apply() = 0; // the request posted, 0 when there was nothing to do
    virtual void revert() = 0;

    LibrarySession *m_session;

private:
    quint64 m_applied = 0;
};

// Relabels takes (one, a selection, or every take of a label).
class RelabelCommand : public LibraryEdit
{
public:
    RelabelCommand(LibrarySession *session, QList<qint64> ids, QStringList oldLabels, QString newLabel,
                   QString text = {});

private:
    quint64 apply() override;
    void revert() override;

    QList<qint64> m_ids;
    QStringList m_old;
    QString m_new;
};

// Sets the signs of a lesson (adds or removes some, makes or removes the
// lesson); undo sets the signs it had back.
class SetLessonCommand : public LibraryEdit
{
public:
    SetLessonCommand(LibrarySession *session, QString name, QStringList oldLabels, QStringList newLabels, QString text);

private:
    quint64 apply() override;
    void revert() override;

    QString m_name;
    QStringList m_old;
    QStringList m_new;
};

// Removes takes; undo puts them back under their ids from what the worker kept.
class DeleteTakesCommand : public LibraryEdit
{
public:
    DeleteTakesCommand(LibrarySession *session, QList<qint64> ids);

private:
    quint64 apply() override;
    void revert() override;

    QList<qint64> m_ids;
    UndoPayload m_payload;
};

// An import (or an enroll) that has happened: pushed once it finished, so its
// first redo does nothing; undo removes the takes it added, redo restores them.
class ImportCommand : public LibraryEdit
{
public:
    ImportCommand(LibrarySession *session, QList<qint64> ids, QString text);

private:
    quint64 apply() override;
    void revert() override;

    QList<qint64> m_ids;
    UndoPayload m_payload;
    bool m_done = true;
};

// Applies index parameters (the Tuning tab's Apply); undo applies the ones
// that were applied before. Either way the library stores them and rebuilds.
class ChangeParamsCommand : public LibraryEdit
{
public:
    ChangeParamsCommand(LibrarySession *session, IndexParams oldParams, IndexParams newParams);

private:
    quint64 apply() override;
    void revert() override;

    IndexParams m_old;
    IndexParams m_new;
};

} // namespace motiondex
