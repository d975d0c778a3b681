// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "library_store.h"

#include <QAtomicInt>
#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QSqlError>
#include <QSqlQuery>
#include <QtEndian>
#include <QThread>
#include <QVariant>

#include <chrono>

namespace motiondex {

namespace {

QAtomicInt connectionCounter;

// SQLite refuses blobs above its length limit (10⁹ bytes by default).
constexpr qint64 kMaxBlobBytes = 1'000'000'000;

bool isLockError(const QSqlError &error)
{
    const QString text = error.text();
    return text.contains(QLatin1String("locked"), Qt::CaseInsensitive)
           || text.contains(QLatin1String("busy"), Qt::CaseInsensitive);
}

QString explain(const QSqlError &error, const QString &path)
{
    const QString text = error.text();
    if (isLockError(error))
        return QStringLiteral("The library %1 is locked by another program. Close it there or choose another library.")
            .arg(path);
    if (text.contains(QLatin1String("readonly"), Qt::CaseInsensitive)
        || text.contains(QLatin1String("read-only"), Qt::CaseInsensitive))
        return QStringLiteral("The library %1 is read-only. Choose a library you can write to.").arg(path);
    if (text.contains(QLatin1String("not a database"), Qt::CaseInsensitive))
        return QStringLiteral(
                   "%1 is not a MotionDex library, or it is damaged (it is not an SQLite file). It was left "
                   "unchanged; choose another library.")
            .arg(path);
    if (text.contains(QLatin1String("malformed"), Qt::CaseInsensitive)
        || text.contains(QLatin1String("corrupt"), Qt::CaseInsensitive))
        return QStringLiteral("The library %1 is damaged (%2). Choose another library.").arg(path, text);
    return QStringLiteral("The library %1 cannot be used: %2").arg(path, text);
}

QString channelsToJson(const std::vector<std::string> &names)
{
    QJsonArray array;
    for (const std::string &name : names)
        array.append(QString::fromStdString(name));
    return QString::fromUtf8(QJsonDocument(array).toJson(QJsonDocument::Compact));
}

std::vector<std::string> channelsFromJson(const QString &json)
{
    std::vector<std::string> names;
    for (const QJsonValue &value : QJsonDocument::fromJson(json.toUtf8()).array())
        names.push_back(value.toString().toStdString());
    return names;
}

// One schema, built up by versions: a new file runs every step, an older one the steps it lacks.
struct Migration
{
    int version;
    std::vector<const char *> statements;
};

const std::vector<Migration> &migrations()
{
    static const std::vector<Migration> list = {
        {1,
         {"CREATE TABLE meta(key TEXT PRIMARY KEY, value TEXT NOT NULL)",
          "CREATE TABLE takes(id INTEGER PRIMARY KEY AUTOINCREMENT, label TEXT NOT NULL, "
          "performer TEXT NOT NULL DEFAULT '', source TEXT NOT NULL DEFAULT '', created TEXT NOT NULL, "
          "frame_rate REAL NOT NULL, rows INTEGER NOT NULL, cols INTEGER NOT NULL, channels TEXT NOT NULL, "
          "frames BLOB NOT NULL)"}},
        // Version 2: a checksum of every frame blob, verified on read; filled in for older rows by migrate().
        {2, {"ALTER TABLE takes ADD COLUMN checksum INTEGER"}},
    };
    return list;
}

TakeInfo infoFrom(const QSqlQuery &q)
{
    TakeInfo info;
    info.id = q.value(0).toLongLong();
    info.label = q.value(1).toString();
    info.performer = q.value(2).toString();
    info.source = q.value(3).toString();
    info.created = QDateTime::fromString(q.value(4).toString(), Qt::ISODate);
    info.frameRate = q.value(5).toDouble();
    info.frames = q.value(6).toInt();
    info.attributes = q.value(7).toInt();
    return info;
}

} // namespace

LibraryStore::LibraryStore()
    : m_connection(QStringLiteral("motiondex-store-%1").arg(connectionCounter.fetchAndAddRelaxed(1)))
{}

LibraryStore::~LibraryStore()
{
    close();
}

bool LibraryStore::isOpen() const
{
    return QSqlDatabase::contains(m_connection) && QSqlDatabase::database(m_connection, false).isOpen();
}

void LibraryStore::close()
{
    if (QSqlDatabase::contains(m_connection)) {
        {
            QSqlDatabase db = QSqlDatabase::database(m_connection, false);
            db.close();
        }
        QSqlDatabase::removeDatabase(m_connection);
    }
    m_path.clear();
    m_readOnly = false;
}

bool LibraryStore::open(const QString &path, QString *error)
{
    close();
    const QFileInfo file(path);
    if (file.exists() && !file.isFile()) {
        *error = QStringLiteral("%1 is not a file. Choose a library file.").arg(path);
        return false;
    }
    const bool exists = file.exists();
    m_readOnly = exists && !file.isWritable();
    int version = 0;
    {
        QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), m_connection);
        db.setDatabaseName(path);
        // Another process holding a write lock: wait briefly, then report it.
        db.setConnectOptions(m_readOnly ? QStringLiteral("QSQLITE_BUSY_TIMEOUT=1500;QSQLITE_OPEN_READONLY")
                                        : QStringLiteral("QSQLITE_BUSY_TIMEOUT=1500"));
        if (!db.open()) {
            *error = explain(db.lastError(), path);
            db = QSqlDatabase();
            close();
            return false;
        }
        m_path = path;
        if (!inspect(db, &version, error)) {
            db = QSqlDatabase();
            close();
            return false;
        }
        QSqlQuery(db).exec(QStringLiteral("PRAGMA synchronous=FULL"));
    }
    if (version < schemaVersion) {
        if (m_readOnly) {
            *error = version == 0 ? QStringLiteral("The library %1 is empty and read-only.").arg(path)
                                  : QStringLiteral("The library %1 needs upgrading but is read-only.").arg(path);
            close();
            return false;
        }
        if (!migrate(version, error)) {
            close();
            return false;
        }
    } else if (!m_readOnly) {
        // Take the write lock once (and write nothing), so that a library
        // locked by another program is found now rather than at the first enroll.
        const bool locked = !transact([](QSqlDatabase &, QString *) { return true; }, error);
        if (locked) {
            close();
            return false;
        }
    }
    return true;
}

