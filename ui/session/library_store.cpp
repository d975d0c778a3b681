// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "library_store.h"

#include "library_location.h"

#include <QAtomicInt>
#include <QDeadlineTimer>
#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QSqlDriver>
#include <QSqlError>
#include <QSqlQuery>
#include <QtEndian>
#include <QThread>
#include <QUuid>
#include <QVariant>

#include <chrono>

namespace motiondex {

namespace {

QAtomicInt connectionCounter;

// SQLite refuses blobs above its length limit (10⁹ bytes by default).
constexpr qint64 kMaxBlobBytes = 1'000'000'000;

// Another writer is in the way: SQLite's lock, or PostgreSQL's serialisation
// failure (40001) or deadlock (40P01) between two clients. Worth a retry.
bool isLockError(const QSqlError &error)
{
    const QString text = error.text();
    const QString state = error.nativeErrorCode();
    return state == QLatin1String("40001") || state == QLatin1String("40P01")
           || text.contains(QLatin1String("locked"), Qt::CaseInsensitive)
           || text.contains(QLatin1String("busy"), Qt::CaseInsensitive);
}

// The PostgreSQL server's own words for what went wrong, when it is one of the
// cases a user can act on; empty otherwise.
QString explainServer(const QSqlError &error, const QString &location)
{
    const QString text = error.text();
    const QString state = error.nativeErrorCode();
    if (state == QLatin1String("42501") || text.contains(QLatin1String("permission denied"), Qt::CaseInsensitive))
        return LibraryStore::tr(
                   "The server refused the change to %1: your role may not make it (%2). Nothing was "
                   "changed.")
            .arg(location, text.trimmed());
    if (text.contains(QLatin1String("does not exist"), Qt::CaseInsensitive) && text.contains(QLatin1String("database")))
        return LibraryStore::tr(
                   "The database of %1 does not exist on the server. Ask its administrator to create it "
                   "(createdb), then open it again.")
            .arg(location);
    if (text.contains(QLatin1String("password authentication failed"), Qt::CaseInsensitive)
        || text.contains(QLatin1String("no password supplied"), Qt::CaseInsensitive))
        return LibraryStore::tr(
                   "The server of %1 refused the login: give the password to PostgreSQL in ~/.pgpass or "
                   "PGPASSWORD (MotionDex does not keep passwords). The server said: %2")
            .arg(location, text.trimmed());
    if (text.contains(QLatin1String("Connection refused"), Qt::CaseInsensitive)
        || text.contains(QLatin1String("could not connect"), Qt::CaseInsensitive)
        || text.contains(QLatin1String("timeout expired"), Qt::CaseInsensitive)
        || text.contains(QLatin1String("could not translate host name"), Qt::CaseInsensitive))
        return LibraryStore::tr("The server of %1 cannot be reached: %2").arg(location, text.trimmed());
    if (text.contains(QLatin1String("read-only transaction"), Qt::CaseInsensitive))
        return LibraryStore::tr("The server of %1 accepts only reads; nothing was changed.").arg(location);
    return {};
}

QString explain(const QSqlError &error, const QString &path)
{
    const QString text = error.text();
    if (isServerLocation(path)) {
        const QString server = explainServer(error, path);
        if (!server.isEmpty())
            return server;
    }
    if (isLockError(error))
        return LibraryStore::tr(
                   "The library %1 is locked by another program. Close it there or choose another library.")
            .arg(path);
    if (text.contains(QLatin1String("readonly"), Qt::CaseInsensitive)
        || text.contains(QLatin1String("read-only"), Qt::CaseInsensitive))
        return LibraryStore::tr("The library %1 is read-only. Choose a library you can write to.").arg(path);
    if (text.contains(QLatin1String("not a database"), Qt::CaseInsensitive))
        return LibraryStore::tr(
                   "%1 is not a MotionDex library, or it is damaged (it is not an SQLite file). It was left "
                   "unchanged; choose another library.")
            .arg(path);
    if (text.contains(QLatin1String("malformed"), Qt::CaseInsensitive)
        || text.contains(QLatin1String("corrupt"), Qt::CaseInsensitive))
        return LibraryStore::tr("The library %1 is damaged (%2). Choose another library.").arg(path, text);
    return LibraryStore::tr("The library %1 cannot be used: %2").arg(path, text);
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

// One schema, built up by versions, for both back-ends: a new library runs
// every step, an older one the steps it lacks. The statements name their
// types through placeholders, because the two dialects spell them differently
// (SQLite's REAL and INTEGER are 8 bytes; PostgreSQL's are 4):
//   {id}    the take id, assigned in increasing order and never reused
//   {int64} a 64-bit integer       {double} a double       {blob} bytes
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
          "CREATE TABLE takes(id {id}, label TEXT NOT NULL, "
          "performer TEXT NOT NULL DEFAULT '', source TEXT NOT NULL DEFAULT '', created TEXT NOT NULL, "
          "frame_rate {double} NOT NULL, rows {int64} NOT NULL, cols {int64} NOT NULL, channels TEXT NOT NULL, "
          "frames {blob} NOT NULL)"}},
        // Version 2: a checksum of every frame blob, verified on read; filled in for older rows by migrate().
        {2, {"ALTER TABLE takes ADD COLUMN checksum {int64}"}},
    };
    return list;
}

