// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "session_manager.h"

namespace motiondex {

SessionManager::SessionManager(QObject *parent)
    : QObject(parent)
{}

SessionManager::~SessionManager()
{
    m_current.reset();
}

LibrarySession *SessionManager::open(const QString &path)
{
    auto next = std::make_unique<LibrarySession>(path);
    std::unique_ptr<LibrarySession> previous = std::move(m_current);
    m_current = std::move(next);
    emit currentSessionChanged(m_current.get());
    previous.reset();
    return m_current.get();
}

void SessionManager::close()
{
    std::unique_ptr<LibrarySession> previous = std::move(m_current);
    emit currentSessionChanged(nullptr);
    previous.reset();
}

} // namespace motiondex
