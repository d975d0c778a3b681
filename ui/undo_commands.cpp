// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "undo_commands.h"

#include "library_session.h"

#include <QCoreApplication>

namespace motiondex {

RelabelCommand::RelabelCommand(LibrarySession *session, QList<qint64> ids, QStringList oldLabels, QString newLabel,
                               QString text)
    : m_session(session)
    , m_ids(std::move(ids))
    , m_old(std::move(oldLabels))
    , m_new(std::move(newLabel))
{
    setText(!text.isEmpty() ? text
            : m_ids.size() == 1
                ? QCoreApplication::translate("Undo", "Relabel \"%1\" as \"%2\"").arg(m_old.value(0), m_new)
                : QCoreApplication::translate("Undo", "Relabel %n take(s) as \"%1\"", nullptr, int(m_ids.size()))
                      .arg(m_new));
}

void RelabelCommand::redo()
{
    m_session->relabel(m_ids, QStringList(QList<QString>(m_ids.size(), m_new)));
}

void RelabelCommand::undo()
{
    m_session->relabel(m_ids, m_old);
}

SetLessonCommand::SetLessonCommand(LibrarySession *session, QString name, QStringList oldLabels, QStringList newLabels,
                                   QString text)
    : m_session(session)
    , m_name(std::move(name))
    , m_old(std::move(oldLabels))
    , m_new(std::move(newLabels))
{
    setText(text);
}

void SetLessonCommand::redo()
{
    m_session->setLesson(m_name, m_new);
}

void SetLessonCommand::undo()
{
    m_session->setLesson(m_name, m_old);
}

DeleteTakesCommand::DeleteTakesCommand(LibrarySession *session, QList<qint64> ids)
    : m_session(session)
    , m_ids(std::move(ids))
    , m_payload(std::make_shared<StoredTakes>())
{
    setText(QCoreApplication::translate("Undo", "Delete %n take(s)", nullptr, int(m_ids.size())));
}

void DeleteTakesCommand::redo()
{
    m_session->removeTakes(m_ids, m_payload);
}

void DeleteTakesCommand::undo()
{
    // The payload was filled by the removal, which the worker ran before this request.
    m_session->restoreTakes(m_payload);
}

ImportCommand::ImportCommand(LibrarySession *session, QList<qint64> ids, QString text)
    : m_session(session)
    , m_ids(std::move(ids))
    , m_payload(std::make_shared<StoredTakes>())
{
    setText(text);
}

void ImportCommand::redo()
{
    if (std::exchange(m_done, false))
        return; // the import itself did it
    m_session->restoreTakes(m_payload);
}

void ImportCommand::undo()
{
    m_session->removeTakes(m_ids, m_payload);
}

ChangeParamsCommand::ChangeParamsCommand(LibrarySession *session, IndexParams oldParams, IndexParams newParams)
    : m_session(session)
    , m_old(std::move(oldParams))
    , m_new(std::move(newParams))
{
    setText(QCoreApplication::translate("Undo", "Change the index parameters"));
}

void ChangeParamsCommand::redo()
{
    m_session->applyParams(m_new);
}

void ChangeParamsCommand::undo()
{
    m_session->applyParams(m_old);
}

} // namespace motiondex