QString inDialect(const char *statement, bool server)
{
    QString sql = QString::fromLatin1(statement);
    sql.replace(QLatin1String("{id}"), server ? QLatin1String("BIGINT GENERATED BY DEFAULT AS IDENTITY PRIMARY KEY")
                                              : QLatin1String("INTEGER PRIMARY KEY AUTOINCREMENT"));
    sql.replace(QLatin1String("{int64}"), server ? QLatin1String("BIGINT") : QLatin1String("INTEGER"));
    sql.replace(QLatin1String("{double}"), server ? QLatin1String("DOUBLE PRECISION") : QLatin1String("REAL"));
    sql.replace(QLatin1String("{blob}"), server ? QLatin1String("BYTEA") : QLatin1String("BLOB"));
    return sql;
}

// Both SQLite (3.24 and later) and PostgreSQL spell an upsert this way.
const QString kUpsertMeta = QStringLiteral(
    "INSERT INTO meta(key, value) VALUES(?, ?) ON CONFLICT(key) DO UPDATE SET value=excluded.value");

// The channel every write of a server library announces itself on (LISTEN/NOTIFY).
const QString kChangeChannel = QStringLiteral("motiondex_library_changed");
// pg_advisory_xact_lock's key for creating or upgrading the schema ("MotionDx" in ASCII).
constexpr qint64 kMigrationLock = 0x4d6f74696f6e4478;

// After the last next(): whether the rows ended or the connection did (a
// server's rows arrive one by one and can stop half-way).
bool rowsComplete(const QSqlQuery &q, const QString &path, QString *failure)
{
    if (!q.lastError().isValid())
        return true;
    *failure = explain(q.lastError(), path);
    return false;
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
    , m_clientId(QUuid::createUuid().toString(QUuid::WithoutBraces))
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
    m_readOnlyReason.clear();
    m_server = false;
    m_watching = false;
}

bool LibraryStore::open(const QString &location, QString *error)
{
    close();
    m_server = isServerLocation(location);
    m_path = location;
    const bool opened = m_server ? openServer(error) : openFile(error);
    if (!opened) {
        close();
        return false;
    }
    return true;
}

bool LibraryStore::openFile(QString *error)
{
    const QFileInfo file(m_path);
    if (file.exists() && !file.isFile()) {
        *error = LibraryStore::tr("%1 is not a file. Choose a library file.").arg(m_path);
        return false;
    }
    m_readOnly = file.exists() && !file.isWritable();
    if (m_readOnly)
        m_readOnlyReason =
            LibraryStore::tr("The library %1 is read-only: it can be searched but not changed.").arg(m_path);
    int version = 0;
    {
        QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), m_connection);
        db.setDatabaseName(m_path);
        // Another process holding a write lock: wait briefly, then report it.
        db.setConnectOptions(m_readOnly ? QStringLiteral("QSQLITE_BUSY_TIMEOUT=1500;QSQLITE_OPEN_READONLY")
                                        : QStringLiteral("QSQLITE_BUSY_TIMEOUT=1500"));
        if (!db.open()) {
            *error = explain(db.lastError(), m_path);
            return false;
        }
        if (!inspect(db, &version, error))
            return false;
        QSqlQuery(db).exec(QStringLiteral("PRAGMA synchronous=FULL"));
    }
    if (version < schemaVersion)
        return upgrade(version, error);
    // Take the write lock once (and write nothing), so that a library locked
    // by another program is found now rather than at the first enroll.
    return m_readOnly || transact([](QSqlDatabase &, QString *) { return true; }, error);
}

