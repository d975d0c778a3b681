// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "query_runner.h"

#include <QElapsedTimer>
#include <QtConcurrent>

#include <stdexcept>

namespace motiondex {

QueryRunner::QueryRunner(SnapshotProvider provider, EmptyReason emptyReason, QObject *parent)
    : QObject(parent)
    , m_provider(std::move(provider))
    , m_emptyReason(std::move(emptyReason))
{
    qRegisterMetaType<motiondex::QueryOutcome>();
    m_pool.setMaxThreadCount(1);
    m_pool.setObjectName(QStringLiteral("query runner"));
    connect(&m_watcher, &QFutureWatcher<QueryOutcome>::finished, this, &QueryRunner::onFinished);
}

QueryRunner::~QueryRunner()
{
    m_pending.reset();
    m_watcher.waitForFinished();
    m_pool.waitForDone();
}

void QueryRunner::submit(Eigen::MatrixXd frames, const QueryOptions &options, qint64 newestSampleNs)
{
    Request request{std::move(frames), options, newestSampleNs};
    if (m_watcher.isRunning()) {
        m_pending = std::move(request);
        return;
    }
    launch(std::move(request));
}

void QueryRunner::launch(Request request)
{
    auto index = m_provider();
    const QString emptyReason = index && !index->isEmpty() ? QString() : m_emptyReason();
    const quint64 serial = ++m_serial;
    m_watcher.setFuture(QtConcurrent::run(&m_pool, [index, emptyReason, request = std::move(request), serial]() {
        QueryOutcome outcome;
        outcome.index = index;
        outcome.newestSampleNs = request.newestSampleNs;
        outcome.serial = serial;
        QElapsedTimer timer;
        timer.start();
        if (!emptyReason.isEmpty()) {
            outcome.error = emptyReason;
        } else if (index->attributes() != request.frames.cols()) {
            outcome.motionRefused = true;
            outcome.error = QObject::tr(
                                "No take of this layout: the motion has %1 channels, the library's takes have %2.")
                                .arg(request.frames.cols())
                                .arg(index->attributes());
        } else {
            try {
                outcome.result = index->query(request.frames, request.options, &outcome.profile);
            } catch (const std::invalid_argument &e) { // what the index says of a motion it cannot rank
                outcome.motionRefused = true;
                outcome.error = QObject::tr("This motion cannot be matched: %1.").arg(QString::fromUtf8(e.what()));
            } catch (const std::exception &e) {
                outcome.error = QObject::tr("No ranking for this motion: %1.").arg(QString::fromUtf8(e.what()));
            }
        }
        outcome.elapsedMs = double(timer.nsecsElapsed()) / 1e6;
        return outcome;
    }));
}

void QueryRunner::onFinished()
{
    const QueryOutcome outcome = m_watcher.result();
    ++m_completed;
    if (m_pending) {
        Request next = std::move(*m_pending);
        m_pending.reset();
        launch(std::move(next));
    }
    emit finished(outcome);
}

} // namespace motiondex
