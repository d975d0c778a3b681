// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include "call_inbox.h"
#include "comparison.h"
#include "library_types.h"
#include "match_model.h"
#include "practice_attempt.h"
#include "query_runner.h"
#include "session_records.h"
#include "sweep.h"
#include "take_loader.h"
#include "take_table_model.h"

#include <QFutureWatcher>
#include <QObject>
#include <QThreadPool>

#include <map>
#include <memory>

class QThread;

namespace motiondex {

class LibraryWorker;

// One open library, everything that belongs to it and nothing else (model:
// Tiled's Document). It owns the worker thread (store, moments, index), the
// parameters as the library stores them, the take table and its search
// filter, the current query's matches and trace, and the last sweep.
// Opening another library makes a new session; the old one is discarded
// whole, so no id, result or setting of one library can show in another.
//
// Lives in the GUI thread (or the CLI's main thread). Every request returns
// an id that its answer carries.
class LibrarySession : public QObject
{
    Q_OBJECT

public:
    enum class State { Opening, Ready, Failed };

    explicit LibrarySession(const QString &path, QObject *parent = nullptr);
    ~LibrarySession() override;

    // Sessions being closed finish their queued work (a relabel just made, a
    // derivation) on their own thread; call before the process exits.
    static void waitForClosedSessions();

    State state() const { return m_state; }
    bool isReady() const { return m_state == State::Ready; }
    QString path() const { return m_path; }
    QString displayName() const;
    QString failure() const { return m_failure; }
    bool isReadOnly() const { return !m_readOnlyReason.isEmpty(); }
    // Why the library cannot be changed (a file's permissions, a server role); empty when it can.
    QString readOnlyReason() const { return m_readOnlyReason; }
    const LibraryLayout &layout() const { return m_layout; }
    // The library's lessons (session_records.h), in name order, as the worker last read them.
    const QList<Lesson> &lessons() const { return m_lessons; }
    std::optional<Lesson> lesson(const QString &name) const;
    QStringList labelsOfLesson(const QString &name) const; // its signs; none when there is no such lesson
    QStringList lessonNames() const;

    TakeTableModel *takes() const { return m_takes; }
    TakeFilterModel *filteredTakes() const { return m_filter; }
    MatchModel *matches() const { return m_matches; }
    TraceModel *trace() const { return m_trace; }
    QString filterText() const;
    void setFilterText(const QString &text);

    // The parameters the library stores and its index was (or is being) built with.
    const IndexParams &params() const { return m_params; }
    // What the library will use once the worker has the requests in flight:
    // the latest applyParams() not yet answered, else params(). An undoable edit
    // records this as its "before", so that two quick Applies undo one at a time.
    const IndexParams &intendedParams() const;
    const IndexSummary &summary() const { return m_summary; }
    std::shared_ptr<const MotionIndex> snapshot() const;
    const QueryOutcome &lastOutcome() const { return m_lastOutcome; }
    const SweepResult &lastSweep() const { return m_lastSweep; }
    bool isSweeping() const;

    // Requests.
    struct ImportRequest
    {
        quint64 id = 0;
        CancelToken cancel;
    };
    ImportRequest importPaths(const QStringList &paths, const LoadOptions &options = {}, const QString &performer = {});
    quint64 enroll(std::vector<Take> takes);
    quint64 removeTakes(const QList<qint64> &ids, UndoPayload payload = {});
    quint64 restoreTakes(UndoPayload payload);
    quint64 relabel(const QList<qint64> &ids, const QStringList &labels);
    quint64 applyParams(const IndexParams &params, bool persist = true);
    void rebuild();
    quint64 fetchTake(qint64 id);
    quint64 exportTakes(const QList<qint64> &ids, const QString &file);
    // Writes the last query's answer to `file`, JSON when its name ends in
    // .json, else CSV: its matches with the verdict (query_export.h), or its
    // tree trace. Fails (requestFinished) when there is no answer to export.
    quint64 exportQuery(QueryExport what, const QString &file);
    quint64 check();
    // A practice attempt graded against `target` on the worker thread (file
    // read there too); answered by attemptGraded. The second form grades a take
    // already in memory (a recording), called `name`.
    quint64 gradeAttempt(const QString &file, const LoadOptions &options, const QString &target);
    quint64 gradeAttempt(Take take, const QString &name, const QString &target);
    // A recording compared with the takes labelled `referenceLabel` on the
    // worker thread (comparison.h), in windows of `window` frames every `hop`
    // (0: whole); answered by compared.
    quint64 compareRecording(const QString &file, const LoadOptions &options, const ComparisonQuestion &question);
    quint64 compareRecording(Take take, const QString &name, const ComparisonQuestion &question);
    // Writes records of the library's history (session_records.h) in one
    // transaction, each replacing one of the same key; answered by requestFinished.
    quint64 saveRecords(const std::vector<std::pair<QString, QJsonObject>> &records);
    // The kept practice sessions of `performer` (session_records.h), without the
    // one that started at `except`; answered by practiceHistoryRead.
    quint64 readPracticeHistory(const QString &performer, const QDateTime &except = {});
    // Makes `name` the lesson of `labels` (sorted and made unique), or removes
    // it when `labels` is empty; answered by requestFinished, then lessonsChanged.
    quint64 setLesson(const QString &name, const QStringList &labels);