bool LibraryStore::connectServer(QString *error) const
{
    const auto server = parseServerLocation(m_path, error);
    if (!server)
        return false;
    if (!QSqlDatabase::isDriverAvailable(QStringLiteral("QPSQL"))) {
        *error = LibraryStore::tr(
                     "Opening the server library %1 needs the PostgreSQL driver of Qt SQL (the Debian "
                     "package libqt6sql6-psql), which is not installed.")
                     .arg(m_path);
        return false;
    }
    QSqlDatabase db = QSqlDatabase::contains(m_connection)
                          ? QSqlDatabase::database(m_connection, false)
                          : QSqlDatabase::addDatabase(QStringLiteral("QPSQL"), m_connection);
    db.close();
    db.setHostName(server->host);
    db.setPort(server->port);
    db.setDatabaseName(server->database);
    db.setUserName(server->user);
    db.setConnectOptions(server->options);
    if (!db.open()) {
        *error = explain(db.lastError(), m_path);
        return false;
    }
    if (m_watching && !db.driver()->subscribeToNotification(kChangeChannel)) {
        *error = explain(db.driver()->lastError(), m_path);
        return false;
    }
    return true;
}

bool LibraryStore::openServer(QString *error)
{
    if (!connectServer(error))
        return false;
    QSqlDatabase db = QSqlDatabase::database(m_connection, false);
    int version = 0;
    if (!inspect(db, &version, error) || !readPrivileges(db, version, error))
        return false;
    return version >= schemaVersion || upgrade(version, error);
}

bool LibraryStore::readPrivileges(QSqlDatabase &db, int version, QString *error)
{
    // What the server lets this role do decides what the application offers:
    // a role that may only read opens the library for searching and practice.
    QSqlQuery q(db);
    const QString sql =
        version == 0 ? QStringLiteral(
            "SELECT has_schema_privilege(current_schema(), 'CREATE'), current_user, "
            "current_setting('transaction_read_only')")
                     // (A list of privileges would ask whether the role has any of them: each is asked alone.)
                     : QStringLiteral(
                         "SELECT has_table_privilege('takes', 'INSERT') AND has_table_privilege('takes', 'UPDATE') "
                         "AND has_table_privilege('takes', 'DELETE') AND has_table_privilege('meta', 'INSERT') "
                         "AND has_table_privilege('meta', 'UPDATE') AND has_table_privilege('meta', 'DELETE'), "
                         "current_user, current_setting('transaction_read_only')");
    if (!q.exec(sql) || !q.next()) {
        *error = explain(q.lastError(), m_path);
        return false;
    }
    if (q.value(2).toString() == QLatin1String("on")) {
        m_readOnly = true;
        m_readOnlyReason = LibraryStore::tr(
                               "The server of %1 accepts only reads (a standby or a read-only "
                               "database): the library can be searched and practised, not changed.")
                               .arg(m_path);
    } else if (!q.value(0).toBool()) {
        m_readOnly = true;
        m_readOnlyReason = LibraryStore::tr(
                               "The role %1 may not change the library %2 (it lacks the right to insert, "
                               "update or delete): it can be searched and practised, not changed. Ask the "
                               "server's administrator for write access.")
                               .arg(q.value(1).toString(), m_path);
    }
    return true;
}

bool LibraryStore::upgrade(int version, QString *error)
{
    if (m_readOnly) {
        *error = version == 0 ? LibraryStore::tr("The library %1 is empty and read-only.").arg(m_path)
                              : LibraryStore::tr("The library %1 needs upgrading but is read-only.").arg(m_path);
        return false;
    }
    return migrate(error);
}

bool LibraryStore::inspect(QSqlDatabase &db, int *version, QString *error)
{
    if (!m_server) {
        QSqlQuery q(db);
        if (!q.exec(QStringLiteral("PRAGMA quick_check")) || !q.next()) {
            *error = explain(q.lastError(), m_path);
            return false;
        }
        if (q.value(0).toString() != QLatin1String("ok")) {
            *error = LibraryStore::tr("The library %1 is damaged (%2). Choose another library.")
                         .arg(m_path, q.value(0).toString());
            return false;
        }
    }
    return readVersion(db, version, error);
}

