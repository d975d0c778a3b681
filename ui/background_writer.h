// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include <QFutureWatcher>
#include <QObject>
#include <QThreadPool>

#include <functional>

namespace motiondex {

// Writes a panel's exports (a CSV, a printed report) on a thread of its own,
// one at a time, so that the GUI thread never does file work; `finished`
// carries the writer's error, empty when the file was written.
class BackgroundWriter : public QObject
{
    Q_OBJECT

public:
    explicit BackgroundWriter(QObject *parent = nullptr);
    ~BackgroundWriter() override; // waits for a write in progress

    bool isRunning() const { return m_watcher.isRunning(); }
    // False (and nothing started) while another write runs.
    bool start(std::function<QString()> write);

    // `bytes` to `file` whole (QSaveFile: the old file stays if the write fails).
    static QString writeFile(const QString &file, const QByteArray &bytes);

signals:
    void finished(const QString &error);

private:
    QThreadPool m_pool;
    QFutureWatcher<QString> m_watcher;
};

} // namespace motiondex
