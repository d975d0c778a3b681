// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include "motion_index.h"

#include <QFutureWatcher>
#include <QObject>
#include <QThreadPool>

#include <functional>
#include <memory>
#include <optional>

namespace motiondex {

struct QueryOutcome
{
    std::shared_ptr<const MotionIndex> index; // the snapshot that answered (for explain())
    QueryResult result;
    PsiProfile profile; // the query's, for explain()
    QString error;      // why there is no ranking: the library is empty, the motion is still, ...
    // The error is the motion's own: its channel layout is not the library's, or
    // the index cannot rank it (too short, held still). That is a "no match"; the
    // other errors (the library opening, empty or rebuilding) are not a judgement.
    bool motionRefused = false;
    qint64 newestSampleNs = 0; // timestamp of the last frame in the queried window
    double elapsedMs = 0.0;
    quint64 serial = 0;

    bool hasResult() const { return error.isEmpty() && index; }
};

// Runs queries on a thread of its own pool against the current index snapshot.
// At most one query is in flight; a newer request replaces a waiting one, so
// a 100 Hz stream yields as many rankings as the machine can produce and never
// a backlog. Not the global pool: Qt's raster engine splits large image
// operations into pieces on QThreadPool::globalInstance() and the GUI thread
// waits for them, so a query there would stall painting.
class QueryRunner : public QObject
{
    Q_OBJECT

public:
    using SnapshotProvider = std::function<std::shared_ptr<const MotionIndex>()>;
    // Why an empty snapshot is empty ("the index is being built", "the library is empty").
    using EmptyReason = std::function<QString()>;

    QueryRunner(SnapshotProvider provider, EmptyReason emptyReason, QObject *parent = nullptr);
    ~QueryRunner() override;

    void submit(Eigen::MatrixXd frames, const QueryOptions &options, qint64 newestSampleNs = 0);
    bool isBusy() const { return m_watcher.isRunning(); }
    quint64 completed() const { return m_completed; }

signals:
    void finished(const motiondex::QueryOutcome &outcome);

private:
    struct Request
    {
        Eigen::MatrixXd frames;
        QueryOptions options;
        qint64 newestSampleNs = 0;
    };
    void launch(Request request);
    void onFinished();

    SnapshotProvider m_provider;
    EmptyReason m_emptyReason;
    QThreadPool m_pool;
    QFutureWatcher<QueryOutcome> m_watcher;
    std::optional<Request> m_pending;
    quint64 m_serial = 0;
    quint64 m_completed = 0;
};

} // namespace motiondex

Q_DECLARE_METATYPE(motiondex::QueryOutcome)