bool LibraryStore::readVersion(QSqlDatabase &db, int *version, QString *error) const
{
    QSqlQuery q(db);
    QStringList tables;
    const QString listTables = m_server
                                   ? QStringLiteral(
                                       "SELECT table_name FROM information_schema.tables WHERE table_schema = "
                                       "current_schema() AND table_type = 'BASE TABLE' ORDER BY table_name")
                                   : QStringLiteral(
                                       "SELECT name FROM sqlite_master WHERE type='table' AND name NOT LIKE 'sqlite_%' "
                                       "ORDER BY name");
    if (!q.exec(listTables)) {
        *error = explain(q.lastError(), m_path);
        return false;
    }
    while (q.next())
        tables << q.value(0).toString();
    if (tables.isEmpty()) {
        *version = 0; // a new, empty file or database
        return true;
    }
    if (!tables.contains(QLatin1String("meta")) || !tables.contains(QLatin1String("takes"))) {
        *error = LibraryStore::tr(
                     "%1 is not a MotionDex library (it holds the tables %2). It was left unchanged; choose another "
                     "library.")
                     .arg(m_path, tables.join(QStringLiteral(", ")));
        return false;
    }
    if (!q.exec(QStringLiteral("SELECT value FROM meta WHERE key='schema_version'")) || !q.next()) {
        *error = LibraryStore::tr("%1 is not a MotionDex library (it has no schema version). It was left unchanged.")
                     .arg(m_path);
        return false;
    }
    bool ok = false;
    *version = q.value(0).toString().trimmed().toInt(&ok);
    if (!ok || *version < 1) {
        *error = LibraryStore::tr(
                     "The library %1 is damaged: its schema version \"%2\" is not a number. It was left unchanged.")
                     .arg(m_path, q.value(0).toString());
        return false;
    }
    if (*version > schemaVersion) {
        *error = LibraryStore::tr(
                     "The library %1 was written by a newer MotionDex (schema %2; this version reads up to %3). "
                     "It was left unchanged.")
                     .arg(m_path)
                     .arg(*version)
                     .arg(schemaVersion);
        return false;
    }
    return true;
}