bool LibraryStore::inspect(QSqlDatabase &db, int *version, QString *error)
{
    QSqlQuery q(db);
    if (!q.exec(QStringLiteral("PRAGMA quick_check")) || !q.next()) {
        *error = explain(q.lastError(), m_path);
        return false;
    }
    if (q.value(0).toString() != QLatin1String("ok")) {
        *error = QStringLiteral("The library %1 is damaged (%2). Choose another library.")
                     .arg(m_path, q.value(0).toString());
        return false;
    }
    QStringList tables;
    if (!q.exec(QStringLiteral(
            "SELECT name FROM sqlite_master WHERE type='table' AND name NOT LIKE 'sqlite_%' ORDER BY name"))) {
        *error = explain(q.lastError(), m_path);
        return false;
    }
    while (q.next())
        tables << q.value(0).toString();
    if (tables.isEmpty()) {
        *version = 0; // a new, empty file
        return true;
    }
    if (!tables.contains(QLatin1String("meta")) || !tables.contains(QLatin1String("takes"))) {
        *error =
            QStringLiteral(
                "%1 is not a MotionDex library (it holds the tables %2). It was left unchanged; choose another file.")
                .arg(m_path, tables.join(QStringLiteral(", ")));
        return false;
    }
    if (!q.exec(QStringLiteral("SELECT value FROM meta WHERE key='schema_version'")) || !q.next()) {
        *error = QStringLiteral("%1 is not a MotionDex library (it has no schema version). It was left unchanged.")
                     .arg(m_path);
        return false;
    }
    bool ok = false;
    *version = q.value(0).toString().trimmed().toInt(&ok);
    if (!ok || *version < 1) {
        *error = QStringLiteral(
                     "The library %1 is damaged: its schema version \"%2\" is not a number. It was left unchanged.")
                     .arg(m_path, q.value(0).toString());
        return false;
    }
    if (*version > schemaVersion) {
        *error = QStringLiteral(
                     "The library %1 was written by a newer MotionDex (schema %2; this version reads up to %3). "
                     "It was left unchanged.")
                     .arg(m_path)
                     .arg(*version)
                     .arg(schemaVersion);
        return false;
    }
    return true;
}

