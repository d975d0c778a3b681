// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "open_library.h"

#include "cli_common.h"
#include "library_location.h"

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
    // A server library's database is there or not: the server says so when it is opened.
    if (isServerLocation(path) || QFileInfo::exists(path))
        return true;
    err() << "error: there is no library at " << path << " (make one with 'motiondex-cli library create " << path
          << "')\n";
    return false;
}

OpenLibrary::OpenLibrary(const QString &path)
    : m_session(std::make_unique<LibrarySession>(path))
{
    // What the desktop shows in its message log, a script reads on stderr: a
    // damaged take left out, a server connection lost and made again.
    QObject::connect(&*m_session, &LibrarySession::notify, [](const Notification &notification) {
        if (notification.severity != Notification::Severity::Info)
            err() << "warning: " << notification.text << "\n";
    });
}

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

void sayNoSuchLesson(const LibrarySession &session, const QString &name)
{
    const QStringList names = session.lessonNames();
    err() << "error: the library " << session.path() << " has no lesson \"" << name << "\" ("
          << (names.isEmpty() ? QStringLiteral("it has none; make one with motiondex-cli library lesson")
                              : QStringLiteral("its lessons: %1").arg(names.join(", ")))
          << ")\n";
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

bool OpenLibrary::waitListed()
{
    if (!waitOpened() || !waitIndexed())
        return false;
    return waitUntil([this] { return !m_session->takes()->isInserting(); });
}

std::shared_ptr<const MotionIndex> OpenLibrary::waitQueryable()
{
    if (!waitListed())
        return nullptr;
    std::shared_ptr<const MotionIndex> index = m_session->snapshot();
    if (!index || index->isEmpty()) {
        err() << "error: " << m_session->path() << " has no indexed take to compare with\n";
        return nullptr;
    }
    return index;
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
