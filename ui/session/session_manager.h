// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include "library_session.h"

#include <QObject>

#include <memory>

namespace motiondex {

// The open library (model: Tiled's DocumentManager). Opening another one
// makes a new session and tells every panel to bind to it before the old
// session is discarded whole.
class SessionManager : public QObject
{
    Q_OBJECT

public:
    explicit SessionManager(QObject *parent = nullptr);
    ~SessionManager() override;

    LibrarySession *current() const { return m_current.get(); }
    LibrarySession *open(const QString &path);
    void close();

signals:
    // After it, nothing may keep a pointer into the previous session.
    void currentSessionChanged(motiondex::LibrarySession *session);

private:
    std::unique_ptr<LibrarySession> m_current;
};

} // namespace motiondex
