#include "index_worker.h"

#include "take_loader.h"
#include "take_store.h"
#include "readers/reader_registry.h"
#include "input_error.h"

#include <QDir>
#include <QDirIterator>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QMutexLocker>
#include <QSaveFile>
#include <QTextStream>
#include <QTimer>

#include <algorithm>

namespace motiondex {

namespace {

QList<TakeInfo> toList(const std::vector<TakeInfo> &v)
{
    return QList<TakeInfo>(v.begin(), v.end());
}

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

} // namespace

IndexWorker::IndexWorker(QObject *parent)
    : QObject(parent)
{
    qRegisterMetaType<motiondex::TakeInfo>();
    qRegisterMetaType<QList<motiondex::TakeInfo>>();
    qRegisterMetaType<motiondex::IndexSummary>();
    qRegisterMetaType<motiondex::Take>();
    qRegisterMetaType<motiondex::IndexParams>();
    qRegisterMetaType<QList<motiondex::ImportFailure>>();
    qRegisterMetaType<QList<qint64>>();
}

IndexWorker::~IndexWorker() = default;

std::shared_ptr<const MotionIndex> IndexWorker::snapshot() const
{
    QMutexLocker lock(&m_snapshotMutex);
    return m_snapshot;
}

std::shared_ptr<const IndexWorker::Inputs> IndexWorker::inputs() const
{
    QMutexLocker lock(&m_snapshotMutex);
    return m_inputs;
}

void IndexWorker::openLibrary(const QString &path)
{
    emit busyChanged(true, tr("Opening %1").arg(QDir::toNativeSeparators(path)));
    auto store = std::make_unique<TakeStore>();
    QString error;
    QDir().mkpath(QFileInfo(path).absolutePath());
    if (!store->open(path, &error)) {
        emit busyChanged(false, QString());
        emit libraryFailed(path, error);
        return;
    }
    const std::vector<TakeInfo> infos = store->list(&error);
    if (!error.isEmpty()) {
        emit busyChanged(false, QString());
        emit libraryFailed(path, error);
        return;
    }
    m_store = std::move(store);
    m_entries.clear();
    // Signatures are recomputed from the frames rather than cached in the file:
    // one m·n² product per take, and the file stays a plain record of frames.
    m_store->forEach([this](qint64 id, Take &&take) {
        try {
            m_entries[id] = Entry{take.label, computeSignature(take.frames)};
        } catch (const std::exception &) {
            // A take without a meaningful signature stays in the library but not in the index.
        }
    });
    emit libraryOpened(path, toList(infos));
    doRebuild();
    emit busyChanged(false, QString());
}

void IndexWorker::closeLibrary()
{
    m_store.reset();
    m_entries.clear();
    publish(std::make_shared<MotionIndex>(), 0.0);
}

bool IndexWorker::requireOpen()
{
    if (m_store)
        return true;
    emit errorOccurred(tr("No library is open."));
    return false;
}

void IndexWorker::importPaths(const QStringList &paths, const LoadOptions &options, const QString &performer)
{
    m_cancel = false;
    if (!requireOpen()) {
        emit importFinished(0, {}, false);
        return;
    }
    const QStringList files = expandPaths(paths);
    QList<ImportFailure> failures;
    std::vector<Take> batch;
    int imported = 0;
    bool cancelled = false;
    const auto flush = [&] {
        if (batch.empty())
            return;
        const std::size_t n = batch.size();
        storeAndIndex(std::move(batch));
        batch.clear();
        imported += int(n);
    };
    for (int i = 0; i < files.size(); ++i) {
        if (m_cancel) {
            cancelled = true;
            break;
        }
        emit importProgress(i, int(files.size()), files.at(i));
        try {
            Take take = loadTake(files.at(i).toStdString(), options);
            if (!performer.isEmpty())
                take.performer = performer.toStdString();
            batch.push_back(std::move(take));
        } catch (const InputError &e) {
            failures.append({files.at(i), QString::fromStdString(e.reason().empty() ? e.what() : e.where() + ": " + e.reason())});
        } catch (const std::exception &e) {
            failures.append({files.at(i), QString::fromUtf8(e.what())});
        }
        // Commit in batches so a cancelled or interrupted import keeps what it read.
        if (batch.size() >= 64)
            flush();
    }
    flush();
    emit importProgress(int(files.size()), int(files.size()), QString());
    emit importFinished(imported, failures, cancelled);
}

void IndexWorker::addTakes(std::vector<Take> takes)
{
    if (!requireOpen())
        return;
    storeAndIndex(std::move(takes));
}

void IndexWorker::storeAndIndex(std::vector<Take> takes)
{
    QString error;
    const auto added = m_store->add(takes, &error);
    if (!added) {
        emit errorOccurred(error);
        return;
    }
    QElapsedTimer timer;
    timer.start();
    auto current = snapshot();
    // Incremental enroll: the new takes go into a copy of the published index
    // with its Z; a rebuild is what re-derives Z, the ranges and δ.
    auto next = current ? std::make_shared<MotionIndex>(*current) : std::make_shared<MotionIndex>();
    bool indexed = false;
    for (std::size_t i = 0; i < takes.size(); ++i) {
        try {
            Entry entry{takes[i].label, computeSignature(takes[i].frames)};
            const qint64 id = (*added)[i].id;
            if (!next->isEmpty() && next->attributes() != entry.signature.attributes())
                throw std::invalid_argument("it has a different number of channels than the library");
            m_entries[id] = entry;
            next->insert({id, entry.label, entry.signature});
            indexed = true;
        } catch (const std::exception &e) {
            emit errorOccurred(tr("%1 is in the library but not in the index: %2")
                                   .arg(QString::fromStdString(takes[i].source), QString::fromUtf8(e.what())));
        }
    }
    publishInputs();
    emit takesAdded(toList(*added));
    if (indexed) {
        if (current && current->isEmpty() && m_entries.size() > 1)
            doRebuild(); // the first takes of a library: derive Z and δ from all of them
        else
            publish(next, timer.nsecsElapsed() / 1e6);
    }
}

void IndexWorker::removeTakes(const QList<qint64> &ids)
{
    if (!requireOpen())
        return;
    QString error;
    if (!m_store->remove(ids, &error)) {
        emit errorOccurred(error);
        return;
    }
    auto current = snapshot();
    auto next = current ? std::make_shared<MotionIndex>(*current) : std::make_shared<MotionIndex>();
    for (qint64 id : ids) {
        m_entries.erase(id);
        next->remove(id);
    }
    publishInputs();
    emit takesRemoved(ids);
    publish(next, 0.0);
}

void IndexWorker::setLabel(qint64 id, const QString &label)
{
    if (!requireOpen())
        return;
    QString error;
    if (!m_store->setLabel(id, label, &error)) {
        emit errorOccurred(error);
        return;
    }
    auto it = m_entries.find(id);
    if (it != m_entries.end()) {
        it->second.label = label.toStdString();
        auto current = snapshot();
        if (current && current->slotOf(id)) {
            auto next = std::make_shared<MotionIndex>(*current);
            next->insert({id, it->second.label, it->second.signature}); // replaces the id
            publish(next, 0.0);
        }
    }
    emit labelChanged(id, label);
}

void IndexWorker::setParams(const IndexParams &params)
{
    m_params = params;
    // Slider drags send many requests; queued behind each other they collapse into one build.
    if (!m_rebuildPending) {
        m_rebuildPending = true;
        QTimer::singleShot(0, this, [this] {
            m_rebuildPending = false;
            doRebuild();
        });
    }
}

void IndexWorker::rebuild()
{
    doRebuild();
}

void IndexWorker::doRebuild()
{
    emit busyChanged(true, tr("Rebuilding the index"));
    Inputs inputs;
    inputs.reserve(m_entries.size());
    for (const auto &[id, entry] : m_entries)
        inputs.push_back({id, entry.label, entry.signature});
    std::sort(inputs.begin(), inputs.end(), [](const auto &a, const auto &b) { return a.id < b.id; });
    QElapsedTimer timer;
    timer.start();
    std::shared_ptr<const MotionIndex> next;
    QString error;
    try {
        next = inputs.empty() ? std::make_shared<MotionIndex>() : std::make_shared<MotionIndex>(MotionIndex::build(inputs, m_params));
    } catch (const std::exception &e) {
        error = QString::fromUtf8(e.what());
    }
    {
        QMutexLocker lock(&m_snapshotMutex);
        m_inputs = std::make_shared<const Inputs>(std::move(inputs));
    }
    if (next)
        publish(next, timer.nsecsElapsed() / 1e6);
    else
        publish(snapshot(), 0.0, error);
    emit busyChanged(false, QString());
}

void IndexWorker::publishInputs()
{
    auto inputs = std::make_shared<Inputs>();
    inputs->reserve(m_entries.size());
    for (const auto &[id, entry] : m_entries)
        inputs->push_back({id, entry.label, entry.signature});
    std::sort(inputs->begin(), inputs->end(), [](const auto &a, const auto &b) { return a.id < b.id; });
    QMutexLocker lock(&m_snapshotMutex);
    m_inputs = std::move(inputs);
}

void IndexWorker::publish(std::shared_ptr<const MotionIndex> index, double buildMs, const QString &error)
{
    if (!index)
        index = std::make_shared<MotionIndex>();
    {
        QMutexLocker lock(&m_snapshotMutex);
        m_snapshot = index;
    }
    IndexSummary summary;
    summary.stats = index->stats();
    summary.params = index->isEmpty() ? m_params : index->params();
    summary.buildMs = buildMs;
    summary.builtAt = QDateTime::currentDateTime();
    summary.error = error;
    emit indexChanged(summary);
}

void IndexWorker::fetchTake(qint64 id, int purpose)
{
    if (!requireOpen())
        return;
    if (auto take = m_store->take(id))
        emit takeFetched(id, purpose, *take);
    else
        emit errorOccurred(tr("Take %1 is no longer in the library.").arg(id));
}

void IndexWorker::exportTakes(const QList<qint64> &ids, const QString &file)
{
    if (!requireOpen())
        return;
    const bool json = file.endsWith(QLatin1String(".json"), Qt::CaseInsensitive);
    QSaveFile out(file);
    if (!out.open(QIODevice::WriteOnly | QIODevice::Text)) {
        emit exportFinished(file, 0, out.errorString());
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
            auto quoted = [](QString s) { return QLatin1Char('"') + s.replace(QLatin1Char('"'), QLatin1String("\"\"")) + QLatin1Char('"'); };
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
        emit exportFinished(file, 0, out.errorString());
        return;
    }
    emit exportFinished(file, count, QString());
}

} // namespace motiondex
