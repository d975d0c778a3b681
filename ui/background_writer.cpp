// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "background_writer.h"

#include <QSaveFile>
#include <QtConcurrent>

namespace motiondex {

BackgroundWriter::BackgroundWriter(QObject *parent)
    : QObject(parent)
{
    m_pool.setMaxThreadCount(1);
    connect(&m_watcher, &QFutureWatcher<QString>::finished, this, [this] { emit finished(m_watcher.result()); });
}

BackgroundWriter::~BackgroundWriter()
{
    m_watcher.waitForFinished();
}

bool BackgroundWriter::start(std::function<QString()> write)
{
    if (m_watcher.isRunning())
        return false;
    m_watcher.setFuture(QtConcurrent::run(&m_pool, std::move(write)));
    return true;
}

QString BackgroundWriter::writeFile(const QString &file, const QByteArray &bytes)
{
    QSaveFile out(file);
    if (!out.open(QIODevice::WriteOnly) || out.write(bytes) != bytes.size() || !out.commit())
        return tr("%1 could not be written: %2").arg(file, out.errorString());
    return {};
}

} // namespace motiondex
