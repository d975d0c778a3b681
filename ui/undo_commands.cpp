// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "undo_commands.h"

#include "library_session.h"

#include <QCoreApplication>

namespace motiondex {

bool LibraryEdit::dropIfRefused(quint64 request)
{
    if (request == 0 || request != m_applied)
        return false;
    setObsolete(true);
    return true;
}

RelabelCommand::RelabelCommand(LibrarySession *session, QList<qint64> ids, QStringList oldLabels, QString newLabel,
                               QString text)
    : LibraryEdit(session)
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

quint64 RelabelCommand::apply()
{
    return m_session->relabel(m_ids, QStringList(QList<QString>(m_ids.size(), m_new)));
}

void RelabelCommand::revert()
{
    m_session->relabel(m_ids, m_old);
}

SetLessonCommand::SetLessonCommand(LibrarySession *session, QString name, QStringList oldLabels, QStringList newLabels,
                                   QString text)
    : LibraryEdit(session)
    , m_name(std::move(name))
    , m_old(std::move(oldLabels))
    , m_new(std::move(newLabels))
{
    setText(text);
}

quint64 SetLessonCommand::apply()
{
    return m_session->setLesson(m_name, m_new);
}

void SetLessonCommand::revert()
{
    m_session->setLesson(m_name, m_old);
}

DeleteTakesCommand::DeleteTakesCommand(LibrarySession *session, QList<qint64> ids)
    : LibraryEdit(session)
    , m_ids(std::move(ids))
    , m_payload(std::make_shared<StoredTakes>())
{
    setText(QCoreApplication::translate("Undo", "Delete %n take(s)", nullptr, int(m_ids.size())));
}

quint64 DeleteTakesCommand::apply()
{
    return m_session->removeTakes(m_ids, m_payload);
}

void DeleteTakesCommand::revert()
{
    // The payload was filled by the removal, which the worker ran before this request.
    m_session->restoreTakes(m_payload);
}

ImportCommand::ImportCommand(LibrarySession *session, QList<qint64> ids, QString text)
    : LibraryEdit(session)
    , m_ids(std::move(ids))
    , m_payload(std::make_shared<StoredTakes>())
{
    setText(text);
}

quint64 ImportCommand::apply()
{
    if (std::exchange(m_done, false))
        return 0; // the import itself did it
    return m_session->restoreTakes(m_payload);
}

void ImportCommand::revert()
{
    m_session->removeTakes(m_ids, m_payload);
}

ChangeParamsCommand::ChangeParamsCommand(LibrarySession *session, IndexParams oldParams, IndexParams newParams)
    : LibraryEdit(session)
    , m_old(std::move(oldParams))
    , m_new(std::move(newParams))
{
    setText(QCoreApplication::translate("Undo", "Change the index parameters"));
}

quint64 ChangeParamsCommand::apply()
{
    return m_session->applyParams(m_new);
}

void ChangeParamsCommand::revert()
{
    m_session->applyParams(m_old);
}

} // namespace motiondex
