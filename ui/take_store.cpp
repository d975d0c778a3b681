#include "take_store.h"

#include <QAtomicInt>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QSqlError>
#include <QSqlQuery>
#include <QVariant>
#include <QtEndian>

#include <functional>

namespace motiondex {

namespace {

QAtomicInt connectionCounter;

QString explain(const QSqlError &error, const QString &path)
{
    const QString text = error.text();
    if (text.contains(QLatin1String("locked"), Qt::CaseInsensitive) || text.contains(QLatin1String("busy"), Qt::CaseInsensitive))
        return QStringLiteral("The library %1 is locked by another program. Close it there or choose another library.").arg(path);
    if (text.contains(QLatin1String("readonly"), Qt::CaseInsensitive) || text.contains(QLatin1String("read-only"), Qt::CaseInsensitive))
        return QStringLiteral("The library %1 is read-only. Choose a library you can write to.").arg(path);
    if (text.contains(QLatin1String("not a database"), Qt::CaseInsensitive) || text.contains(QLatin1String("malformed"), Qt::CaseInsensitive)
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

TakeStore::TakeStore()
    : m_connection(QStringLiteral("motiondex-store-%1").arg(connectionCounter.fetchAndAddRelaxed(1)))
{
}

TakeStore::~TakeStore()
{
    close();
}

bool TakeStore::isOpen() const
{
    return QSqlDatabase::contains(m_connection) && QSqlDatabase::database(m_connection, false).isOpen();
}

void TakeStore::close()
{
    if (QSqlDatabase::contains(m_connection)) {
        {
            QSqlDatabase db = QSqlDatabase::database(m_connection, false);
            db.close();
        }
        QSqlDatabase::removeDatabase(m_connection);
    }
    m_path.clear();
}

bool TakeStore::open(const QString &path, QString *error)
{
    close();
    const QFileInfo file(path);
    if (file.exists() && !file.isWritable()) {
        *error = QStringLiteral("The library %1 is read-only. Choose a library you can write to.").arg(path);
        return false;
    }
    {
        QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), m_connection);
        db.setDatabaseName(path);
        // Another process holding a write lock: wait briefly, then report it.
        db.setConnectOptions(QStringLiteral("QSQLITE_BUSY_TIMEOUT=1500"));
        if (!db.open()) {
            *error = explain(db.lastError(), path);
            close();
            return false;
        }
        QString failure;
        {
            QSqlQuery check(db);
            if (!check.exec(QStringLiteral("PRAGMA quick_check")) || !check.next())
                failure = explain(check.lastError(), path);
            else if (check.value(0).toString() != QLatin1String("ok"))
                failure = QStringLiteral("The library %1 is damaged (%2). Choose another library.").arg(path, check.value(0).toString());
            else
                check.exec(QStringLiteral("PRAGMA synchronous=FULL"));
        }
        if (!failure.isEmpty()) {
            *error = failure;
            db = QSqlDatabase();
            close();
            return false;
        }
    }
    m_path = path;
    if (!createSchema(error)) {
        close();
        return false;
    }
    return true;
}

bool TakeStore::createSchema(QString *error)
{
    QSqlDatabase db = QSqlDatabase::database(m_connection);
    // BEGIN IMMEDIATE takes the write lock now, so a locked or read-only file
    // is found at open time rather than at the first enroll.
    QSqlQuery q(db);
    if (!q.exec(QStringLiteral("BEGIN IMMEDIATE"))) {
        *error = explain(q.lastError(), m_path);
        return false;
    }
    const char *statements[] = {
        "CREATE TABLE IF NOT EXISTS meta(key TEXT PRIMARY KEY, value TEXT NOT NULL)",
        "CREATE TABLE IF NOT EXISTS takes(id INTEGER PRIMARY KEY AUTOINCREMENT, label TEXT NOT NULL, "
        "performer TEXT NOT NULL DEFAULT '', source TEXT NOT NULL DEFAULT '', created TEXT NOT NULL, "
        "frame_rate REAL NOT NULL, rows INTEGER NOT NULL, cols INTEGER NOT NULL, channels TEXT NOT NULL, "
        "frames BLOB NOT NULL)",
    };
    for (const char *sql : statements) {
        if (!q.exec(QString::fromLatin1(sql))) {
            *error = explain(q.lastError(), m_path);
            q.exec(QStringLiteral("ROLLBACK"));
            return false;
        }
    }
    q.exec(QStringLiteral("SELECT value FROM meta WHERE key='schema_version'"));
    if (q.next()) {
        const int version = q.value(0).toInt();
        if (version > schemaVersion) {
            *error = QStringLiteral("The library %1 was written by a newer MotionDex (schema %2). Choose another library.")
                         .arg(m_path).arg(version);
            q.exec(QStringLiteral("ROLLBACK"));
            return false;
        }
    } else {
        q.prepare(QStringLiteral("INSERT INTO meta(key, value) VALUES('schema_version', ?)"));
        q.addBindValue(QString::number(schemaVersion));
        q.exec();
    }
    if (!q.exec(QStringLiteral("COMMIT"))) {
        *error = explain(q.lastError(), m_path);
        q.exec(QStringLiteral("ROLLBACK"));
        return false;
    }
    return true;
}

std::vector<TakeInfo> TakeStore::list(QString *error) const
{
    std::vector<TakeInfo> result;
    QSqlQuery q(QSqlDatabase::database(m_connection));
    q.setForwardOnly(true);
    if (!q.exec(QStringLiteral("SELECT id, label, performer, source, created, frame_rate, rows, cols FROM takes ORDER BY id"))) {
        if (error)
            *error = explain(q.lastError(), m_path);
        return result;
    }
    while (q.next())
        result.push_back(infoFrom(q));
    return result;
}

std::optional<Take> TakeStore::take(qint64 id) const
{
    QSqlQuery q(QSqlDatabase::database(m_connection));
    q.prepare(QStringLiteral("SELECT label, performer, source, frame_rate, rows, cols, channels, frames FROM takes WHERE id=?"));
    q.addBindValue(id);
    if (!q.exec() || !q.next())
        return std::nullopt;
    Take t;
    t.label = q.value(0).toString().toStdString();
    t.performer = q.value(1).toString().toStdString();
    t.source = q.value(2).toString().toStdString();
    t.frameRate = q.value(3).toDouble();
    t.channelNames = channelsFromJson(q.value(6).toString());
    t.frames = decodeFrames(q.value(7).toByteArray(), q.value(4).toInt(), q.value(5).toInt());
    return t;
}

bool TakeStore::forEachRow(const std::function<void(qint64, Take &&)> &visit) const
{
    QSqlQuery q(QSqlDatabase::database(m_connection));
    q.setForwardOnly(true);
    if (!q.exec(QStringLiteral("SELECT id, label, frame_rate, rows, cols, frames FROM takes ORDER BY id")))
        return false;
    while (q.next()) {
        Take t;
        t.label = q.value(1).toString().toStdString();
        t.frameRate = q.value(2).toDouble();
        t.frames = decodeFrames(q.value(5).toByteArray(), q.value(3).toInt(), q.value(4).toInt());
        visit(q.value(0).toLongLong(), std::move(t));
    }
    return true;
}

std::optional<std::vector<TakeInfo>> TakeStore::add(const std::vector<Take> &takes, QString *error)
{
    QSqlDatabase db = QSqlDatabase::database(m_connection);
    if (!db.transaction()) {
        *error = explain(db.lastError(), m_path);
        return std::nullopt;
    }
    std::vector<TakeInfo> added;
    QSqlQuery q(db);
    q.prepare(QStringLiteral("INSERT INTO takes(label, performer, source, created, frame_rate, rows, cols, channels, frames) "
                             "VALUES(?, ?, ?, ?, ?, ?, ?, ?, ?)"));
    const QDateTime now = QDateTime::currentDateTime();
    for (const Take &t : takes) {
        TakeInfo info;
        info.label = QString::fromStdString(t.label);
        info.performer = QString::fromStdString(t.performer);
        info.source = QString::fromStdString(t.source);
        info.created = now;
        info.frameRate = t.frameRate;
        info.frames = int(t.frames.rows());
        info.attributes = int(t.frames.cols());
        q.addBindValue(info.label);
        q.addBindValue(info.performer);
        q.addBindValue(info.source);
        q.addBindValue(now.toString(Qt::ISODate));
        q.addBindValue(t.frameRate);
        q.addBindValue(info.frames);
        q.addBindValue(info.attributes);
        q.addBindValue(channelsToJson(t.channelNames));
        q.addBindValue(encodeFrames(t.frames));
        if (!q.exec()) {
            *error = explain(q.lastError(), m_path);
            db.rollback();
            return std::nullopt;
        }
        info.id = q.lastInsertId().toLongLong();
        added.push_back(info);
    }
    if (!db.commit()) {
        *error = explain(db.lastError(), m_path);
        db.rollback();
        return std::nullopt;
    }
    return added;
}

bool TakeStore::setLabel(qint64 id, const QString &label, QString *error)
{
    QSqlDatabase db = QSqlDatabase::database(m_connection);
    if (!db.transaction()) {
        *error = explain(db.lastError(), m_path);
        return false;
    }
    QSqlQuery q(db);
    q.prepare(QStringLiteral("UPDATE takes SET label=? WHERE id=?"));
    q.addBindValue(label);
    q.addBindValue(id);
    if (!q.exec() || !db.commit()) {
        *error = explain(q.lastError().isValid() ? q.lastError() : db.lastError(), m_path);
        db.rollback();
        return false;
    }
    return true;
}

bool TakeStore::remove(const QList<qint64> &ids, QString *error)
{
    QSqlDatabase db = QSqlDatabase::database(m_connection);
    if (!db.transaction()) {
        *error = explain(db.lastError(), m_path);
        return false;
    }
    QSqlQuery q(db);
    q.prepare(QStringLiteral("DELETE FROM takes WHERE id=?"));
    for (qint64 id : ids) {
        q.addBindValue(id);
        if (!q.exec()) {
            *error = explain(q.lastError(), m_path);
            db.rollback();
            return false;
        }
    }
    if (!db.commit()) {
        *error = explain(db.lastError(), m_path);
        db.rollback();
        return false;
    }
    return true;
}

QByteArray TakeStore::encodeFrames(const Eigen::MatrixXd &frames)
{
    QByteArray blob(int(frames.size() * sizeof(double)), Qt::Uninitialized);
    auto *out = reinterpret_cast<uchar *>(blob.data());
    for (Eigen::Index r = 0; r < frames.rows(); ++r)
        for (Eigen::Index c = 0; c < frames.cols(); ++c) {
            qToLittleEndian(frames(r, c), out);
            out += sizeof(double);
        }
    return blob;
}

Eigen::MatrixXd TakeStore::decodeFrames(const QByteArray &blob, int rows, int cols)
{
    if (rows < 0 || cols < 0 || qsizetype(rows) * cols * qsizetype(sizeof(double)) != blob.size())
        return {};
    Eigen::MatrixXd frames(rows, cols);
    const auto *in = reinterpret_cast<const uchar *>(blob.constData());
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            frames(r, c) = qFromLittleEndian<double>(in);
            in += sizeof(double);
        }
    return frames;
}

} // namespace motiondex
