// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "open_library.h"

#include "cli_common.h"

#include <QCoreApplication>
#include <QDeadlineTimer>
#include <QFileInfo>

namespace motiondex::cli {

bool waitUntil(const std::function<bool()> &done, int timeoutMs)
{
    QDeadlineTimer deadline(timeoutMs);
    while (!done()) {
        if (deadline.hasExpired())
            return false;
        QCoreApplication::processEvents(QEventLoop::WaitForMoreEvents, 50);
    }
    return true;
}

bool requireExisting(const QString &path)
{
    if (QFileInfo::exists(path))
        return true;
    err() << "error: there is no library at " << path << " (make one with 'motiondex-cli library create " << path
          << "')\n";
    return false;
}

OpenLibrary::OpenLibrary(const QString &path)
    : m_session(std::make_unique<LibrarySession>(path))
{}

OpenLibrary::~OpenLibrary()
{
    m_session.reset();
    LibrarySession::waitForClosedSessions();
}

bool OpenLibrary::waitOpened()
{
    waitUntil([this] { return m_session->state() != LibrarySession::State::Opening; });
    if (m_session->state() == LibrarySession::State::Failed) {
        err() << "error: " << m_session->failure() << "\n";
        return false;
    }
    return true;
}

bool OpenLibrary::waitIndexed()
{
    const bool ok = waitUntil([this] { return m_session->summary().state != IndexSummary::State::Rebuilding; });
    if (!m_session->summary().error.isEmpty()) {
        err() << "error: the index could not be derived: " << m_session->summary().error << "\n";
        return false;
    }
    return ok;
}

bool OpenLibrary::request(const std::function<quint64()> &start)
{
    bool finished = false, ok = false;
    QString error;
    quint64 id = 0;
    const auto connection = QObject::connect(&*m_session, &LibrarySession::requestFinished,
                                             [&](quint64 request, bool success, const QString &message) {
                                                 if (request != id)
                                                     return;
                                                 finished = true;
                                                 ok = success;
                                                 error = message;
                                             });
    id = start();
    waitUntil([&] { return finished; });
    QObject::disconnect(connection);
    if (!ok)
        err() << "error: " << error << "\n";
    return ok;
}

} // namespace motiondex::cli
