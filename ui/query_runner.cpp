#include "query_runner.h"

#include <QElapsedTimer>
#include <QtConcurrent>

namespace motiondex {

QueryRunner::QueryRunner(SnapshotProvider provider, QObject *parent)
    : QObject(parent)
    , m_provider(std::move(provider))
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

void QueryRunner::submit(Eigen::MatrixXd window, int topK, qint64 newestSampleNs)
{
    Request request{std::move(window), topK, newestSampleNs};
    if (m_watcher.isRunning()) {
        m_pending = std::move(request);
        return;
    }
    launch(std::move(request));
}

void QueryRunner::launch(Request request)
{
    auto index = m_provider();
    const quint64 serial = ++m_serial;
    m_watcher.setFuture(QtConcurrent::run(&m_pool, [index, request = std::move(request), serial]() {
        QueryOutcome outcome;
        outcome.index = index;
        outcome.newestSampleNs = request.newestSampleNs;
        outcome.serial = serial;
        QElapsedTimer timer;
        timer.start();
        if (!index || index->isEmpty()) {
            outcome.error = QObject::tr("The library is empty: enroll or import takes to match against.");
        } else if (index->attributes() != request.window.cols()) {
            outcome.error = QObject::tr("The motion has %1 channels but the library's takes have %2.")
                                .arg(request.window.cols()).arg(index->attributes());
        } else {
            try {
                outcome.result = index->query(computeSignature(request.window), request.topK, true);
            } catch (const std::exception &e) {
                outcome.error = QObject::tr("No ranking for this motion: %1").arg(QString::fromUtf8(e.what()));
            }
        }
        outcome.elapsedMs = timer.nsecsElapsed() / 1e6;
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