bool LibraryStore::migrate(QString *error)
{
    return transact(
        [&](QSqlDatabase &db, QString *failure) {
            QSqlQuery q(db);
            // Two workstations opening a new server library at once: one creates
            // the schema, the other waits here and then finds it made.
            if (m_server && !q.exec(QStringLiteral("SELECT pg_advisory_xact_lock(%1)").arg(kMigrationLock))) {
                *failure = explain(q.lastError(), m_path);
                return false;
            }
            int from = 0;
            if (!readVersion(db, &from, failure))
                return false;
            if (from >= schemaVersion)
                return true;
            for (const Migration &m : migrations()) {
                if (m.version <= from)
                    continue;
                for (const char *sql : m.statements) {
                    if (!q.exec(inDialect(sql, m_server))) {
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
            return upsertMeta(db, QStringLiteral("schema_version"), QString::number(schemaVersion), failure);
        },
        error);
}

bool LibraryStore::upsertMeta(QSqlDatabase &db, const QString &key, const QString &value, QString *error) const
{
    QSqlQuery q(db);
    q.prepare(kUpsertMeta);
    q.addBindValue(key);
    q.addBindValue(value);
    if (q.exec())
        return true;
    *error = explain(q.lastError(), m_path);
    return false;
}

bool LibraryStore::connectionLost(QSqlDatabase &db) const
{
    if (!m_server)
        return false;
    QSqlQuery probe(db);
    return !probe.exec(QStringLiteral("SELECT 1"));
}

bool LibraryStore::reconnect(QString *error) const
{
    // A server restart takes a few seconds; a network that stays down is
    // reported after half a minute. Whatever the failed transaction held was
    // rolled back by the server, so the caller may run it again.
    QDeadlineTimer deadline(std::chrono::seconds(30));
    QString failure;
    while (!connectServer(&failure)) {
        if (deadline.hasExpired()) {
            *error = LibraryStore::tr("The connection to the server of %1 was lost and could not be made again: %2")
                         .arg(m_path, failure);
            return false;
        }
        QThread::msleep(500);
    }
    if (m_onReconnect)
        m_onReconnect(LibraryStore::tr("The connection to the server of %1 was lost and is back.").arg(m_path));
    return true;
}

bool LibraryStore::restoreConnection()
{
    QSqlDatabase db = QSqlDatabase::database(m_connection, false);
    if (!connectionLost(db))
        return false;
    QString error;
    if (reconnect(&error))
        return true;
    if (m_onReconnect)
        m_onReconnect(error);
    return false;
}

bool LibraryStore::read(const Body &body, QString *error) const
{
    QSqlDatabase db = QSqlDatabase::database(m_connection, false);
    QString failure;
    if (body(db, &failure))
        return true;
    if (connectionLost(db) && reconnect(&failure)) {
        failure.clear();
        if (body(db, &failure))
            return true;
    }
    if (error)
        *error = failure;
    return false;
}

bool LibraryStore::transact(const Body &body, QString *error, const Landed &landed) const
{
    QSqlDatabase db = QSqlDatabase::database(m_connection, false);
    // A file: each attempt already waits up to the busy timeout (1.5 s) inside
    // SQLite; three attempts give another program about five seconds to let go.
    // A server: a serialisation failure or deadlock with another client is
    // retried the same way, and a lost connection is made again first.
    constexpr int attempts = 3;
    for (int attempt = 1;; ++attempt) {
        QSqlQuery q(db);
        bool retry = false;
        bool committing = false;
        if (!q.exec(m_server ? QStringLiteral("BEGIN") : QStringLiteral("BEGIN IMMEDIATE"))) {
            retry = isLockError(q.lastError());
            *error = explain(q.lastError(), m_path);
        } else {
            QString failure;
            // Every other client of a server library hears of the change when it commits.
            const bool prepared =
                body(db, &failure)
                && (!m_server
                    || q.exec(QStringLiteral("SELECT pg_notify('%1', '%2')").arg(kChangeChannel, m_clientId)));
            committing = prepared;
            if (prepared && q.exec(QStringLiteral("COMMIT")))
                return true;
            retry = failure.isEmpty() && isLockError(q.lastError());
            *error = failure.isEmpty() ? explain(q.lastError(), m_path) : failure;
            QSqlQuery(db).exec(QStringLiteral("ROLLBACK"));
        }
        if (connectionLost(db)) {
            if (!reconnect(error))
                return false;
            // A connection lost during COMMIT leaves its outcome unknown: the
            // server may have committed before the answer was lost. A write
            // that must not happen twice (an insert) looks before it runs again.
            if (committing && landed && landed(db))
                return true;
            retry = true;
        }
        if (!retry || attempt == attempts)
            return false;
        QThread::msleep(200);
    }
}

bool LibraryStore::allStored(QSqlDatabase &db, const std::vector<TakeInfo> &takes) const
{
    if (takes.empty())
        return true;
    // Ids are the server's and never reused: the batch is there when its first and last rows are.
    QSqlQuery q(db);
    q.prepare(QStringLiteral("SELECT count(*) FROM takes WHERE id IN (?, ?)"));
    q.addBindValue(takes.front().id);
    q.addBindValue(takes.back().id);
    return q.exec() && q.next() && q.value(0).toLongLong() == (takes.size() == 1 ? 1 : 2);
}

bool LibraryStore::watchChanges(std::function<void()> onChange, QString *error)
{
    if (!m_server)
        return false;
    QSqlDatabase db = QSqlDatabase::database(m_connection, false);
    QSqlDriver *driver = db.driver();
    if (!driver->subscribeToNotification(kChangeChannel)) {
        *error = explain(driver->lastError(), m_path);
        return false;
    }
    m_watching = true;
    // The driver lives as long as the connection; its own writes come back as
    // SelfSource and are not news.
    QObject::connect(
        driver, &QSqlDriver::notification, driver,
        [onChange = std::move(onChange)](const QString &, QSqlDriver::NotificationSource source, const QVariant &) {
            if (source != QSqlDriver::SelfSource)
                onChange();
        });
    return true;
}

bool LibraryStore::requireWritable(QString *error) const
{
    if (!m_readOnly)
        return true;
    *error = m_readOnlyReason;
    return false;
}

std::vector<TakeInfo> LibraryStore::list(QString *error) const
{
    std::vector<TakeInfo> result;
    read(
        [&](QSqlDatabase &db, QString *failure) {
            result.clear();
            QSqlQuery q(db);
            q.setForwardOnly(true);
            if (!q.exec(QStringLiteral(
                    "SELECT id, label, performer, source, created, frame_rate, rows, cols FROM takes ORDER BY id"))) {
                *failure = explain(q.lastError(), m_path);
                return false;
            }
            while (q.next())
                result.push_back(infoFrom(q));
            return rowsComplete(q, m_path, failure);
        },
        error);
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
    std::optional<Take> result;
    QString answer; // gone or damaged: an answer, not a failure to ask
    QString failure;
    const bool asked = read(
        [&](QSqlDatabase &db, QString *readFailure) {
            QSqlQuery q(db);
            q.prepare(QStringLiteral("SELECT %1 FROM takes WHERE id=?").arg(kTakeColumns));
            q.addBindValue(id);
            if (!q.exec()) {
                *readFailure = explain(q.lastError(), m_path);
                return false;
            }
            if (!q.next()) {
                answer = LibraryStore::tr("Take %1 is no longer in the library.").arg(id);
                return rowsComplete(q, m_path, readFailure);
            }
            QString problem;
            Take t = takeFrom(q, &problem, nullptr);
            if (!problem.isEmpty())
                answer = LibraryStore::tr("Take %1 cannot be read: %2.").arg(id).arg(problem);
            else
                result = std::move(t);
            return true;
        },
        &failure);
    if (!result && error)
        *error = asked ? answer : failure;
    return result;
}

bool LibraryStore::forEach(const Visitor &visit, QString *error) const
{
    // Only the query is asked again after a lost connection: rows already
    // visited cannot be taken back, so a connection lost among them is an error.
    QSqlQuery q;
    const bool started = read(
        [&](QSqlDatabase &db, QString *failure) {
            q = QSqlQuery(db);
            q.setForwardOnly(true);
            if (q.exec(QStringLiteral("SELECT %1 FROM takes ORDER BY id").arg(kTakeColumns)))
                return true;
            *failure = explain(q.lastError(), m_path);
            return false;
        },
        error);
    if (!started)
        return false;
    while (q.next()) {
        QString problem;
        quint64 sum = 0;
        Take t = takeFrom(q, &problem, &sum);
        visit(q.value(0).toLongLong(), std::move(t), sum, problem);
    }
    return rowsComplete(q, m_path, error);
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
                             "frames, checksum) VALUES(?, ?, ?, ?, ?, ?, ?, ?, ?, ?) RETURNING id")
            : QStringLiteral("INSERT INTO takes(label, performer, source, created, frame_rate, rows, cols, channels, "
                             "frames, checksum, id) VALUES(?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?) RETURNING id"));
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
        // RETURNING (SQLite 3.35 and later, PostgreSQL): the id either back-end assigned.
        if (!q.exec() || !q.next()) {
            *error = explain(q.lastError(), m_path);
            return std::nullopt;
        }
        info.id = q.value(0).toLongLong();
        q.finish();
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
            if (!layout)
                return true;
            return upsertMeta(db, QStringLiteral("channel_layout"),
                              QString::fromUtf8(QJsonDocument(QJsonObject{{QStringLiteral("names"),
                                                                           QJsonArray::fromStringList(layout->names)}})
                                                    .toJson(QJsonDocument::Compact)),
                              failure);
        },
        error, [&](QSqlDatabase &db) { return added && allStored(db, *added); });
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
        error, [&](QSqlDatabase &db) { return added && allStored(db, *added); });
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
    std::optional<QString> text;
    const bool asked = read(
        [&](QSqlDatabase &db, QString *failure) {
            QSqlQuery q(db);
            q.prepare(QStringLiteral("SELECT value FROM meta WHERE key=?"));
            q.addBindValue(key);
            if (!q.exec()) {
                *failure = explain(q.lastError(), m_path);
                return false;
            }
            if (q.next())
                text = q.value(0).toString();
            return true;
        },
        error);
    if (!asked || !text)
        return std::nullopt;
    QJsonParseError parse;
    const QJsonDocument doc = QJsonDocument::fromJson(text->toUtf8(), &parse);
    if (!doc.isObject()) {
        if (error)
            *error = LibraryStore::tr("The library's \"%1\" setting is unreadable (%2).").arg(key, parse.errorString());
        return std::nullopt;
    }
    return doc.object();
}

