#pragma once

#include "library_types.h"
#include "take_loader.h"
#include "motion_index.h"

#include <QMutex>
#include <QObject>

#include <atomic>
#include <memory>
#include <unordered_map>

namespace motiondex {

class TakeStore;

// The library and the index, off the GUI thread. Lives on its own QThread:
// every request is a queued call (QMetaObject::invokeMethod) and every answer
// a signal. The store's SQLite connection is opened here, so it belongs to
// this thread. Queries never come here: they run on snapshot(), the index the
// worker last published, while the worker builds the next one.
class IndexWorker : public QObject
{
    Q_OBJECT

public:
    using Inputs = std::vector<MotionIndex::Input>;

    explicit IndexWorker(QObject *parent = nullptr);
    ~IndexWorker() override;

    // Any thread.
    std::shared_ptr<const MotionIndex> snapshot() const;
    std::shared_ptr<const Inputs> inputs() const;
    void cancelImport() { m_cancel = true; }

public slots:
    void openLibrary(const QString &path);
    void closeLibrary();
    void importPaths(const QStringList &paths, const motiondex::LoadOptions &options = {},
                     const QString &performer = QString());
    void addTakes(std::vector<motiondex::Take> takes);
    void removeTakes(const QList<qint64> &ids);
    void setLabel(qint64 id, const QString &label);
    void setParams(const motiondex::IndexParams &params);
    void rebuild();
    void fetchTake(qint64 id, int purpose);
    void exportTakes(const QList<qint64> &ids, const QString &file);

signals:
    void libraryOpened(const QString &path, const QList<motiondex::TakeInfo> &takes);
    void libraryFailed(const QString &path, const QString &message);
    void takesAdded(const QList<motiondex::TakeInfo> &takes);
    void takesRemoved(const QList<qint64> &ids);
    void labelChanged(qint64 id, const QString &label);
    void importProgress(int done, int total, const QString &file);
    void importFinished(int imported, const QList<motiondex::ImportFailure> &failures, bool cancelled);
    void indexChanged(const motiondex::IndexSummary &summary);
    void takeFetched(qint64 id, int purpose, const motiondex::Take &take);
    void exportFinished(const QString &file, int count, const QString &error);
    void busyChanged(bool busy, const QString &what);
    void errorOccurred(const QString &message);

private:
    struct Entry
    {
        std::string label;
        MotionSignature signature;
    };

    bool requireOpen();
    void storeAndIndex(std::vector<Take> takes);
    void publish(std::shared_ptr<const MotionIndex> index, double buildMs, const QString &error = QString());
    void publishInputs();
    void doRebuild();

    std::unique_ptr<TakeStore> m_store;
    std::unordered_map<qint64, Entry> m_entries;
    IndexParams m_params;
    bool m_rebuildPending = false;
    std::atomic<bool> m_cancel{false};

    mutable QMutex m_snapshotMutex;
    std::shared_ptr<const MotionIndex> m_snapshot;
    std::shared_ptr<const Inputs> m_inputs;
};

} // namespace motiondex