    // Queries run on the current snapshot; the answer updates matches(), trace() and lastOutcome().
    void query(Eigen::MatrixXd frames, const QueryOptions &options, qint64 newestSampleNs = 0);
    // What an empty ranking means right now.
    QString emptyReason() const;
    bool isQueryBusy() const;

    void runSweep();
    void chooseForRecall(double targetRecall);
    void cancelBackgroundWork();

signals:
    void opened();
    void openFailed(const QString &message);
    void indexChanged(const motiondex::IndexSummary &summary);
    void paramsChanged(const motiondex::IndexParams &params);
    void layoutChanged(const motiondex::LibraryLayout &layout);
    void lessonsChanged();
    void importProgress(quint64 request, int done, int total, const QString &file);
    void importFinished(quint64 request, const motiondex::ImportReport &report);
    void requestFinished(quint64 request, bool ok, const QString &error);
    void takeFetched(quint64 request, qint64 id, const motiondex::Take &take);
    void checkFinished(quint64 request, const QStringList &problems, const QString &derivation, bool derivationOk);
    void attemptGraded(quint64 request, const motiondex::PracticeAttempt &attempt);
    void compared(quint64 request, const motiondex::Comparison &comparison);
    void practiceHistoryRead(quint64 request, const motiondex::PracticeHistory &history);
    void queryFinished(const motiondex::QueryOutcome &outcome);
    void sweepProgress(int done, int total);
    void sweepFinished(const motiondex::SweepResult &result);
    void recallChoiceFinished(const motiondex::RecallChoice &choice);
    void notify(const motiondex::Notification &notification);

private:
    template<typename F> void post(F &&call);
    void connectWorker();
    void onOpened(const QString &path, const QList<TakeInfo> &takes, const IndexParams &params,
                  const QString &readOnlyReason, const LibraryLayout &layout);

    QString m_path;
    State m_state = State::Opening;
    QString m_failure;
    QString m_readOnlyReason;
    LibraryLayout m_layout;
    QList<Lesson> m_lessons;
    IndexParams m_params;
    std::map<quint64, IndexParams> m_paramsInFlight; // applyParams() requests not yet answered, by request
    IndexSummary m_summary;
    QueryOutcome m_lastOutcome;
    SweepResult m_lastSweep;
    quint64 m_nextRequest = 1;

    QThread *m_thread = nullptr;
    LibraryWorker *m_worker = nullptr;
    CallInbox::Poster m_toWorker;      // requests, run in the worker's thread in order
    CallInbox *m_fromWorker = nullptr; // the worker's signals, delivered here
    QueryRunner *m_runner = nullptr;
    TakeTableModel *m_takes = nullptr;
    TakeFilterModel *m_filter = nullptr;
    MatchModel *m_matches = nullptr;
    TraceModel *m_trace = nullptr;
    QThreadPool m_backgroundPool; // sweeps and tuning: never the global pool painting uses
    QFutureWatcher<SweepResult> *m_sweep = nullptr;
    QFutureWatcher<RecallChoice> *m_recall = nullptr;
};

} // namespace motiondex
