// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "library_session.h"

#include "library_location.h"
#include "library_worker.h"
#include "query_export.h"

#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QMutex>
#include <QtConcurrent>
#include <QThread>

namespace motiondex {

namespace {

// Threads of closed sessions, still finishing their queued work.
QMutex closingMutex;
QList<QThread *> closingThreads;

} // namespace

LibrarySession::LibrarySession(const QString &path, QObject *parent)
    : QObject(parent)
    , m_path(path)
{
    qRegisterMetaType<motiondex::SweepResult>();
    qRegisterMetaType<motiondex::RecallChoice>();
    qRegisterMetaType<motiondex::PracticeHistory>();
    m_takes = new TakeTableModel(this);
    m_filter = new TakeFilterModel(this);
    m_filter->setSourceModel(m_takes);
    m_matches = new MatchModel(this);
    m_trace = new TraceModel(this);
    m_backgroundPool.setMaxThreadCount(1);
    m_backgroundPool.setObjectName(QStringLiteral("session background"));

    m_thread = new QThread;
    m_thread->setObjectName(QStringLiteral("library worker"));
    m_worker = new LibraryWorker;
    m_toWorker = (new CallInbox(m_worker))->poster(); // moves to the thread with the worker
    m_worker->moveToThread(m_thread);
    m_fromWorker = new CallInbox(this);
    // Deliberately not at a lower priority: measured under competing load, a
    // niced worker made the GUI thread wait longer (priority inversion on the
    // locks both take: malloc arenas, event queues, the snapshot mutex).
    m_thread->start();
    LibraryWorker *worker = m_worker;
    m_runner = new QueryRunner([worker] { return worker->snapshot(); }, [this] { return emptyReason(); }, this);
    connect(m_runner, &QueryRunner::finished, this, [this](const QueryOutcome &outcome) {
        m_lastOutcome = outcome;
        if (outcome.hasResult()) {
            m_matches->setMatches(outcome.result.matches);
            m_trace->setTrace(outcome.result.trace);
        } else {
            m_matches->setMatches({});
            m_trace->setTrace({});
        }
        emit queryFinished(outcome);
    });
    connectWorker();
    post([w = m_worker, path] { w->open(path); });
}

LibrarySession::~LibrarySession()
{
    cancelBackgroundWork();
    if (m_sweep)
        m_sweep->waitForFinished();
    if (m_recall)
        m_recall->waitForFinished();
    delete m_runner; // waits for a query in flight
    m_runner = nullptr;
    // Nothing the worker still sends reaches this session's models.
    delete m_fromWorker;
    m_fromWorker = nullptr;
    // The worker finishes what is queued (a relabel just made stays made), then
    // waits for its derivation and closes the store on its own thread; the GUI
    // thread does not wait for it.
    QThread *thread = m_thread;
    LibraryWorker *worker = m_worker;
    {
        QMutexLocker lock(&closingMutex);
        closingThreads.append(thread);
    }
    m_toWorker.post([worker, thread] {
        worker->shutdown();
        worker->deleteLater(); // deleted as its thread finishes
        thread->quit();
    });
    QObject::connect(thread, &QThread::finished, thread, [thread] {
        {
            QMutexLocker lock(&closingMutex);
            closingThreads.removeAll(thread);
        }
        thread->deleteLater();
    });
}

void LibrarySession::waitForClosedSessions()
{
    QList<QThread *> threads;
    {
        QMutexLocker lock(&closingMutex);
        threads = closingThreads;
        closingThreads.clear();
    }
    for (QThread *thread : threads) {
        thread->wait();
        delete thread;
    }
}

template<typename F> void LibrarySession::post(F &&call)
{
    m_toWorker.post(std::forward<F>(call));
}

QString LibrarySession::displayName() const
{
    return locationDisplayName(m_path);
}

QString LibrarySession::filterText() const
{
    return m_filter->filterRegularExpression().pattern();
}

void LibrarySession::setFilterText(const QString &text)
{
    m_filter->setFilterFixedString(text);
}

std::shared_ptr<const MotionIndex> LibrarySession::snapshot() const
{
    return m_worker->snapshot();
}

bool LibrarySession::isSweeping() const
{
    return (m_sweep && m_sweep->isRunning()) || (m_recall && m_recall->isRunning());
}

bool LibrarySession::isQueryBusy() const
{
    return m_runner && m_runner->isBusy();
}

QString LibrarySession::emptyReason() const
{
    // Called from the query runner's submit, on this (the GUI) thread.
    switch (m_state) {
    case State::Opening: return tr("The library is still opening.");
    case State::Failed: return tr("No library is open.");
    case State::Ready: break;
    }
    if (m_takes->totalCount() == 0)
        return tr("The library is empty: enroll or import takes to match against.");
    if (m_summary.state == IndexSummary::State::Rebuilding)
        return tr("The index is being built; matches appear when it is ready.");
    if (m_summary.unindexed >= std::size_t(m_takes->totalCount()))
        return tr("None of the library's takes can be indexed (see the Indexed column).");
    return tr("The index is empty.");
}

void LibrarySession::connectWorker()
{
    // The worker's signals arrive through this session's inbox (call_inbox.h: why not queued connections).
    const auto reemit = [this](auto signal) {
        return [this, signal](const auto &...args) { (this->*signal)(args...); };
    };
    CallInbox *in = m_fromWorker;
    in->relay(m_worker, &LibraryWorker::opened,
              [this](const QString &path, const QList<TakeInfo> &takes, const IndexParams &params,
                     const QString &readOnlyReason,
                     const LibraryLayout &layout) { onOpened(path, takes, params, readOnlyReason, layout); });
    in->relay(m_worker, &LibraryWorker::openFailed, [this](const QString &, const QString &message) {
        m_state = State::Failed;
        m_failure = message;
        emit openFailed(message);
    });
    TakeTableModel *takes = m_takes;
    in->relay(m_worker, &LibraryWorker::takesAdded, [takes](const QList<TakeInfo> &t) { takes->add(t); });
    in->relay(m_worker, &LibraryWorker::takesRemoved, [takes](const QList<qint64> &ids) { takes->remove(ids); });
    in->relay(m_worker, &LibraryWorker::labelsChanged,
              [takes](const QList<qint64> &ids, const QStringList &labels) { takes->setLabels(ids, labels); });
    in->relay(m_worker, &LibraryWorker::takeStatusChanged, [takes](const QList<TakeInfo> &t) { takes->setStatus(t); });
    in->relay(m_worker, &LibraryWorker::layoutChanged, [this](const LibraryLayout &layout) {
        m_layout = layout;
        emit layoutChanged(layout);
    });
    in->relay(m_worker, &LibraryWorker::lessonsChanged, [this](const QList<Lesson> &lessons) {
        m_lessons = lessons;
        m_takes->setLessons(lessons);
        emit lessonsChanged();
    });
    in->relay(m_worker, &LibraryWorker::paramsChanged, [this](const IndexParams &params) {
        m_params = params;
        emit paramsChanged(params);
    });
    in->relay(m_worker, &LibraryWorker::indexChanged, [this](const IndexSummary &summary) {
        m_summary = summary;
        emit indexChanged(summary);
    });
    in->relay(m_worker, &LibraryWorker::importProgress, reemit(&LibrarySession::importProgress));
    in->relay(m_worker, &LibraryWorker::importFinished, reemit(&LibrarySession::importFinished));
    in->relay(m_worker, &LibraryWorker::requestFinished, [this](quint64 request, bool ok, const QString &error) {
        m_paramsInFlight.erase(request);
        emit requestFinished(request, ok, error);
    });
    in->relay(m_worker, &LibraryWorker::takeFetched, reemit(&LibrarySession::takeFetched));
    in->relay(m_worker, &LibraryWorker::checkFinished, reemit(&LibrarySession::checkFinished));
    in->relay(m_worker, &LibraryWorker::attemptGraded, reemit(&LibrarySession::attemptGraded));
    in->relay(m_worker, &LibraryWorker::compared, reemit(&LibrarySession::compared));
    in->relay(m_worker, &LibraryWorker::practiceHistoryRead, reemit(&LibrarySession::practiceHistoryRead));
    in->relay(m_worker, &LibraryWorker::notify, reemit(&LibrarySession::notify));
}

void LibrarySession::onOpened(const QString &, const QList<TakeInfo> &takes, const IndexParams &params,
                              const QString &readOnlyReason, const LibraryLayout &layout)
{
    m_params = params;
    m_readOnlyReason = readOnlyReason;
    m_layout = layout;
    m_takes->reset(takes);
    m_state = State::Ready;
    emit paramsChanged(params);
    emit layoutChanged(layout);
    emit opened();
}

LibrarySession::ImportRequest LibrarySession::importPaths(const QStringList &paths, const LoadOptions &options,
                                                          const QString &performer)
{
    ImportRequest request{m_nextRequest++, makeCancelToken()};
    post([w = m_worker, id = request.id, paths, options, performer, cancel = request.cancel] {
        w->importFiles(id, paths, options, performer, cancel);
    });
    return request;
}

quint64 LibrarySession::enroll(std::vector<Take> takes)
{
    const quint64 id = m_nextRequest++;
    // Moved to the worker: the GUI thread never copies the frames again.
    post([w = m_worker, id, takes = std::move(takes)]() mutable { w->addTakes(id, std::move(takes)); });
    return id;
}

quint64 LibrarySession::removeTakes(const QList<qint64> &ids, UndoPayload payload)
{
    const quint64 id = m_nextRequest++;
    post([w = m_worker, id, ids, payload] { w->removeTakes(id, ids, payload); });
    return id;
}

quint64 LibrarySession::restoreTakes(UndoPayload payload)
{
    const quint64 id = m_nextRequest++;
    post([w = m_worker, id, payload] { w->restoreTakes(id, payload); });
    return id;
}

quint64 LibrarySession::relabel(const QList<qint64> &ids, const QStringList &labels)
{
    const quint64 id = m_nextRequest++;
    post([w = m_worker, id, ids, labels] { w->relabel(id, ids, labels); });
    return id;
}

quint64 LibrarySession::applyParams(const IndexParams &params, bool persist)
{
    const quint64 id = m_nextRequest++;
    m_paramsInFlight.emplace(id, params);
    post([w = m_worker, id, params, persist] { w->setParams(id, params, persist); });
    return id;
}

const IndexParams &LibrarySession::intendedParams() const
{
    return m_paramsInFlight.empty() ? m_params : m_paramsInFlight.rbegin()->second;
}

void LibrarySession::rebuild()
{
    post([w = m_worker] { w->rederive(); });
}

quint64 LibrarySession::fetchTake(qint64 take)
{
    const quint64 id = m_nextRequest++;
    post([w = m_worker, id, take] { w->fetchTake(id, take); });
    return id;
}

quint64 LibrarySession::gradeAttempt(const QString &file, const LoadOptions &options, const QString &target)
{
    const quint64 id = m_nextRequest++;
    post([w = m_worker, id, file, options, target] { w->gradeAttempt(id, file, options, std::nullopt, target); });
    return id;
}

quint64 LibrarySession::gradeAttempt(Take take, const QString &name, const QString &target)
{
    const quint64 id = m_nextRequest++;
    post([w = m_worker, id, name, target, take = std::optional<Take>(std::move(take))] {
        w->gradeAttempt(id, name, LoadOptions{}, take, target);
    });
    return id;
}

quint64 LibrarySession::compareRecording(const QString &file, const LoadOptions &options,
                                         const ComparisonQuestion &question)
{
    const quint64 id = m_nextRequest++;
    post([w = m_worker, id, file, options, question] {
        w->compareRecording(id, file, options, std::nullopt, question);
    });
    return id;
}

quint64 LibrarySession::compareRecording(Take take, const QString &name, const ComparisonQuestion &question)
{
    const quint64 id = m_nextRequest++;
    post([w = m_worker, id, name, question, take = std::optional<Take>(std::move(take))] {
        w->compareRecording(id, name, LoadOptions{}, take, question);
    });
    return id;
}

quint64 LibrarySession::saveRecords(const std::vector<std::pair<QString, QJsonObject>> &records)
{
    const quint64 id = m_nextRequest++;
    post([w = m_worker, id, records] { w->saveRecords(id, records); });
    return id;
}

quint64 LibrarySession::readPracticeHistory(const QString &performer, const QDateTime &except)
{
    const quint64 id = m_nextRequest++;
    post([w = m_worker, id, performer, except] { w->readPracticeHistory(id, performer, except); });
    return id;
}

quint64 LibrarySession::setLesson(const QString &name, const QStringList &labels)
{
    const quint64 id = m_nextRequest++;
    post([w = m_worker, id, name, labels = lessonLabels(labels)] { w->setLesson(id, name, labels); });
    return id;
}

std::optional<Lesson> LibrarySession::lesson(const QString &name) const
{
    for (const Lesson &l : m_lessons)
        if (l.name == name)
            return l;
    return std::nullopt;
}

QStringList LibrarySession::labelsOfLesson(const QString &name) const
{
    return lesson(name).value_or(Lesson{}).labels;
}

QStringList LibrarySession::lessonNames() const
{
    QStringList names;
    for (const Lesson &l : m_lessons)
        names << l.name;
    return names;
}

quint64 LibrarySession::exportTakes(const QList<qint64> &ids, const QString &file)
{
    const quint64 id = m_nextRequest++;
    post([w = m_worker, id, ids, file] { w->exportTakes(id, ids, file); });
    return id;
}

quint64 LibrarySession::exportQuery(QueryExport what, const QString &file)
{
    const quint64 id = m_nextRequest++;
    if (!m_lastOutcome.hasResult()) {
        // Answered from the worker all the same, so that the id is known before the answer.
        post([w = m_worker, id] {
            emit w->requestFinished(id, false, LibraryWorker::tr("There is no query result to export yet."));
        });
        return id;
    }
    const QueryResult &result = m_lastOutcome.result;
    const auto sourceOf = [this](qint64 take) {
        const int row = m_takes->rowOf(take);
        return row >= 0 ? m_takes->at(row).source : QString();
    };
    const bool json = file.endsWith(QLatin1String(".json"), Qt::CaseInsensitive);
    QByteArray bytes;
    if (what == QueryExport::Matches)
        bytes = json ? QJsonDocument(queryResultJson(result, sourceOf)).toJson() : matchesCsv(result, sourceOf);
    else
        bytes = json ? QJsonDocument(queryResultJson(result, sourceOf).value("trace").toArray()).toJson()
                     : traceCsv(result);
    const QString described = what == QueryExport::Matches ? tr("%n match(es)", nullptr, int(result.matches.size()))
                                                           : tr("the trace");
    post([w = m_worker, id, file, bytes, described] { w->writeExport(id, file, bytes, described); });
    return id;
}

quint64 LibrarySession::check()
{
    const quint64 id = m_nextRequest++;
    post([w = m_worker, id] { w->check(id); });
    return id;
}

void LibrarySession::query(Eigen::MatrixXd frames, const QueryOptions &options, qint64 newestSampleNs)
{
    m_runner->submit(std::move(frames), options, newestSampleNs);
}

void LibrarySession::runSweep()
{
    if (isSweeping())
        return;
    if (!m_sweep) {
        m_sweep = new QFutureWatcher<SweepResult>(this);
        connect(m_sweep, &QFutureWatcherBase::progressValueChanged, this,
                [this](int value) { emit sweepProgress(value, m_sweep->progressMaximum()); });
        connect(m_sweep, &QFutureWatcherBase::finished, this, [this] {
            if (m_sweep->future().resultCount() > 0) {
                m_lastSweep = m_sweep->result();
                emit sweepFinished(m_lastSweep);
            }
        });
    }
    m_sweep->setFuture(
        QtConcurrent::run(&m_backgroundPool, &motiondex::runSweep, m_worker->librarySnapshot(), m_params));
}

void LibrarySession::chooseForRecall(double targetRecall)
{
    if (isSweeping())
        return;
    if (!m_recall) {
        m_recall = new QFutureWatcher<RecallChoice>(this);
        connect(m_recall, &QFutureWatcherBase::progressValueChanged, this,
                [this](int value) { emit sweepProgress(value, m_recall->progressMaximum()); });
        connect(m_recall, &QFutureWatcherBase::finished, this, [this] {
            if (m_recall->future().resultCount() > 0)
                emit recallChoiceFinished(m_recall->result());
        });
    }
    m_recall->setFuture(QtConcurrent::run(&m_backgroundPool, &motiondex::runRecallTuning, m_worker->librarySnapshot(),
                                          m_params, targetRecall));
}

void LibrarySession::cancelBackgroundWork()
{
    if (m_sweep)
        m_sweep->cancel();
    if (m_recall)
        m_recall->cancel();
}

} // namespace motiondex
