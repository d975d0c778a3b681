// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include "library_session.h"

#include <QString>

#include <functional>
#include <memory>
#include <optional>

namespace motiondex::cli {

// Exit codes of the subcommands that work on a library file.
constexpr int kExitInput = 1;
constexpr int kExitUsage = 2;

// Runs the event loop until `done` holds (or the deadline passes: false).
bool waitUntil(const std::function<bool()> &done, int timeoutMs = 600000);

// False (after saying so, and how to make one) when there is no library at `path`.
bool requireExisting(const QString &path);

// Says that the library has no lesson `name`, and which it has (how to make one when none).
void sayNoSuchLesson(const LibrarySession &session, const QString &name);

// An open library for the length of one command: the same session the desktop
// application opens, driven from the CLI's event loop.
class OpenLibrary
{
public:
    explicit OpenLibrary(const QString &path);
    ~OpenLibrary(); // its derivation is finished and saved first

    LibrarySession &session() { return *m_session; }

    // False (after printing why) when the library could not be opened.
    bool waitOpened();
    // Until the index is derived from the library as it is.
    bool waitIndexed();
    // Opened, derived and every take a row of the take table (false, after
    // printing why, when the library could not be opened or derived).
    bool waitListed();
    // Opened, derived and every take a row: the index to query, or null (after
    // printing why) when the library cannot be opened or has no indexed take.
    std::shared_ptr<const MotionIndex> waitQueryable();
    // Runs a request and waits for its answer; prints the error when it failed.
    bool request(const std::function<quint64()> &start);
    // Runs a request whose answer is `signal(request id, Answer)` (gradeAttempt's
    // attemptGraded, compareRecording's compared) and waits for it; nothing when
    // none came before waitUntil's deadline.
    template<typename Answer>
    std::optional<Answer> answer(void (LibrarySession::*signal)(quint64, const Answer &),
                                 const std::function<quint64()> &start)
    {
        std::optional<Answer> answered;
        quint64 id = 0;
        const auto connection = QObject::connect(&*m_session, signal, [&](quint64 request, const Answer &a) {
            if (request == id)
                answered = a;
        });
        id = start();
        waitUntil([&] { return answered.has_value(); });
        QObject::disconnect(connection);
        return answered;
    }

private:
    std::unique_ptr<LibrarySession> m_session;
};

} // namespace motiondex::cli