bool LibraryStore::migrate(int from, QString *error)
{
    return transact(
        [&](QSqlDatabase &db, QString *failure) {
            QSqlQuery q(db);
            for (const Migration &m : migrations()) {
                if (m.version <= from)
                    continue;
                for (const char *sql : m.statements) {
                    if (!q.exec(QString::fromLatin1(sql))) {
                        *failure = explain(q.lastError(), m_path);
                        return false;
                    }
                }
                if (m.version == 2 && from >= 1) {
                    // Older rows get their checksum now, from the frames as they are.
                    QSqlQuery rows(db);
                    rows.setForwardOnly(true);
                    QSqlQuery update(db);
                    update.prepare(QStringLiteral("UPDATE takes SET checksum=? WHERE id=?"));
                    if (!rows.exec(QStringLiteral("SELECT id, frames FROM takes"))) {
                        *failure = explain(rows.lastError(), m_path);
                        return false;
                    }
                    while (rows.next()) {
                        update.addBindValue(qint64(checksum(rows.value(1).toByteArray())));
                        update.addBindValue(rows.value(0).toLongLong());
                        if (!update.exec()) {
                            *failure = explain(update.lastError(), m_path);
                            return false;
                        }
                    }
                }
            }
            q.prepare(QStringLiteral("INSERT OR REPLACE INTO meta(key, value) VALUES('schema_version', ?)"));
            q.addBindValue(QString::number(schemaVersion));
            if (!q.exec()) {
                *failure = explain(q.lastError(), m_path);
                return false;
            }
            return true;
        },
        error);
}

bool LibraryStore::transact(const std::function<bool(QSqlDatabase &, QString *)> &body, QString *error) const
{
    QSqlDatabase db = QSqlDatabase::database(m_connection);
    // Each attempt already waits up to the busy timeout (1.5 s) inside SQLite;
    // three attempts give another program about five seconds to let go.
    constexpr int attempts = 3;
    for (int attempt = 1;; ++attempt) {
        QSqlQuery q(db);
        bool lockFailure = false;
        if (!q.exec(QStringLiteral("BEGIN IMMEDIATE"))) {
            lockFailure = isLockError(q.lastError());
            *error = explain(q.lastError(), m_path);
        } else {
            QString failure;
            if (body(db, &failure) && q.exec(QStringLiteral("COMMIT")))
                return true;
            lockFailure = failure.isEmpty() && isLockError(q.lastError());
            *error = failure.isEmpty() ? explain(q.lastError(), m_path) : failure;
            QSqlQuery(db).exec(QStringLiteral("ROLLBACK"));
        }
        if (!lockFailure || attempt == attempts)
            return false;
        QThread::msleep(200);
    }
}

bool LibraryStore::requireWritable(QString *error) const
{
    if (!m_readOnly)
        return true;
    *error = QStringLiteral("The library %1 is read-only: it can be searched but not changed.").arg(m_path);
    return false;
}

std::vector<TakeInfo> LibraryStore::list(QString *error) const
{
    std::vector<TakeInfo> result;
    QSqlQuery q(QSqlDatabase::database(m_connection));
    q.setForwardOnly(true);
    if (!q.exec(QStringLiteral(
            "SELECT id, label, performer, source, created, frame_rate, rows, cols FROM takes ORDER BY id"))) {
        if (error)
            *error = explain(q.lastError(), m_path);
        return result;
    }
    while (q.next())
        result.push_back(infoFrom(q));
    return result;
}

namespace {

Take takeFrom(const QSqlQuery &q, QString *problem, quint64 *sum)
{
    // Columns: id, label, performer, source, frame_rate, rows, cols, channels, frames, checksum.
    Take t;
    t.label = q.value(1).toString().toStdString();
    t.performer = q.value(2).toString().toStdString();
    t.source = q.value(3).toString().toStdString();
    t.frameRate = q.value(4).toDouble();
    t.channelNames = channelsFromJson(q.value(7).toString());
    const QByteArray blob = q.value(8).toByteArray();
    const quint64 actual = LibraryStore::checksum(blob);
    if (sum)
        *sum = actual;
    if (!q.value(9).isNull() && quint64(q.value(9).toLongLong()) != actual) {
        *problem = QStringLiteral("its frames do not match their checksum (the file was damaged)");
        return t;
    }
    if (auto frames = LibraryStore::decodeFrames(blob, q.value(5).toLongLong(), q.value(6).toLongLong(), problem))
        t.frames = std::move(*frames);
    return t;
}

const QString kTakeColumns = QStringLiteral(
    "id, label, performer, source, frame_rate, rows, cols, channels, frames, checksum");

} // namespace

