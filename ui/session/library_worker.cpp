// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "library_worker.h"

#include "session_records.h"

#include "input_error.h"
#include "library_derivation.h"
#include "library_location.h"
#include "library_store.h"
#include "readers/reader_registry.h"
#include "setting_names.h"

#include <QDir>
#include <QDirIterator>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QMutexLocker>
#include <QSaveFile>
#include <QtConcurrent>
#include <QTextStream>
#include <QTimer>

#include <algorithm>
#include <unordered_set>

namespace motiondex {

// What a background derivation hands back to the worker's thread.
struct DerivationOutcome
{
    std::shared_ptr<MotionIndex> index;
    std::unordered_map<qint64, std::string> labels; // the takes it saw, with the labels it saw
    std::vector<std::pair<qint64, std::string>> unindexed;
    quint64 fingerprint = 0;
    std::size_t takes = 0;
    double ms = 0.0;
    QString error;
};

namespace {

constexpr std::size_t kImportBatch = 64;
// How often an idle session asks whether its server connection still answers.
constexpr int kHeartbeatMs = 3000;

// Files under the given paths that some reader claims, in path order.
QStringList expandPaths(const QStringList &paths)
{
    const ReaderRegistry &registry = ReaderRegistry::instance();
    QStringList files;
    for (const QString &path : paths) {
        const QFileInfo info(path);
        if (info.isDir()) {
            QStringList inDir;
            QDirIterator it(path, QDir::Files, QDirIterator::Subdirectories);
            while (it.hasNext()) {
                const QString file = it.next();
                if (registry.hasReaderForExtension(file.toStdString()))
                    inDir << file;
            }
            inDir.sort();
            files << inDir;
        } else {
            // An explicitly chosen file is tried even with an unknown extension (content sniffing).
            files << path;
        }
    }
    return files;
}

// Takes of one performer from one folder (a session) never vouch for each
// other when the verdict is calibrated; a recording is its own.
std::string calibrationGroup(const Take &take)
{
    const QFileInfo source(QString::fromStdString(take.source));
    const QString folder = source.isAbsolute() ? source.absolutePath() : QString();
    return take.performer + "|" + folder.toStdString();
}

quint64 fingerprintOf(const std::vector<std::tuple<quint64, std::string, std::string, qint64>> &items)
{
    quint64 hash = 1469598103934665603ull;
    auto mix = [&hash](const void *data, std::size_t size) {
        const auto *bytes = static_cast<const unsigned char *>(data);
        for (std::size_t i = 0; i < size; ++i) {
            hash ^= bytes[i];
            hash *= 1099511628211ull;
        }
    };
    for (const auto &[checksum, label, group, id] : items) {
        mix(&checksum, sizeof checksum);
        mix(label.data(), label.size() + 1);
        mix(group.data(), group.size() + 1);
    }
    return hash;
}

} // namespace

LibraryWorker::LibraryWorker(QObject *parent)
    : QObject(parent)
{
    qRegisterMetaType<motiondex::TakeInfo>();
    qRegisterMetaType<QList<motiondex::TakeInfo>>();
    qRegisterMetaType<motiondex::IndexSummary>();
    qRegisterMetaType<motiondex::Take>();
    qRegisterMetaType<motiondex::IndexParams>();
    qRegisterMetaType<motiondex::ImportReport>();
    qRegisterMetaType<motiondex::Notification>();
    qRegisterMetaType<motiondex::UndoPayload>();
    qRegisterMetaType<motiondex::LibraryLayout>();
    qRegisterMetaType<motiondex::LoadOptions>();
    qRegisterMetaType<motiondex::CancelToken>();
    qRegisterMetaType<QList<qint64>>();
    m_pool.setMaxThreadCount(1);
    m_pool.setObjectName(QStringLiteral("index derivation"));
    connect(&m_derivation, &QFutureWatcherBase::finished, this, &LibraryWorker::onDerived);
}

LibraryWorker::~LibraryWorker()
{
    shutdown();
}

void LibraryWorker::shutdown()
{
    // A derivation still running is finished and saved with the library; no new one starts.
    m_derivationWanted = false;
    if (m_deriving) {
        m_derivation.waitForFinished();
        onDerived();
    }
    m_pool.waitForDone();
    m_store.reset();
}

std::shared_ptr<const MotionIndex> LibraryWorker::snapshot() const
{
    QMutexLocker lock(&m_snapshotMutex);
    return m_snapshot;
}

std::shared_ptr<const LibrarySnapshot> LibraryWorker::librarySnapshot() const
{
    QMutexLocker lock(&m_snapshotMutex);
    return m_library;
}

// ---- opening ------------------------------------------------------------------

void LibraryWorker::open(const QString &path)
{
    auto store = std::make_unique<LibraryStore>();
    QString error;
    if (!isServerLocation(path))
        QDir().mkpath(QFileInfo(path).absolutePath());
    if (!store->open(path, &error)) {
        emit openFailed(path, error);
        return;
    }
    IndexParams params;
    const auto storedParams = store->meta(QStringLiteral("index_params"), &error);
    if (const auto &stored = storedParams) {
        const auto parsed = indexParamsFromJson(*stored, &error);
        if (!parsed) {
            emit notify({Notification::Severity::Warning,
                         tr("The library's index parameters are unreadable (%1); the defaults are used.").arg(error)});
        } else {
            params = *parsed;
        }
    }
    error.clear();
    LibraryLayout layout;
    if (const auto stored = store->meta(QStringLiteral("channel_layout"), &error))
        layout = libraryLayoutFromJson(*stored, &error).value_or(LibraryLayout{});
    const std::vector<TakeInfo> infos = store->list(&error);
    if (!error.isEmpty()) {
        emit openFailed(path, error);
        return;
    }
    m_storedRecord.reset();
    m_openMismatch.clear();
    if (const auto stored = store->meta(QStringLiteral("derivation"), &error))
        m_storedRecord = derivationFromJson(*stored, &error);
    m_store = std::move(store);
    m_entries.clear();
    m_params = params;
    m_paramsChosen = storedParams.has_value() || !infos.empty();
    m_layout = layout;
    m_derivedTakes = 0;
    m_changes = 0;
    // The derivation below is wanted from the start: the empty snapshot published
    // first must not read "up to date" (what waits for the index would stop here).
    m_derivationWanted = true;
    m_reading = !infos.empty();
    publish(std::make_shared<MotionIndex>());
    // Several workstations on one server library: each follows the others' changes.
    m_store->setReconnectObserver([this](const QString &message) {
        emit notify({Notification::Severity::Warning, message});
    });
    if (m_store->isServer()) {
        if (!m_store->watchChanges([this] { otherClientChanged(); }, &error))
            emit notify({Notification::Severity::Warning,
                         tr("Changes made on other workstations will not show until the library is opened again: %1")
                             .arg(error)});
        // An idle session would not notice a server restart (the notifications just
        // stop): it asks every few seconds, and after a reconnection catches up.
        // A worker opens one library in its life, so the timer is made once, here.
        auto *heartbeat = new QTimer(this);
        heartbeat->setInterval(kHeartbeatMs);
        connect(heartbeat, &QTimer::timeout, this, [this] {
            if (m_store && m_store->restoreConnection())
                followOtherClients();
        });
        heartbeat->start();
    }
    // The window lists the takes now; their frames are read next (a large
    // library's blobs take seconds: m_reading), and every request waits behind that.
    emit opened(path, withStatus(infos), m_params, m_store->readOnlyReason(), m_layout);
    m_lessons.clear();
    readLessons();
    readTakes(path, infos);
}

void LibraryWorker::readTakes(const QString &path, const std::vector<TakeInfo> &infos)
{
    QString error;
    LibraryLayout layout = m_layout;
    std::unordered_map<qint64, Entry> entries;
    QStringList damaged;
    const bool read = m_store->forEach(
        [&](qint64 id, Take &&take, quint64 checksum, const QString &problem) {
            // A library without a recorded layout takes its first take's (an older file).
            if (layout.isEmpty() && problem.isEmpty())
                layout = LibraryLayout::of(take);
            if (!problem.isEmpty())
                damaged.append(tr("take %1: %2").arg(id).arg(problem));
            entries.emplace(id, makeEntry(take, checksum, problem));
        },
        &error);
    m_reading = false;
    if (!read) {
        m_store.reset();
        emit openFailed(path, error);
        return;
    }
    // The rest of the library opens; the damaged rows are named once, here, and
    // stay in the file untouched (Library ▸ Check lists them again).
    if (!damaged.isEmpty())
        emit notify({Notification::Severity::Warning,
                     tr("%n take(s) of %1 are damaged and left out of the index; the others opened.", nullptr,
                        int(damaged.size()))
                         .arg(locationDisplayName(path)),
                     damaged.join(QLatin1Char('\n'))});
    m_entries = std::move(entries);
    if (!(layout == m_layout)) {
        m_layout = layout;
        emit layoutChanged(m_layout);
    }
    if (!m_store->isReadOnly() && !m_layout.isEmpty() && !m_store->meta(QStringLiteral("channel_layout")))
        m_store->setMeta(QStringLiteral("channel_layout"), toJson(m_layout), &error);
    for (auto &[id, entry] : m_entries)
        if (entry.moments && !m_layout.accepts(entry.layout))
            entry.reason = layoutMismatch(entry.layout);
    emit takeStatusChanged(withStatus(infos));
    scheduleDerivation();
}

LibraryWorker::Entry LibraryWorker::makeEntry(const Take &take, quint64 checksum, const QString &problem) const
{
    Entry entry;
    entry.label = take.label;
    entry.group = calibrationGroup(take);
    entry.checksum = checksum;
    entry.layout = LibraryLayout::of(take);
    if (!problem.isEmpty()) {
        entry.reason = tr("damaged: %1").arg(problem);
        return entry;
    }
    try {
        entry.moments = std::make_shared<const TakeMoments>(TakeMoments::of(take.frames));
        entry.frames = framesForIndex(take.frames);
    } catch (const std::invalid_argument &e) {
        entry.reason = QString::fromUtf8(e.what());
    }
    return entry;
}

QString LibraryWorker::layoutMismatch(const LibraryLayout &layout) const
{
    return tr("its channels, %1, are not the library's, %2").arg(layout.describe(), m_layout.describe());
}

TakeInfo LibraryWorker::statusOf(qint64 id, TakeInfo info, const MotionIndex *index) const
{
    const auto it = m_entries.find(id);
    const auto current = index ? nullptr : snapshot();
    if (!index)
        index = current.get();
    info.indexed = index && index->slotOf(id).has_value();
    if (info.indexed)
        info.reason.clear();
    else if (it == m_entries.end())
        info.reason = m_reading ? tr("being read from the library") : tr("no longer in the library");
    else if (!it->second.reason.isEmpty())
        info.reason = it->second.reason;
    else if (!it->second.signatureReason.isEmpty())
        info.reason = it->second.signatureReason;
    else
        info.reason = tr("waiting for the index to be rebuilt");
    return info;
}

QList<TakeInfo> LibraryWorker::withStatus(const std::vector<TakeInfo> &infos) const
{
    QList<TakeInfo> list;
    list.reserve(qsizetype(infos.size()));
    for (const TakeInfo &info : infos)
        list.append(statusOf(info.id, info));
    return list;
}

bool LibraryWorker::requireOpen(quint64 request)
{
    if (m_store)
        return true;
    emit requestFinished(request, false, tr("No library is open."));
    return false;
}

// ---- changes ------------------------------------------------------------------

std::optional<std::vector<TakeInfo>> LibraryWorker::storeBatch(const std::vector<Take> &takes, QString *error)
{
    // The first takes of an empty library set its channel layout, stored with
    // them; named takes name a library's unnamed channels (one made before their
    // format's channels had names).
    LibraryLayout newLayout;
    if (m_layout.isEmpty() && !takes.empty())
        newLayout = LibraryLayout::of(takes.front());
    else if (!takes.empty() && m_layout.accepts(LibraryLayout::of(takes.front())))
        if (const LibraryLayout named = m_layout.namedBy(LibraryLayout::of(takes.front())); !(named == m_layout))
            newLayout = named;
    auto added = m_store->add(takes, error, newLayout.isEmpty() ? nullptr : &newLayout);
    if (added && !newLayout.isEmpty()) {
        m_layout = newLayout;
        emit layoutChanged(m_layout);
    }
    return added;
}

// A new library's input normalisation follows the kind of its first takes
// (defaultNormalisationFor: body capture keeps raw values, glove and sensor
// streams are centred), unless the user has set the parameters.
void LibraryWorker::chooseDefaultsFor(const std::vector<Take> &takes)
{
    if (m_paramsChosen || !m_entries.empty() || takes.empty())
        return;
    m_paramsChosen = true;
    std::vector<std::string_view> sources;
    for (const Take &take : takes)
        sources.push_back(take.source);
    const Normalisation chosen = defaultNormalisationFor(sources);
    if (chosen == m_params.normalisation)
        return;
    m_params.normalisation = chosen;
    QString error;
    if (!m_store->isReadOnly() && !m_transientParams)
        m_store->setMeta(QStringLiteral("index_params"), toJson(m_params), &error);
    emit paramsChanged(m_params);
    emit notify({Notification::Severity::Info,
                 tr("These takes are body capture: the library's input normalisation is set to \"%1\", which measured "
                    "best for body capture (docs/results.md). Change it on the Tuning tab.")
                     .arg(normalisationText(chosen))});
}

void LibraryWorker::enterTakes(const std::vector<TakeInfo> &infos, const std::vector<Take> &takes, bool intoSnapshot)
{
    chooseDefaultsFor(takes);
    std::shared_ptr<MotionIndex> next;
    const auto current = snapshot();
    if (intoSnapshot && current && !current->isEmpty())
        next = std::make_shared<MotionIndex>(*current);
    for (std::size_t i = 0; i < infos.size(); ++i) {
        Entry entry = makeEntry(takes[i], LibraryStore::checksum(takes[i].frames), {});
        if (!m_layout.isEmpty() && entry.moments && !m_layout.accepts(entry.layout))
            entry.reason = layoutMismatch(entry.layout);
        if (next && entry.indexable()) {
            // Projected into the current index at once; the next derivation places it for good.
            try {
                next->insert({infos[i].id, entry.label, entry.group, next->describe(*entry.moments), entry.frames});
            } catch (const std::invalid_argument &e) {
                entry.signatureReason = QString::fromUtf8(e.what());
            }
        }
        m_entries[infos[i].id] = std::move(entry);
    }
    if (next)
        publish(next);
    changed(infos.size());
    emit takesAdded(withStatus(infos));
}

void LibraryWorker::changed(std::size_t count)
{
    m_changes += count;
    if (m_entries.size() < kAlwaysDeriveBelow || m_changes * 10 >= std::max<std::size_t>(m_derivedTakes, 1))
        scheduleDerivation();
    else
        emitSummary();
}

void LibraryWorker::importFiles(quint64 request, const QStringList &paths, const LoadOptions &options,
                                const QString &performer, CancelToken cancel)
{
    ImportReport report;
    if (!m_store) {
        report.cancelled = true;
        emit importFinished(request, report);
        emit requestFinished(request, false, tr("No library is open."));
        return;
    }
    const QStringList files = expandPaths(paths);
    std::vector<Take> batch;
    QStringList batchFiles;
    QString storeError;
    auto flush = [&] {
        if (batch.empty())
            return true;
        const auto added = storeBatch(batch, &storeError);
        if (!added) {
            for (const QString &file : batchFiles)
                report.items.append({file, ImportItem::Status::Failed, 0, tr("not stored: %1").arg(storeError)});
        } else {
            for (std::size_t i = 0; i < added->size(); ++i)
                report.items.append({batchFiles[qsizetype(i)], ImportItem::Status::Imported, (*added)[i].id, {}});
            // Large imports are not projected one batch at a time: the derivation
            // that follows (every tenth of growth, and at the end) places them.
            enterTakes(*added, batch, false);
        }
        batch.clear();
        batchFiles.clear();
        return added.has_value();
    };
    bool stopped = false;
    for (int i = 0; i < files.size(); ++i) {
        if (cancel && cancel->load()) {
            report.cancelled = true;
            break;
        }
        if (stopped) {
            report.items.append(
                {files.at(i), ImportItem::Status::Failed, 0,
                 tr("not imported: the import stopped because the library could not be written (%1)").arg(storeError)});
            continue;
        }
        emit importProgress(request, i, int(files.size()), files.at(i));
        try {
            Take take = loadTake(files.at(i).toStdString(), options);
            if (!performer.isEmpty())
                take.performer = performer.toStdString();
            const LibraryLayout layout = LibraryLayout::of(take);
            const LibraryLayout &library = m_layout.isEmpty() && !batch.empty() ? LibraryLayout::of(batch.front())
                                                                                : m_layout;
            if (!library.isEmpty() && !library.accepts(layout)) {
                report.items.append(
                    {files.at(i), ImportItem::Status::Refused, 0,
                     tr("refused: it has %1; the library's takes have %2").arg(layout.describe(), library.describe())});
                continue;
            }
            batch.push_back(std::move(take));
            batchFiles << files.at(i);
        } catch (const InputError &e) {
            report.items.append({files.at(i), ImportItem::Status::Refused, 0,
                                 QString::fromStdString(e.reason().empty()  ? std::string(e.what())
                                                        : e.where().empty() ? e.reason() // the item names the file
                                                                            : e.where() + ": " + e.reason())});
        } catch (const std::exception &e) {
            report.items.append({files.at(i), ImportItem::Status::Refused, 0, QString::fromUtf8(e.what())});
        }
        // Commit in batches so a cancelled or interrupted import keeps what it read.
        if (batch.size() >= kImportBatch && !flush())
            stopped = true;
    }
    if (!stopped)
        flush();
    emit importProgress(request, int(files.size()), int(files.size()), QString());
    emit importFinished(request, report);
    if (report.count(ImportItem::Status::Imported) > 0)
        scheduleDerivation();
}

void LibraryWorker::addTakes(quint64 request, std::vector<Take> takes)
{
    if (!requireOpen(request))
        return;
    ImportReport report;
    std::vector<Take> accepted;
    for (Take &take : takes) {
        const LibraryLayout layout = LibraryLayout::of(take);
        const LibraryLayout &library = m_layout.isEmpty() && !accepted.empty() ? LibraryLayout::of(accepted.front())
                                                                               : m_layout;
        if (!library.isEmpty() && !library.accepts(layout)) {
            report.items.append(
                {QString::fromStdString(take.source), ImportItem::Status::Refused, 0,
                 tr("refused: it has %1; the library's takes have %2").arg(layout.describe(), library.describe())});
            continue;
        }
        accepted.push_back(std::move(take));
    }
    if (!accepted.empty()) {
        QString error;
        const auto added = storeBatch(accepted, &error);
        if (!added) {
            for (const Take &t : accepted)
                report.items.append(
                    {QString::fromStdString(t.source), ImportItem::Status::Failed, 0, tr("not stored: %1").arg(error)});
        } else {
            for (std::size_t i = 0; i < added->size(); ++i)
                report.items.append(
                    {QString::fromStdString(accepted[i].source), ImportItem::Status::Imported, (*added)[i].id, {}});
            enterTakes(*added, accepted, accepted.size() <= kImportBatch);
        }
    }
    emit importFinished(request, report);
}

void LibraryWorker::removeTakes(quint64 request, const QList<qint64> &ids, UndoPayload payload)
{
    if (!requireOpen(request))
        return;
    QString error;
    const auto removed = m_store->remove(ids, &error);
    if (!removed) {
        emit requestFinished(request, false, error);
        return;
    }
    if (payload)
        *payload = *removed;
    forget(ids);
    emit requestFinished(request, true, {});
}

void LibraryWorker::forget(const QList<qint64> &ids)
{
    const auto current = snapshot();
    auto next = current ? std::make_shared<MotionIndex>(*current) : std::make_shared<MotionIndex>();
    for (qint64 id : ids) {
        m_entries.erase(id);
        next->remove(id);
    }
    if (m_entries.empty() && !m_layout.isEmpty()) {
        // An empty library takes the layout of whatever comes next.
        QString error;
        if (!m_store->isReadOnly())
            m_store->removeMeta(QStringLiteral("channel_layout"), &error);
        m_layout = {};
        emit layoutChanged(m_layout);
    }
    publish(next);
    changed(std::size_t(ids.size()));
    emit takesRemoved(ids);
}

void LibraryWorker::restoreTakes(quint64 request, UndoPayload payload)
{
    if (!requireOpen(request))
        return;
    if (!payload || payload->empty()) {
        emit requestFinished(request, true, {});
        return;
    }
    for (const StoredTake &s : *payload) {
        const QString mismatch = !m_layout.isEmpty() && !m_layout.accepts(LibraryLayout::of(s.take))
                                     ? layoutMismatch(LibraryLayout::of(s.take))
                                     : QString();
        if (!mismatch.isEmpty()) {
            emit requestFinished(request, false, tr("Take %1 cannot come back: %2.").arg(s.id).arg(mismatch));
            return;
        }
    }
    QString error;
    const auto restored = m_store->restore(*payload, &error);
    if (!restored) {
        emit requestFinished(request, false, error);
        return;
    }
    if (m_layout.isEmpty()) {
        m_layout = LibraryLayout::of(payload->front().take);
        m_store->setMeta(QStringLiteral("channel_layout"), toJson(m_layout), &error);
        emit layoutChanged(m_layout);
    }
    std::vector<Take> takes;
    for (const StoredTake &s : *payload)
        takes.push_back(s.take);
    enterTakes(*restored, takes, takes.size() <= kImportBatch);
    emit requestFinished(request, true, {});
}

void LibraryWorker::relabel(quint64 request, const QList<qint64> &ids, const QStringList &labels)
{
    if (!requireOpen(request))
        return;
    QString error;
    if (!m_store->setLabels(ids, labels, &error)) {
        emit requestFinished(request, false, error);
        return;
    }
    applyLabels(ids, labels);
    emit requestFinished(request, true, {});
}

void LibraryWorker::applyLabels(const QList<qint64> &ids, const QStringList &labels)
{
    const auto current = snapshot();
    auto next = current ? std::make_shared<MotionIndex>(*current) : std::make_shared<MotionIndex>();
    for (qsizetype i = 0; i < ids.size(); ++i) {
        if (auto it = m_entries.find(ids[i]); it != m_entries.end())
            it->second.label = labels[i].toStdString();
        next->relabel(ids[i], labels[i].toStdString());
    }
    publish(next);
    changed(std::size_t(ids.size()));
    emit labelsChanged(ids, labels);
}

void LibraryWorker::setParams(quint64 request, const IndexParams &params, bool persist)
{
    if (!requireOpen(request))
        return;
    try {
        checkIndexParams(params);
    } catch (const std::invalid_argument &e) {
        emit requestFinished(request, false, QString::fromUtf8(e.what()));
        return;
    }
    QString error;
    if (persist && !m_store->setMeta(QStringLiteral("index_params"), toJson(params), &error)) {
        emit requestFinished(request, false, error);
        return;
    }
    m_params = params;
    m_transientParams = !persist;
    m_paramsChosen = true;
    scheduleDerivation();
    emit paramsChanged(m_params);
    emit requestFinished(request, true, {});
}

// ---- other clients of a server library --------------------------------------------

void LibraryWorker::otherClientChanged()
{
    // Another client's import commits batch by batch: a burst is followed once.
    if (m_followPending)
        return;
    m_followPending = true;
    QTimer::singleShot(150, this, [this] {
        m_followPending = false;
        followOtherClients();
    });
}

// The library as the server holds it now, against what this session knows:
// takes added, removed and relabelled elsewhere, and the parameters. The
// server's rows are the truth (the last committed write wins); the index
// follows through the usual re-derivation in the background.
void LibraryWorker::followOtherClients()
{
    if (!m_store)
        return;
    QString error;
    const std::vector<TakeInfo> rows = m_store->list(&error);
    if (!error.isEmpty()) {
        emit notify({Notification::Severity::Warning,
                     tr("The changes made on another workstation could not be read: %1").arg(error)});
        return;
    }
    std::unordered_set<qint64> stored;
    QList<qint64> relabelled;
    QStringList labels;
    std::vector<TakeInfo> added;
    std::vector<Take> addedTakes;
    for (const TakeInfo &row : rows) {
        stored.insert(row.id);
        const auto it = m_entries.find(row.id);
        if (it != m_entries.end()) {
            if (it->second.label != row.label.toStdString()) {
                relabelled << row.id;
                labels << row.label;
            }
            continue;
        }
        QString problem;
        std::optional<Take> take = m_store->take(row.id, &problem);
        if (!take)
            continue; // removed again meanwhile, or damaged: the next open names it
        added.push_back(row);
        addedTakes.push_back(std::move(*take));
    }
    QList<qint64> gone;
    for (const auto &[id, entry] : m_entries)
        if (!stored.count(id))
            gone << id;
    std::sort(gone.begin(), gone.end());

    if (!gone.isEmpty())
        forget(gone);
    if (!relabelled.isEmpty())
        applyLabels(relabelled, labels);
    if (!added.empty()) {
        if (m_layout.isEmpty()) {
            m_layout = LibraryLayout::of(addedTakes.front());
            emit layoutChanged(m_layout);
        }
        enterTakes(added, addedTakes, false);
        scheduleDerivation();
    }
    if (const auto storedParams = m_store->meta(QStringLiteral("index_params"), &error);
        storedParams && !m_transientParams) {
        const auto parsed = indexParamsFromJson(*storedParams, &error);
        if (parsed && !(*parsed == m_params)) {
            m_params = *parsed;
            m_paramsChosen = true;
            emit paramsChanged(m_params);
            scheduleDerivation();
        }
    }
    const bool lessonsChanged = readLessons();
    QStringList what;
    if (lessonsChanged)
        what << tr("the lessons changed");
    if (!added.empty())
        what << tr("%n take(s) added", nullptr, int(added.size()));
    if (!gone.isEmpty())
        what << tr("%n removed", nullptr, int(gone.size()));
    if (!relabelled.isEmpty())
        what << tr("%n relabelled", nullptr, int(relabelled.size()));
    if (!what.isEmpty())
        emit notify({Notification::Severity::Info,
                     tr("Another workstation changed the library: %1.").arg(what.join(QStringLiteral(", ")))});
}

void LibraryWorker::rederive()
{
    if (m_store)
        scheduleDerivation();
}

// ---- derivation ---------------------------------------------------------------

void LibraryWorker::scheduleDerivation()
{
    m_derivationWanted = true;
    if (!m_deriving)
        startDerivation();
    else
        emitSummary();
}

void LibraryWorker::startDerivation()
{
    m_derivationWanted = false;
    // The takes in an order fixed by their contents (then labels and groups),
    // never by their ids: imports in any order give the same index.
    std::vector<std::tuple<quint64, std::string, std::string, qint64>> order;
    for (auto &[id, entry] : m_entries) {
        entry.signatureReason.clear();
        if (entry.indexable())
            order.emplace_back(entry.checksum, entry.label, entry.group, id);
    }
    std::sort(order.begin(), order.end());
    auto library = std::make_shared<LibrarySnapshot>();
    std::vector<qint64> ids;
    for (const auto &[checksum, label, group, id] : order) {
        library->moments.push_back(m_entries.at(id).moments);
        library->frames.push_back(m_entries.at(id).frames);
        library->labels.push_back(label);
        library->groups.push_back(group);
        ids.push_back(id);
    }
    {
        QMutexLocker lock(&m_snapshotMutex);
        m_library = library;
    }
    const quint64 fingerprint = fingerprintOf(order);
    const IndexParams params = m_params;
    m_deriving = true;
    emitSummary();
    m_derivation.setFuture(QtConcurrent::run(&m_pool, [library, ids, params, fingerprint] {
        auto outcome = std::make_shared<DerivationOutcome>();
        outcome->fingerprint = fingerprint;
        outcome->takes = ids.size();
        QElapsedTimer timer;
        timer.start();
        try {
            DerivationInput input;
            input.count = ids.size();
            input.moments = [&](std::size_t i) { return *library->moments[i]; };
            input.frames = [&](std::size_t i) { return library->frames[i]; };
            input.id = [&](std::size_t i) { return std::int64_t(ids[i]); };
            input.label = [&](std::size_t i) { return library->labels[i]; };
            input.group = [&](std::size_t i) { return library->groups[i]; };
            // One thread: the GUI thread keeps the other core.
            DerivationResult result = deriveIndex(input, params, 1);
            outcome->index = std::make_shared<MotionIndex>(std::move(result.index));
            for (const auto &[i, reason] : result.unindexed)
                outcome->unindexed.emplace_back(ids[i], reason);
            for (std::size_t i = 0; i < ids.size(); ++i)
                outcome->labels.emplace(ids[i], library->labels[i]);
        } catch (const std::exception &e) {
            outcome->error = QString::fromUtf8(e.what());
        }
        outcome->ms = double(timer.nsecsElapsed()) / 1e6;
        return outcome;
    }));
}

void LibraryWorker::onDerived()
{
    if (!m_deriving) // already taken in by shutdown()
        return;
    m_deriving = false;
    const std::shared_ptr<DerivationOutcome> outcome = m_derivation.result();
    if (!m_store) // closed meanwhile
        return;
    if (!outcome->error.isEmpty()) {
        // The previous index of this library stays; say why.
        m_lastError = outcome->error;
        emit notify({Notification::Severity::Error, tr("The index could not be rebuilt: %1").arg(outcome->error)});
    } else {
        m_lastError.clear();
        MotionIndex &index = *outcome->index;
        // What the derivation made of the takes it was given, before the overlay
        // below adds what arrived meanwhile (into an empty index that would be a
        // first Z): the record must describe those takes, or the next opening
        // compares it with a derivation it never was.
        const DerivationRecord record = DerivationRecord::of(index, outcome->fingerprint, outcome->takes);
        std::unordered_set<qint64> unindexed;
        QList<TakeInfo> statusChanges;
        for (const auto &[id, reason] : outcome->unindexed) {
            unindexed.insert(id);
            if (auto it = m_entries.find(id); it != m_entries.end())
                it->second.signatureReason = QString::fromStdString(reason);
        }
        // Bring the derived index up to the library as it is now: what changed
        // while the derivation ran goes into its overlay.
        std::size_t pending = 0;
        for (const auto &[id, label] : outcome->labels) {
            const auto it = m_entries.find(id);
            if (it == m_entries.end() || !it->second.indexable()) {
                pending += index.remove(id) ? 1 : 0;
            } else if (it->second.label != label) {
                index.relabel(id, it->second.label);
                ++pending;
            }
        }
        for (auto &[id, entry] : m_entries) {
            if (!entry.indexable() || outcome->labels.count(id) || unindexed.count(id))
                continue;
            try {
                index.insert({id, entry.label, entry.group, index.describe(*entry.moments), entry.frames});
            } catch (const std::invalid_argument &e) {
                entry.signatureReason = QString::fromUtf8(e.what());
            }
            ++pending;
        }
        m_derivedTakes = outcome->takes;
        m_changes = pending;
        m_lastBuildMs = outcome->ms;
        m_builtAt = QDateTime::currentDateTime();
        ++m_generation;
        // Takes whose indexed state changed with this derivation, told before the new summary.
        const auto previous = snapshot();
        for (const auto &[id, entry] : m_entries) {
            const bool was = previous && previous->slotOf(id).has_value();
            const bool is = outcome->index->slotOf(id).has_value();
            if (was != is || unindexed.count(id)) {
                TakeInfo info;
                info.id = id;
                statusChanges.append(statusOf(id, info, outcome->index.get()));
            }
        }
        if (!statusChanges.isEmpty())
            emit takeStatusChanged(statusChanges);
        publish(outcome->index);
        if (!m_store->isReadOnly() && !m_transientParams) {
            QString error, difference;
            const bool sameTakes = m_storedRecord && m_storedRecord->fingerprint == record.fingerprint
                                   && m_storedRecord->takes == record.takes && m_storedRecord->params == record.params;
            if (sameTakes && m_storedRecord->agreesWith(record, 1e-9, &difference)) {
                // Nothing new to store: opening and searching a library does not write it.
            } else {
                if (sameTakes && m_generation == 1) {
                    // The file claimed a derivation of these very takes that is not theirs.
                    m_openMismatch = difference;
                    emit notify(
                        {Notification::Severity::Warning,
                         tr("The index statistics stored in the library did not match its takes (%1); they were "
                            "derived again.")
                             .arg(difference)});
                }
                if (m_store->setMeta(QStringLiteral("derivation"), toJson(record), &error))
                    m_storedRecord = record;
                else
                    emit notify({Notification::Severity::Warning,
                                 tr("The index's statistics could not be saved: %1").arg(error)});
            }
        }
    }
    if (m_derivationWanted)
        startDerivation();
    else
        emitSummary();
}

void LibraryWorker::publish(std::shared_ptr<const MotionIndex> index)
{
    if (!index)
        index = std::make_shared<MotionIndex>();
    {
        QMutexLocker lock(&m_snapshotMutex);
        m_snapshot = std::move(index);
    }
    emitSummary();
}

IndexSummary LibraryWorker::summary() const
{
    IndexSummary s;
    const auto index = snapshot();
    if (index) {
        s.stats = index->stats();
        s.params = index->isEmpty() ? m_params : index->params();
    } else {
        s.params = m_params;
    }
    s.derivedTakes = m_derivedTakes;
    s.changesSinceDerivation = m_changes;
    for (const auto &[id, entry] : m_entries)
        s.unindexed += entry.indexable() && entry.signatureReason.isEmpty() ? 0 : 1;
    if (m_reading)
        s.state = IndexSummary::State::Rebuilding; // the takes are being read, the derivation follows
    else if (m_entries.empty())
        s.state = IndexSummary::State::Empty;
    else if (m_deriving || m_derivationWanted)
        s.state = IndexSummary::State::Rebuilding;
    else if (m_changes > 0)
        s.state = IndexSummary::State::Pending;
    else
        s.state = IndexSummary::State::UpToDate;
    s.buildMs = m_lastBuildMs;
    s.builtAt = m_builtAt;
    s.generation = m_generation;
    s.error = m_lastError;
    return s;
}

void LibraryWorker::emitSummary()
{
    emit indexChanged(summary());
}

// ---- reading ------------------------------------------------------------------

void LibraryWorker::fetchTake(quint64 request, qint64 id)
{
    if (!requireOpen(request))
        return;
    QString error;
    if (auto take = m_store->take(id, &error))
        emit takeFetched(request, id, *take);
    else
        emit requestFinished(request, false, error);
}

std::optional<LibraryWorker::Judgement> LibraryWorker::prepareJudgement(const QString &file, const LoadOptions &options,
                                                                        const std::optional<Take> &take,
                                                                        const QString &label, QString *error) const
{
    if (!m_store) {
        *error = tr("No library is open.");
        return std::nullopt;
    }
    Judgement j;
    if (take) {
        j.take = *take;
    } else {
        try {
            j.take = loadTake(file.toStdString(), options);
        } catch (const InputError &e) {
            *error = QString::fromStdString(e.what());
            return std::nullopt;
        } catch (const std::exception &e) {
            *error = file + QStringLiteral(": ") + QString::fromUtf8(e.what());
            return std::nullopt;
        }
    }
    j.index = snapshot();
    if (!j.index || j.index->size() == 0) {
        *error = tr("%1: the library has no indexed take to judge it against").arg(file);
        return std::nullopt;
    }
    // The label's takes as the index holds them, in id order.
    std::vector<qint64> ids;
    for (const auto &[id, entry] : m_entries)
        if (entry.label == label.toStdString() && j.index->slotOf(id))
            ids.push_back(id);
    std::sort(ids.begin(), ids.end());
    for (const qint64 id : ids) {
        QString why;
        std::optional<Take> reference = m_store->take(id, &why);
        if (!reference) {
            *error = tr("%1: take %2 of \"%3\" could not be read: %4").arg(file).arg(id).arg(label, why);
            return std::nullopt;
        }
        j.referenceIds.push_back(id);
        j.references.push_back(std::move(reference->frames));
    }
    return j;
}

void LibraryWorker::gradeAttempt(quint64 request, const QString &file, const LoadOptions &options,
                                 const std::optional<Take> &take, const QString &target)
{
    PracticeAttempt refused;
    refused.file = file;
    refused.target = target;
    if (const auto j = prepareJudgement(file, options, take, target, &refused.reason))
        emit attemptGraded(request, gradePracticeAttempt(*j->index, j->take, file, target, j->references, m_layout));
    else
        emit attemptGraded(request, refused);
}

void LibraryWorker::compareRecording(quint64 request, const QString &file, const LoadOptions &options,
                                     const std::optional<Take> &take, const ComparisonQuestion &question)
{
    const QString &label = question.referenceLabel;
    Comparison refused;
    refused.take = file;
    refused.referenceLabel = label;
    const auto j = prepareJudgement(file, options, take, label, &refused.error);
    if (!j) {
        if (m_store)
            joinHistory(refused, false); // the earlier comparisons stay in view
        emit compared(request, refused);
        return;
    }
    const bool cut = question.gaitCycles || question.window > 0;
    const WindowCalibration *pieces = cut ? &pieceCalibration(*j, question) : nullptr;
    Comparison c = compareWithReferences(*j->index, j->take, file, question, j->references, pieces, m_layout);
    joinHistory(c, question.keep && c.error.isEmpty());
    emit compared(request, c);
}

void LibraryWorker::joinHistory(Comparison &c, bool keep)
{
    QString why;
    const auto earlier = m_store->metaWithPrefix(comparisonKeyPrefix(c.referenceLabel), &why);
    if (!earlier) {
        c.historyNote = tr("The earlier comparisons could not be read: %1").arg(why);
        return;
    }
    // A file is kept under its absolute path, and the same file compared again in
    // the same windows replaces its earlier record: the trend has one point per
    // recording, not per press of the button. (A recording made in the window has
    // no file: each is its own.)
    const QFileInfo file(c.take);
    const QString path = file.isFile() ? file.absoluteFilePath() : QString();
    QStringList replaced;
    std::vector<ComparisonSummary> again;
    for (const auto &[key, record] : *earlier) {
        const auto summary = comparisonFromRecord(record, c.referenceLabel);
        if (!summary)
            continue;
        const bool same = !path.isEmpty() && summary->take == path && summary->window == c.window
                          && summary->gaitCycles == c.gaitCycles;
        if (same)
            replaced << key;
        (same ? again : c.history).push_back(*summary);
    }
    auto replaceNone = [&] { // the trend then lists this file's earlier comparisons too
        c.history.insert(c.history.end(), again.begin(), again.end());
        std::stable_sort(c.history.begin(), c.history.end(),
                         [](const auto &a, const auto &b) { return a.when < b.when; });
    };
    if (!keep) {
        replaceNone();
        return;
    }
    const QDateTime now = QDateTime::currentDateTimeUtc();
    ComparisonSummary summary = c.summary(now);
    if (!path.isEmpty())
        summary.take = path;
    if (m_store->isReadOnly())
        c.historyNote = tr("Not kept in the library's history: %1").arg(m_store->readOnlyReason());
    else if (!m_store->setMeta(comparisonKey(c.referenceLabel, now), comparisonRecord(summary, c.referenceLabel), &why,
                               replaced))
        c.historyNote = tr("Not kept in the library's history: %1").arg(why);
    else
        c.kept = true;
    if (!c.kept) {
        replaceNone();
        return;
    }
    c.historyNote = again.empty() && c.history.empty()
                        ? tr("Kept in the library's history: the first comparison with these references.")
                    : again.empty()
                        ? tr("Kept in the library's history, after %n earlier comparison(s) with these references.",
                             nullptr, int(c.history.size()))
                        : tr(
                            "Kept in the library's history in place of the earlier comparison of this file, after "
                            "%n other comparison(s) with these references.",
                            nullptr, int(c.history.size()));
}

void LibraryWorker::saveRecords(quint64 request, const std::vector<std::pair<QString, QJsonObject>> &records)
{
    if (!requireOpen(request))
        return;
    QString why;
    const bool ok = m_store->setMeta(records, &why);
    emit requestFinished(request, ok, ok ? QString() : why);
}

void LibraryWorker::readPracticeHistory(quint64 request, const QString &performer, const QDateTime &except)
{
    PracticeHistory history{performer, {}, {}};
    if (!m_store) {
        history.error = tr("No library is open.");
    } else {
        // The summaries, and the whole sessions only where one was kept before summaries were.
        auto records = m_store->metaWithPrefix(QLatin1String(kPracticeSummaryPrefix), &history.error);
        const auto sessions = m_store->metaKeysWithPrefix(QLatin1String(kPracticeSessionPrefix), &history.error);
        if (records && sessions) {
            QStringList summaries;
            for (const auto &[key, summary] : *records)
                summaries << key;
            for (const QString &key : practiceSessionsWithoutSummary(*sessions, summaries)) {
                const std::optional<QJsonObject> old = m_store->meta(key, &history.error);
                if (!old && history.error.isEmpty())
                    continue; // removed since it was listed (another client): not a session any more
                if (!old) {
                    records.reset();
                    break;
                }
                records->emplace_back(key, *old);
            }
        } else {
            records.reset();
        }
        if (records)
            history.sessions = practiceHistoryOf(*records, performer, except);
    }
    emit practiceHistoryRead(request, history);
}

void LibraryWorker::setLesson(quint64 request, const QString &name, const QStringList &labels)
{
    if (!requireOpen(request))
        return;
    QString why = lessonNameProblem(name);
    const bool ok = why.isEmpty()
                    && (labels.isEmpty() ? m_store->removeMeta(lessonKey(name), &why)
                                         : m_store->setMeta(lessonKey(name), lessonRecord(labels), &why));
    if (ok)
        readLessons();
    emit requestFinished(request, ok, ok ? QString() : why);
}

bool LibraryWorker::readLessons()
{
    QString why;
    const auto records = m_store->metaWithPrefix(QLatin1String(kLessonPrefix), &why);
    if (!records) {
        emit notify({Notification::Severity::Warning, tr("The library's lessons could not be read: %1").arg(why)});
        return false;
    }
    QList<Lesson> lessons;
    for (const auto &[key, record] : *records)
        if (std::optional<Lesson> lesson = lessonFromRecord(key, record))
            lessons << *lesson;
    // In one order on either back-end (the server's collation orders its keys its own way).
    std::sort(lessons.begin(), lessons.end(),
              [](const Lesson &a, const Lesson &b) { return readerOrderLess(a.name, b.name); });
    if (lessons == m_lessons)
        return false;
    m_lessons = lessons;
    emit lessonsChanged(m_lessons);
    return true;
}

const WindowCalibration &LibraryWorker::pieceCalibration(const Judgement &j, const ComparisonQuestion &question)
{
    const QString &label = question.referenceLabel;
    const int window = question.gaitCycles ? 0 : question.window;
    WindowCalibrationCache &cache = m_windowCalibration;
    if (cache.index.lock() == j.index && cache.label == label && cache.calibration.window == window
        && cache.calibration.gaitCycles == question.gaitCycles)
        return cache.calibration;
    // The references, and other labels' takes: every one up to a bound, beyond
    // it a reproducible spread over them in id order (each gives up to 16 windows).
    constexpr std::size_t kMostOtherTakes = 240;
    std::vector<CalibrationTake> takes;
    // The references' rates are the new recording's: the same person on the same device.
    for (std::size_t i = 0; i < j.referenceIds.size(); ++i)
        takes.push_back({j.referenceIds[i], label.toStdString(), j.references[i], j.take.frameRate});
    std::vector<qint64> others;
    for (const auto &[id, entry] : m_entries)
        if (entry.label != label.toStdString() && j.index->slotOf(id))
            others.push_back(id);
    std::sort(others.begin(), others.end());
    const std::size_t count = std::min(others.size(), kMostOtherTakes);
    for (std::size_t i = 0; i < count; ++i) {
        const qint64 id = others[i * others.size() / count];
        if (std::optional<Take> take = m_store->take(id))
            takes.push_back({id, take->label, std::move(take->frames), take->frameRate});
    }
    cache = {j.index, label,
             question.gaitCycles ? calibrateCycles(*j.index, label.toStdString(), takes)
                                 : calibrateWindows(*j.index, label.toStdString(), takes, window)};
    return cache.calibration;
}

void LibraryWorker::exportTakes(quint64 request, const QList<qint64> &ids, const QString &file)
{
    if (!requireOpen(request))
        return;
    const bool json = file.endsWith(QLatin1String(".json"), Qt::CaseInsensitive);
    QSaveFile out(file);
    if (!out.open(QIODevice::WriteOnly | QIODevice::Text)) {
        emit requestFinished(request, false, tr("%1 could not be written: %2").arg(file, out.errorString()));
        return;
    }
    int count = 0;
    QJsonArray array;
    QTextStream text(&out);
    if (!json)
        text << "take_id,label,performer,frame,channel,value\n";
    for (qint64 id : ids) {
        const auto take = m_store->take(id);
        if (!take)
            continue;
        ++count;
        const QString label = QString::fromStdString(take->label);
        const QString performer = QString::fromStdString(take->performer);
        if (json) {
            QJsonObject object;
            object[QStringLiteral("id")] = id;
            object[QStringLiteral("label")] = label;
            object[QStringLiteral("performer")] = performer;
            object[QStringLiteral("source")] = QString::fromStdString(take->source);
            object[QStringLiteral("frameRate")] = take->frameRate;
            QJsonArray channels;
            for (const auto &name : take->channelNames)
                channels.append(QString::fromStdString(name));
            object[QStringLiteral("channels")] = channels;
            QJsonArray rows;
            for (Eigen::Index r = 0; r < take->frames.rows(); ++r) {
                QJsonArray row;
                for (Eigen::Index c = 0; c < take->frames.cols(); ++c)
                    row.append(take->frames(r, c));
                rows.append(row);
            }
            object[QStringLiteral("frames")] = rows;
            array.append(object);
        } else {
            // Long format: one line per value keeps takes of different shapes in one table.
            auto quoted = [](QString s) {
                return QLatin1Char('"') + s.replace(QLatin1Char('"'), QLatin1String("\"\"")) + QLatin1Char('"');
            };
            for (Eigen::Index r = 0; r < take->frames.rows(); ++r)
                for (Eigen::Index c = 0; c < take->frames.cols(); ++c)
                    text << id << ',' << quoted(label) << ',' << quoted(performer) << ',' << r << ',' << c << ','
                         << QString::number(take->frames(r, c), 'g', 17) << '\n';
        }
    }
    if (json)
        out.write(QJsonDocument(array).toJson(QJsonDocument::Indented));
    else
        text.flush();
    if (!out.commit()) {
        emit requestFinished(request, false, tr("%1 could not be written: %2").arg(file, out.errorString()));
        return;
    }
    emit notify({Notification::Severity::Info,
                 tr("Exported %n take(s) to %1", nullptr, count).arg(QDir::toNativeSeparators(file))});
    emit requestFinished(request, true, {});
}

void LibraryWorker::writeExport(quint64 request, const QString &file, const QByteArray &bytes, const QString &what)
{
    QSaveFile out(file);
    if (!out.open(QIODevice::WriteOnly) || out.write(bytes) != bytes.size() || !out.commit()) {
        emit requestFinished(request, false, tr("%1 could not be written: %2").arg(file, out.errorString()));
        return;
    }
    emit notify({Notification::Severity::Info, tr("Exported %1 to %2").arg(what, QDir::toNativeSeparators(file))});
    emit requestFinished(request, true, {});
}

void LibraryWorker::check(quint64 request)
{
    if (!requireOpen(request))
        return;
    QStringList problems = m_store->checkIntegrity();
    // The stored derivation against one made now from the takes as they are.
    QString verdict;
    bool ok = true;
    QString error;
    const auto stored = m_store->meta(QStringLiteral("derivation"), &error);
    std::vector<std::tuple<quint64, std::string, std::string, qint64>> order;
    for (const auto &[id, entry] : m_entries)
        if (entry.indexable())
            order.emplace_back(entry.checksum, entry.label, entry.group, id);
    std::sort(order.begin(), order.end());
    const quint64 fingerprint = fingerprintOf(order);
    if (!m_openMismatch.isEmpty()) {
        verdict =
            tr("the derivation stored in the library did not match its takes when it was opened (%1); it has been "
               "derived again")
                .arg(m_openMismatch);
        ok = false;
    } else if (!stored) {
        verdict = order.empty() ? tr("no derivation (the library has no indexable take)")
                                : tr("no derivation stored yet")
                                      + (error.isEmpty() ? QString() : QStringLiteral(" (%1)").arg(error));
        ok = order.empty() && error.isEmpty();
    } else if (const auto record = derivationFromJson(*stored, &error); !record) {
        verdict = tr("the stored derivation is unreadable: %1").arg(error);
        ok = false;
    } else if (record->fingerprint != fingerprint || record->takes != order.size()) {
        verdict = tr("the stored derivation is out of date (it covers %1 takes; %2 are indexable now); it is "
                     "re-derived when the "
                     "library is next opened or changed")
                      .arg(record->takes)
                      .arg(order.size());
    } else {
        DerivationInput input;
        input.count = order.size();
        input.moments = [&](std::size_t i) { return *m_entries.at(std::get<3>(order[i])).moments; };
        input.frames = [&](std::size_t i) { return m_entries.at(std::get<3>(order[i])).frames; }; // DTW's verdict
        input.id = [&](std::size_t i) { return std::int64_t(std::get<3>(order[i])); };
        input.label = [&](std::size_t i) { return std::get<1>(order[i]); };
        input.group = [&](std::size_t i) { return std::get<2>(order[i]); };
        try {
            const DerivationResult fresh = deriveIndex(input, record->params);
            QString difference;
            const DerivationRecord now = DerivationRecord::of(fresh.index, fingerprint, order.size());
            if (record->agreesWith(now, 1e-9, &difference)) {
                verdict = tr("the stored derivation matches the takes (%n take(s))", nullptr, int(order.size()));
            } else {
                verdict = tr("the stored derivation does not match the takes: %1").arg(difference);
                ok = false;
            }
        } catch (const std::exception &e) {
            verdict = tr("the index cannot be derived: %1").arg(QString::fromUtf8(e.what()));
            ok = false;
        }
    }
    emit checkFinished(request, problems, verdict, ok);
}

} // namespace motiondex