// The meta rows whose key starts with `prefix`, in key order; their values
// only when `withValues` (a listing of keys reads no records).
std::optional<std::vector<std::pair<QString, QString>>>
LibraryStore::metaRowsWithPrefix(const QString &prefix, bool withValues, QString *error) const
{
    std::vector<std::pair<QString, QString>> rows;
    const bool asked = read(
        [&](QSqlDatabase &db, QString *failure) {
            rows.clear();
            QSqlQuery q(db);
            // substr rather than LIKE: a label may hold % or _.
            q.prepare(withValues
                          ? QStringLiteral("SELECT key, value FROM meta WHERE substr(key, 1, ?) = ? ORDER BY key")
                          : QStringLiteral("SELECT key FROM meta WHERE substr(key, 1, ?) = ? ORDER BY key"));
            q.addBindValue(int(prefix.size()));
            q.addBindValue(prefix);
            if (!q.exec()) {
                *failure = explain(q.lastError(), m_path);
                return false;
            }
            while (q.next())
                rows.emplace_back(q.value(0).toString(), withValues ? q.value(1).toString() : QString());
            return true;
        },
        error);
    if (!asked)
        return std::nullopt;
    return rows;
}

std::optional<std::vector<std::pair<QString, QJsonObject>>> LibraryStore::metaWithPrefix(const QString &prefix,
                                                                                         QString *error) const
{
    const auto rows = metaRowsWithPrefix(prefix, true, error);
    if (!rows)
        return std::nullopt;
    std::vector<std::pair<QString, QJsonObject>> values;
    for (const auto &[key, text] : *rows) {
        QJsonParseError parse;
        const QJsonDocument doc = QJsonDocument::fromJson(text.toUtf8(), &parse);
        if (!doc.isObject()) {
            if (error)
                *error = QStringLiteral("%1: the library's \"%2\" record is unreadable (%3).")
                             .arg(m_path, key, parse.errorString());
            return std::nullopt;
        }
        values.emplace_back(key, doc.object());
    }
    return values;
}