std::optional<Take> LibraryStore::take(qint64 id, QString *error) const
{
    QSqlQuery q(QSqlDatabase::database(m_connection));
    q.prepare(QStringLiteral("SELECT %1 FROM takes WHERE id=?").arg(kTakeColumns));
    q.addBindValue(id);
    if (!q.exec()) {
        if (error)
            *error = explain(q.lastError(), m_path);
        return std::nullopt;
    }
    if (!q.next()) {
        if (error)
            *error = QStringLiteral("Take %1 is no longer in the library.").arg(id);
        return std::nullopt;
    }
    QString problem;
    Take t = takeFrom(q, &problem, nullptr);
    if (!problem.isEmpty()) {
        if (error)
            *error = QStringLiteral("Take %1 cannot be read: %2.").arg(id).arg(problem);
        return std::nullopt;
    }
    return t;
}

bool LibraryStore::forEach(const Visitor &visit, QString *error) const
{
    QSqlQuery q(QSqlDatabase::database(m_connection));
    q.setForwardOnly(true);
    if (!q.exec(QStringLiteral("SELECT %1 FROM takes ORDER BY id").arg(kTakeColumns))) {
        *error = explain(q.lastError(), m_path);
        return false;
    }
    while (q.next()) {
        QString problem;
        quint64 sum = 0;
        Take t = takeFrom(q, &problem, &sum);
        visit(q.value(0).toLongLong(), std::move(t), sum, problem);
    }
    return true;
}

std::optional<std::vector<TakeInfo>> LibraryStore::insert(QSqlDatabase &db, const std::vector<Take> &takes,
                                                          const std::vector<qint64> &ids,
                                                          const std::vector<QDateTime> &created, QString *error) const
{
    std::vector<TakeInfo> added;
    QSqlQuery q(db);
    q.prepare(
        ids.empty()
            ? QStringLiteral("INSERT INTO takes(label, performer, source, created, frame_rate, rows, cols, channels, "
                             "frames, checksum) VALUES(?, ?, ?, ?, ?, ?, ?, ?, ?, ?)")
            : QStringLiteral("INSERT INTO takes(label, performer, source, created, frame_rate, rows, cols, channels, "
                             "frames, checksum, id) VALUES(?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)"));
    const QDateTime now = QDateTime::currentDateTime();
    for (std::size_t i = 0; i < takes.size(); ++i) {
        const Take &t = takes[i];
        const auto blob = encodeFrames(t.frames, error);
        if (!blob) {
            *error = QStringLiteral("%1: %2").arg(QString::fromStdString(t.source), *error);
            return std::nullopt;
        }
        TakeInfo info;
        info.label = QString::fromStdString(t.label);
        info.performer = QString::fromStdString(t.performer);
        info.source = QString::fromStdString(t.source);
        info.created = created.empty() ? now : created[i];
        info.frameRate = t.frameRate;
        info.frames = int(t.frames.rows());
        info.attributes = int(t.frames.cols());
        q.addBindValue(info.label);
        q.addBindValue(info.performer);
        q.addBindValue(info.source);
        q.addBindValue(info.created.toString(Qt::ISODate));
        q.addBindValue(t.frameRate);
        q.addBindValue(qint64(t.frames.rows()));
        q.addBindValue(qint64(t.frames.cols()));
        q.addBindValue(channelsToJson(t.channelNames));
        q.addBindValue(*blob);
        q.addBindValue(qint64(checksum(*blob)));
        if (!ids.empty())
            q.addBindValue(ids[i]);
        if (!q.exec()) {
            *error = explain(q.lastError(), m_path);
            return std::nullopt;
        }
        info.id = ids.empty() ? q.lastInsertId().toLongLong() : ids[i];
        added.push_back(info);
    }
    return added;
}

std::optional<std::vector<TakeInfo>> LibraryStore::add(const std::vector<Take> &takes, QString *error,
                                                       const LibraryLayout *layout)
{
    if (!requireWritable(error))
        return std::nullopt;
    std::optional<std::vector<TakeInfo>> added;
    const bool ok = transact(
        [&](QSqlDatabase &db, QString *failure) {
            added = insert(db, takes, {}, {}, failure);
            if (!added)
                return false;
            if (layout) {
                QSqlQuery q(db);
                q.prepare(QStringLiteral("INSERT OR REPLACE INTO meta(key, value) VALUES('channel_layout', ?)"));
                q.addBindValue(QString::fromUtf8(
                    QJsonDocument(QJsonObject{{QStringLiteral("names"), QJsonArray::fromStringList(layout->names)}})
                        .toJson(QJsonDocument::Compact)));
                if (!q.exec()) {
                    *failure = explain(q.lastError(), m_path);
                    return false;
                }
            }
            return true;
        },
        error);
    return ok ? added : std::nullopt;
}

