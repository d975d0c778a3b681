// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include "comparison.h"
#include "library_params.h"
#include "library_types.h"
#include "practice_attempt.h"
#include "session_records.h"
#include "take_loader.h"

#include <QFutureWatcher>
#include <QMutex>
#include <QObject>
#include <QThreadPool>

#include <memory>
#include <optional>
#include <unordered_map>

namespace motiondex {

class LibraryStore;
struct DerivationOutcome;

// The takes of a library as the last derivation saw them (for the sweep and tuning).
struct LibrarySnapshot
{
    std::vector<std::shared_ptr<const TakeMoments>> moments;
    std::vector<std::shared_ptr<const Eigen::MatrixXf>> frames; // for the DTW second opinion
    std::vector<std::string> labels;
    std::vector<std::string> groups;
};

// One open library off the GUI thread: its store, every take's moments, its
// parameters and the index derived from them. Lives on its own QThread:
// every request is a queued call and every answer a signal. Queries never
// come here: they run on snapshot(), the index the worker last published.
//
// The index is always derived from the whole library. Whenever an import
// finishes, the parameters change, or takes were added, removed or relabelled
// since the last derivation (every change while the library is small, a
// tenth of it once it is large), the worker derives normalisation, Z, ranges,
// δ, the trees and the verdict's calibration again, in the background on a
// pool thread of its own; until it is done the previous snapshot keeps
// serving, with single enrolls and removals applied to it as an overlay.
// The derivation sees the takes in an order fixed by their contents, so a
// library imported in batches in any order ends in the same index as one
// built over the same takes at once.
class LibraryWorker : public QObject
{
    Q_OBJECT

public:
    explicit LibraryWorker(QObject *parent = nullptr);
    ~LibraryWorker() override;

    // Any thread.
    std::shared_ptr<const MotionIndex> snapshot() const;
    std::shared_ptr<const LibrarySnapshot> librarySnapshot() const;

    // A library below this many takes is re-derived after every change.
    static constexpr std::size_t kAlwaysDeriveBelow = 2000;

public slots:
    void open(const QString &path);
    void importFiles(quint64 request, const QStringList &paths, const motiondex::LoadOptions &options,
                     const QString &performer, motiondex::CancelToken cancel);
    void addTakes(quint64 request, std::vector<motiondex::Take> takes);
    void removeTakes(quint64 request, const QList<qint64> &ids, motiondex::UndoPayload payload);
    void restoreTakes(quint64 request, motiondex::UndoPayload payload);
    void relabel(quint64 request, const QList<qint64> &ids, const QStringList &labels);
    // `persist` false: only this session derives with them (a one-off query with other
    // options); the library's stored parameters and derivation stay as they were.
    void setParams(quint64 request, const motiondex::IndexParams &params, bool persist = true);
    void rederive();
    void fetchTake(quint64 request, qint64 id);
    void exportTakes(quint64 request, const QList<qint64> &ids, const QString &file);
    // Writes `bytes` to `file` whole (a query's export): the old file stays if the write fails.
    void writeExport(quint64 request, const QString &file, const QByteArray &bytes, const QString &what);
    void check(quint64 request);
    // Grades a practice attempt against `target` (practice_attempt.h): the take
    // read from `file` with `options`, or `take` when it holds one (a recording;
    // `file` then names it). Always answers attemptGraded, with the reason when
    // the attempt could not be read or graded.
    void gradeAttempt(quint64 request, const QString &file, const motiondex::LoadOptions &options,
                      const std::optional<motiondex::Take> &take, const QString &target);
    // Compares a recording (read as gradeAttempt reads an attempt) with the takes
    // labelled question.referenceLabel (comparison.h), with the earlier
    // comparisons with them from the library's history, and keeps it there when
    // question.keep. Always answers compared.
    void compareRecording(quint64 request, const QString &file, const motiondex::LoadOptions &options,
                          const std::optional<motiondex::Take> &take, const motiondex::ComparisonQuestion &question);
    // Writes records of the library's history (session_records.h) in one
    // transaction, each replacing one of the same key; answers requestFinished.
    void saveRecords(quint64 request, const std::vector<std::pair<QString, QJsonObject>> &records);
    // The kept practice sessions of `performer`, oldest first, without the one
    // that started at `except`; always answers practiceHistoryRead.
    void readPracticeHistory(quint64 request, const QString &performer, const QDateTime &except);
    // Makes `name` the lesson of `labels`, or removes it when `labels` is
    // empty; answers requestFinished, and lessonsChanged when the lessons did.
    void setLesson(quint64 request, const QString &name, const QStringList &labels);
    // Waits for a derivation in progress and closes the store (before the thread ends).
    void shutdown();

signals:
    // `readOnlyReason` is empty for a library that can be changed, else the sentence that says why not.
    void opened(const QString &path, const QList<motiondex::TakeInfo> &takes, const motiondex::IndexParams &params,
                const QString &readOnlyReason, const motiondex::LibraryLayout &layout);
    void openFailed(const QString &path, const QString &message);
    void takesAdded(const QList<motiondex::TakeInfo> &takes);
    void takesRemoved(const QList<qint64> &ids);
    void labelsChanged(const QList<qint64> &ids, const QStringList &labels);
    // Whether each listed take is in the index now, and why not.
    void takeStatusChanged(const QList<motiondex::TakeInfo> &takes);
    void layoutChanged(const motiondex::LibraryLayout &layout);
    void paramsChanged(const motiondex::IndexParams &params);
    void importProgress(quint64 request, int done, int total, const QString &file);
    void importFinished(quint64 request, const motiondex::ImportReport &report);
    // Removal, restore, relabel, parameters, export: done, or why not.
    void requestFinished(quint64 request, bool ok, const QString &error);
    void indexChanged(const motiondex::IndexSummary &summary);
    void takeFetched(quint64 request, qint64 id, const motiondex::Take &take);
    void checkFinished(quint64 request, const QStringList &problems, const QString &derivation, bool derivationOk);
    void attemptGraded(quint64 request, const motiondex::PracticeAttempt &attempt);
    void compared(quint64 request, const motiondex::Comparison &comparison);
    void practiceHistoryRead(quint64 request, const motiondex::PracticeHistory &history);
    void notify(const motiondex::Notification &notification);
    // Every lesson of the library, in name order: after opening (when there is
    // one), and whenever a lesson is set here or on another workstation.
    void lessonsChanged(const QList<motiondex::Lesson> &lessons);

private:
    struct Entry
    {
        std::string label;
        std::string group;
        std::shared_ptr<const TakeMoments> moments; // null when the frames cannot be used
        // The frames in single precision, for the DTW second opinion
        // (IndexParams::dtwRerank); shared with every index that holds the take.
        std::shared_ptr<const Eigen::MatrixXf> frames;
        quint64 checksum = 0;
        LibraryLayout layout;
        QString reason;          // why it can never be indexed (damaged, another layout)
        QString signatureReason; // why the last derivation left it out (a still take under centring)