std::optional<QStringList> LibraryStore::metaKeysWithPrefix(const QString &prefix, QString *error) const
{
    const auto rows = metaRowsWithPrefix(prefix, false, error);
    if (!rows)
        return std::nullopt;
    QStringList keys;
    for (const auto &row : *rows)
        keys << row.first;
    return keys;
}

bool LibraryStore::setMeta(const std::vector<std::pair<QString, QJsonObject>> &records, QString *error)
{
    if (!requireWritable(error))
        return false;
    return transact(
        [&](QSqlDatabase &db, QString *failure) {
            for (const auto &[key, value] : records)
                if (!upsertMeta(db, key, QString::fromUtf8(QJsonDocument(value).toJson(QJsonDocument::Compact)),
                                failure))
                    return false;
            return true;
        },
        error);
}

bool LibraryStore::setMeta(const QString &key, const QJsonObject &value, QString *error, const QStringList &replacing)
{
    if (!requireWritable(error))
        return false;
    return transact(
        [&](QSqlDatabase &db, QString *failure) {
            for (const QString &old : replacing) {
                QSqlQuery q(db);
                q.prepare(QStringLiteral("DELETE FROM meta WHERE key=?"));
                q.addBindValue(old);
                if (!q.exec()) {
                    *failure = explain(q.lastError(), m_path);
                    return false;
                }
            }
            return upsertMeta(db, key, QString::fromUtf8(QJsonDocument(value).toJson(QJsonDocument::Compact)), failure);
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
    // A file: SQLite's own check of its pages and indexes. A server checks its
    // own storage (and has no such statement); both have every row checked below.
    if (!m_server) {
        QSqlQuery q(QSqlDatabase::database(m_connection));
        if (!q.exec(QStringLiteral("PRAGMA integrity_check"))) {
            problems << explain(q.lastError(), m_path);
            return problems;
        }
        while (q.next())
            if (q.value(0).toString() != QLatin1String("ok"))
                problems << LibraryStore::tr("SQLite: %1").arg(q.value(0).toString());
    }
    QString error;
    const bool readAll = forEach(
        [&](qint64 id, Take &&, quint64, const QString &problem) {
            if (!problem.isEmpty())
                problems << QStringLiteral("take %1: %2").arg(id).arg(problem);
        },
        &error);
    if (!readAll)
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