std::optional<std::vector<TakeInfo>> LibraryStore::restore(const StoredTakes &stored, QString *error)
{
    if (!requireWritable(error))
        return std::nullopt;
    std::vector<Take> takes;
    std::vector<qint64> ids;
    std::vector<QDateTime> created;
    for (const StoredTake &s : stored) {
        takes.push_back(s.take);
        ids.push_back(s.id);
        created.push_back(s.created);
    }
    std::optional<std::vector<TakeInfo>> added;
    const bool ok = transact(
        [&](QSqlDatabase &db, QString *failure) {
            added = insert(db, takes, ids, created, failure);
            return added.has_value();
        },
        error);
    return ok ? added : std::nullopt;
}

std::optional<StoredTakes> LibraryStore::remove(const QList<qint64> &ids, QString *error)
{
    if (!requireWritable(error))
        return std::nullopt;
    StoredTakes removed;
    const bool ok = transact(
        [&](QSqlDatabase &db, QString *failure) {
            removed.clear();
            QSqlQuery read(db);
            read.prepare(QStringLiteral("SELECT %1, created FROM takes WHERE id=?").arg(kTakeColumns));
            QSqlQuery del(db);
            del.prepare(QStringLiteral("DELETE FROM takes WHERE id=?"));
            for (qint64 id : ids) {
                read.addBindValue(id);
                if (!read.exec()) {
                    *failure = explain(read.lastError(), m_path);
                    return false;
                }
                if (!read.next())
                    continue; // already gone
                QString problem;
                StoredTake s;
                s.id = id;
                s.take = takeFrom(read, &problem, nullptr);
                s.created = QDateTime::fromString(read.value(10).toString(), Qt::ISODate);
                read.finish();
                del.addBindValue(id);
                if (!del.exec()) {
                    *failure = explain(del.lastError(), m_path);
                    return false;
                }
                if (problem.isEmpty()) // a damaged take cannot come back; the rest can
                    removed.push_back(std::move(s));
            }
            return true;
        },
        error);
    return ok ? std::optional<StoredTakes>(std::move(removed)) : std::nullopt;
}

bool LibraryStore::setLabels(const QList<qint64> &ids, const QStringList &labels, QString *error)
{
    if (!requireWritable(error))
        return false;
    if (ids.size() != labels.size()) {
        *error = QStringLiteral("one label per take is needed");
        return false;
    }
    return transact(
        [&](QSqlDatabase &db, QString *failure) {
            QSqlQuery q(db);
            q.prepare(QStringLiteral("UPDATE takes SET label=? WHERE id=?"));
            for (qsizetype i = 0; i < ids.size(); ++i) {
                q.addBindValue(labels[i]);
                q.addBindValue(ids[i]);
                if (!q.exec()) {
                    *failure = explain(q.lastError(), m_path);
                    return false;
                }
            }
            return true;
        },
        error);
}

std::optional<QJsonObject> LibraryStore::meta(const QString &key, QString *error) const
{
    QSqlQuery q(QSqlDatabase::database(m_connection));
    q.prepare(QStringLiteral("SELECT value FROM meta WHERE key=?"));
    q.addBindValue(key);
    if (!q.exec()) {
        if (error)
            *error = explain(q.lastError(), m_path);
        return std::nullopt;
    }
    if (!q.next())
        return std::nullopt;
    QJsonParseError parse;
    const QJsonDocument doc = QJsonDocument::fromJson(q.value(0).toString().toUtf8(), &parse);
    if (!doc.isObject()) {
        if (error)
            *error = QStringLiteral("The library's \"%1\" setting is unreadable (%2).").arg(key, parse.errorString());
        return std::nullopt;
    }
    return doc.object();
}

bool LibraryStore::setMeta(const QString &key, const QJsonObject &value, QString *error)
{
    if (!requireWritable(error))
        return false;
    return transact(
        [&](QSqlDatabase &db, QString *failure) {
            QSqlQuery q(db);
            q.prepare(QStringLiteral("INSERT OR REPLACE INTO meta(key, value) VALUES(?, ?)"));
            q.addBindValue(key);
            q.addBindValue(QString::fromUtf8(QJsonDocument(value).toJson(QJsonDocument::Compact)));
            if (!q.exec()) {
                *failure = explain(q.lastError(), m_path);
                return false;
            }
            return true;
        },
        error);
}

