// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

// Runs motiondex-cli (MOTIONDEX_CLI, the built executable) as a user would:
// a separate process, its exit status and both output streams.
#include <QElapsedTimer>
#include <QProcess>
#include <QString>
#include <QStringList>

#include <memory>

struct Run
{
    int code = -1;
    QString out;
    QString err;
    qint64 ms = 0;

    QString text() const
    {
        return QStringLiteral("exit %1\nstdout: %2\nstderr: %3").arg(code).arg(out.left(3000), err.left(3000));
    }
};

// motiondex-cli ARGS... (the whole command line), started.
inline std::unique_ptr<QProcess> startCommand(const QStringList &arguments)
{
    auto process = std::make_unique<QProcess>();
    process->setProgram(QStringLiteral(MOTIONDEX_CLI));
    process->setArguments(arguments);
    process->start();
    return process;
}

// Waits (up to two minutes) for a started command; a timeout kills it and says so.
inline Run finish(QProcess &process, const QElapsedTimer &timer)
{
    Run run;
    // (waitForFinished is false for a process that already ended: that one is collected.)
    if (process.error() == QProcess::FailedToStart
        || (process.state() != QProcess::NotRunning && !process.waitForFinished(120000))) {
        run.err = process.error() == QProcess::FailedToStart
                      ? QStringLiteral("(%1 did not start: %2)").arg(process.program(), process.errorString())
                      : QStringLiteral("(timed out)");
        process.kill();
        process.waitForFinished();
        return run;
    }
    run.ms = timer.elapsed();
    run.code = process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -2;
    run.out = QString::fromUtf8(process.readAllStandardOutput());
    run.err += QString::fromUtf8(process.readAllStandardError());
    return run;
}

// motiondex-cli ARGS..., to the end.
inline Run command(const QStringList &arguments)
{
    QElapsedTimer timer;
    timer.start();
    auto process = startCommand(arguments);
    return finish(*process, timer);
}