        bool indexable() const { return moments && reason.isEmpty(); }
    };

    bool requireOpen(quint64 request);
    // What grading an attempt and comparing a recording start from: the take
    // (`take`, or read from `file`), the index that judges it, and the frames of
    // the takes labelled `label` that it holds (in id order); nothing, with why
    // (naming the file).
    struct Judgement
    {
        Take take;
        std::shared_ptr<const MotionIndex> index;
        std::vector<qint64> referenceIds;
        std::vector<Eigen::MatrixXd> references;
    };
    std::optional<Judgement> prepareJudgement(const QString &file, const LoadOptions &options,
                                              const std::optional<Take> &take, const QString &label,
                                              QString *error) const;
    // The thresholds for the question's windows or gait cycles judged against
    // its label's references (core/window_calibration.h), from the library's
    // takes; kept until the index or the question changes, so recording after
    // recording on the Compare tab calibrates once.
    const WindowCalibration &pieceCalibration(const Judgement &judgement, const ComparisonQuestion &question);
    // Adds the earlier comparisons with c's references to c, and c to them when `keep`.
    void joinHistory(Comparison &c, bool keep);
    struct WindowCalibrationCache
    {
        std::weak_ptr<const MotionIndex> index;
        QString label;
        WindowCalibration calibration;
    };
    WindowCalibrationCache m_windowCalibration;
    // The second half of open(): every take's frames and moments, then the derivation.
    void readTakes(const QString &path, const std::vector<TakeInfo> &infos);
    Entry makeEntry(const Take &take, quint64 checksum, const QString &problem) const;
    TakeInfo statusOf(qint64 id, TakeInfo info, const MotionIndex *index = nullptr) const;
    QList<TakeInfo> withStatus(const std::vector<TakeInfo> &infos) const;
    // Stores a batch; returns the new rows (or nothing, with the store's error).
    std::optional<std::vector<TakeInfo>> storeBatch(const std::vector<Take> &takes, QString *error);
    void chooseDefaultsFor(const std::vector<Take> &takes);
    void enterTakes(const std::vector<TakeInfo> &infos, const std::vector<Take> &takes, bool intoSnapshot);
    void changed(std::size_t count);
    void scheduleDerivation();
    void startDerivation();
    void onDerived();
    void publish(std::shared_ptr<const MotionIndex> index);
    IndexSummary summary() const;
    void emitSummary();
    QString layoutMismatch(const LibraryLayout &layout) const;
    // A server library: another client committed a change. Coalesced, then followed.
    void otherClientChanged();
    void followOtherClients();
    // What a removal and a relabel do to the entries and the published index, wherever they were made.
    void forget(const QList<qint64> &ids);
    void applyLabels(const QList<qint64> &ids, const QStringList &labels);
    // Reads the lessons again; true (after lessonsChanged) when they changed.
    bool readLessons();

    std::unique_ptr<LibraryStore> m_store;
    std::unordered_map<qint64, Entry> m_entries;
    IndexParams m_params;
    bool m_transientParams = false;
    // False until the library's parameters are set by hand or the first import
    // chose the default for its kind of data (chooseDefaultsFor).
    bool m_paramsChosen = false;
    LibraryLayout m_layout;
    QList<Lesson> m_lessons;
    bool m_followPending = false;
    bool m_reading = false; // opened: the take list is out, the frames are being read

    // Derivation state.
    QThreadPool m_pool;
    QFutureWatcher<std::shared_ptr<DerivationOutcome>> m_derivation;
    bool m_deriving = false;
    bool m_derivationWanted = false;
    std::size_t m_derivedTakes = 0;
    std::size_t m_changes = 0;
    quint64 m_generation = 0;
    double m_lastBuildMs = 0.0;
    QDateTime m_builtAt;
    QString m_lastError;

    // The derivation the file holds, and what was wrong with it when it was opened.
    std::optional<DerivationRecord> m_storedRecord;
    QString m_openMismatch;

    mutable QMutex m_snapshotMutex;
    std::shared_ptr<const MotionIndex> m_snapshot;
    std::shared_ptr<const LibrarySnapshot> m_library;
};

} // namespace motiondex

Q_DECLARE_METATYPE(motiondex::LoadOptions)
Q_DECLARE_METATYPE(motiondex::CancelToken)