bool LibraryStore::removeMeta(const QString &key, QString *error)
{
    if (!requireWritable(error))
        return false;
    return transact(
        [&](QSqlDatabase &db, QString *failure) {
            QSqlQuery q(db);
            q.prepare(QStringLiteral("DELETE FROM meta WHERE key=?"));
            q.addBindValue(key);
            if (!q.exec()) {
                *failure = explain(q.lastError(), m_path);
                return false;
            }
            return true;
        },
        error);
}

QStringList LibraryStore::checkIntegrity() const
{
    QStringList problems;
    QSqlQuery q(QSqlDatabase::database(m_connection));
    if (!q.exec(QStringLiteral("PRAGMA integrity_check"))) {
        problems << explain(q.lastError(), m_path);
        return problems;
    }
    while (q.next())
        if (q.value(0).toString() != QLatin1String("ok"))
            problems << QStringLiteral("SQLite: %1").arg(q.value(0).toString());
    QString error;
    const bool read = forEach(
        [&](qint64 id, Take &&, quint64, const QString &problem) {
            if (!problem.isEmpty())
                problems << QStringLiteral("take %1: %2").arg(id).arg(problem);
        },
        &error);
    if (!read)
        problems << error;
    return problems;
}

std::optional<QByteArray> LibraryStore::encodeFrames(const Eigen::MatrixXd &frames, QString *error)
{
    const qint64 bytes = qint64(frames.size()) * qint64(sizeof(double));
    if (frames.size() < 0 || bytes > kMaxBlobBytes) {
        *error = QStringLiteral("the take holds %1 values (%2 bytes); a library stores at most %3 bytes per take")
                     .arg(qint64(frames.size()))
                     .arg(bytes)
                     .arg(kMaxBlobBytes);
        return std::nullopt;
    }
    QByteArray blob(qsizetype(bytes), Qt::Uninitialized);
    auto *out = reinterpret_cast<uchar *>(blob.data());
    for (Eigen::Index r = 0; r < frames.rows(); ++r)
        for (Eigen::Index c = 0; c < frames.cols(); ++c) {
            qToLittleEndian(frames(r, c), out);
            out += sizeof(double);
        }
    return blob;
}

std::optional<Eigen::MatrixXd> LibraryStore::decodeFrames(const QByteArray &blob, qint64 rows, qint64 cols,
                                                          QString *problem)
{
    if (rows < 0 || cols < 0 || rows > kMaxBlobBytes || cols > kMaxBlobBytes
        || rows * cols * qint64(sizeof(double)) != qint64(blob.size())) {
        *problem = QStringLiteral("its frames (%1 bytes) do not match its size of %2 × %3 values")
                       .arg(blob.size())
                       .arg(rows)
                       .arg(cols);
        return std::nullopt;
    }
    Eigen::MatrixXd frames(rows, cols);
    const auto *in = reinterpret_cast<const uchar *>(blob.constData());
    for (qint64 r = 0; r < rows; ++r)
        for (qint64 c = 0; c < cols; ++c) {
            frames(r, c) = qFromLittleEndian<double>(in);
            in += sizeof(double);
        }
    if (!frames.allFinite()) {
        *problem = QStringLiteral("its frames hold a NaN or an infinite value");
        return std::nullopt;
    }
    return frames;
}

namespace {

// FNV-1a, 64 bits: stable across machines, and a zeroed run or a flipped byte changes it.
constexpr quint64 kFnvOffset = 1469598103934665603ull;
constexpr quint64 kFnvPrime = 1099511628211ull;

quint64 fnv(quint64 hash, const uchar *bytes, std::size_t size)
{
    for (std::size_t i = 0; i < size; ++i) {
        hash ^= quint64(bytes[i]);
        hash *= kFnvPrime;
    }
    return hash;
}

} // namespace

quint64 LibraryStore::checksum(const QByteArray &blob)
{
    return fnv(kFnvOffset, reinterpret_cast<const uchar *>(blob.constData()), std::size_t(blob.size()));
}

quint64 LibraryStore::checksum(const Eigen::MatrixXd &frames)
{
    quint64 hash = kFnvOffset;
    uchar bytes[sizeof(double)];
    for (Eigen::Index r = 0; r < frames.rows(); ++r)
        for (Eigen::Index c = 0; c < frames.cols(); ++c) {
            qToLittleEndian(frames(r, c), bytes);
            hash = fnv(hash, bytes, sizeof bytes);
        }
    return hash;
}

} // namespace motiondex
