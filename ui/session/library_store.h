// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include "library_types.h"

#include <QCoreApplication>
#include <QJsonObject>
#include <QSqlDatabase>
#include <QString>

#include <functional>
#include <optional>
#include <vector>

namespace motiondex {

// The persistent take library, through Qt SQL: one SQLite file, or a
// PostgreSQL database shared by several workstations (library_location.h).
// Frames are a blob of little-endian doubles, row by row, with rows, cols and
// a checksum beside them; the library's parameters, channel layout and last
// derivation are JSON values in its meta table. Both back-ends are created
// and upgraded by the same list of migrations.
//
// A QSqlDatabase connection belongs to the thread that opened it, so a store
// is created, used and destroyed in one thread (the library worker's).
//
// Opening never writes until the library is known to be new and empty, or a
// MotionDex library of a schema this version knows; a newer one is refused
// untouched. Every write is one transaction; a write that finds the file
// locked by another program, or collides with another client of the server,
// is retried for a few seconds before it fails. A server library whose
// connection is lost is connected again (for up to 30 s) and the failed
// transaction, which the server rolled back, runs again.
class LibraryStore
{
    Q_DECLARE_TR_FUNCTIONS(motiondex::LibraryStore) // its messages are the window's too

public:
    static constexpr int schemaVersion = 2;

    LibraryStore();
    ~LibraryStore();
    LibraryStore(const LibraryStore &) = delete;
    LibraryStore &operator=(const LibraryStore &) = delete;

    // Creates the file (or the schema in an empty database) when there is none.
    // On failure returns false and sets `error` to a message a user can act
    // on (not a library, newer, damaged, locked, unreachable, refused).
    bool open(const QString &location, QString *error);
    void close();
    bool isOpen() const;
    // A file this user may not write, or a database this role may only read,
    // is opened read-only: it can be searched, not edited.
    bool isReadOnly() const { return m_readOnly; }
    // Why (a sentence for the user); empty when the library can be changed.
    QString readOnlyReason() const { return m_readOnlyReason; }
    bool isServer() const { return m_server; }
    QString path() const { return m_path; }

    // A server library: `onChange` runs (in this thread, from its event loop)
    // whenever another client commits a change. False for a file, or with
    // `error` when the server refuses to listen.
    bool watchChanges(std::function<void()> onChange, QString *error);
    // A server library: whether the connection still answers; when it does not, it is made
    // again (for up to 30 s, subscriptions included). True when it was lost and is back now,
    // so that whatever was announced meanwhile can be caught up on.
    bool restoreConnection();
    // Told once each time a lost connection is made again.
    void setReconnectObserver(std::function<void(const QString &)> observer) { m_onReconnect = std::move(observer); }

    std::vector<TakeInfo> list(QString *error = nullptr) const;
    // One take, verified against its checksum; nothing (and `error`) when it is gone or damaged.
    std::optional<Take> take(qint64 id, QString *error = nullptr) const;
    // Every take, for deriving the index. `problem` is non-empty for a row that
    // cannot be used (its frames do not match its size or checksum, or hold a
    // NaN); the take is then empty. Returns false (and `error`) when the table
    // cannot be read at all.
    using Visitor = std::function<void(qint64 id, Take &&take, quint64 checksum, const QString &problem)>;
    bool forEach(const Visitor &visit, QString *error) const;

    // One transaction for the whole batch; returns the new rows, or nothing on failure.
    // `layout`, when given, is stored as the library's channel layout in the same transaction.
    std::optional<std::vector<TakeInfo>> add(const std::vector<Take> &takes, QString *error,
                                             const LibraryLayout *layout = nullptr);
    // Puts removed takes back under their old ids (undo).
    std::optional<std::vector<TakeInfo>> restore(const StoredTakes &takes, QString *error);
    // Removes the takes and returns them as they were (for undo).
    std::optional<StoredTakes> remove(const QList<qint64> &ids, QString *error);
    bool setLabels(const QList<qint64> &ids, const QStringList &labels, QString *error);

    std::optional<QJsonObject> meta(const QString &key, QString *error = nullptr) const;
    // Every setting whose key starts with `prefix`, in key order (the records of
    // session_records.h); nothing, with why, when a value is unreadable.
    std::optional<std::vector<std::pair<QString, QJsonObject>>> metaWithPrefix(const QString &prefix,
                                                                               QString *error = nullptr) const;
    // Only their keys, in key order: nothing of the values is read.
    std::optional<QStringList> metaKeysWithPrefix(const QString &prefix, QString *error = nullptr) const;
    // Writes `value` under `key` and removes the settings `replacing` in the same transaction.
    bool setMeta(const QString &key, const QJsonObject &value, QString *error, const QStringList &replacing = {});
    // Writes every (key, value) of `records` in one transaction.
    bool setMeta(const std::vector<std::pair<QString, QJsonObject>> &records, QString *error);
    bool removeMeta(const QString &key, QString *error);

    // SQLite's integrity check and every row's size and checksum: one line per problem.
    QStringList checkIntegrity() const;

    // Frames to and from the blob. encode refuses what cannot be one (more than
    // 2³¹ − 1 bytes); decode checks the size.
    static std::optional<QByteArray> encodeFrames(const Eigen::MatrixXd &frames, QString *error);
    static std::optional<Eigen::MatrixXd> decodeFrames(const QByteArray &blob, qint64 rows, qint64 cols,
                                                       QString *problem);
    static quint64 checksum(const QByteArray &blob);
    // checksum(encodeFrames(frames)) without building the blob.
    static quint64 checksum(const Eigen::MatrixXd &frames);

private:
    using Body = std::function<bool(QSqlDatabase &, QString *)>;
    // Whether a transaction whose COMMIT went unanswered did land (see transact).
    using Landed = std::function<bool(QSqlDatabase &)>;

    bool openFile(QString *error);
    bool openServer(QString *error);
    bool connectServer(QString *error) const;
    bool readPrivileges(QSqlDatabase &db, int version, QString *error);
    bool inspect(QSqlDatabase &db, int *version, QString *error);
    bool readVersion(QSqlDatabase &db, int *version, QString *error) const;
    bool upgrade(int version, QString *error);
    bool migrate(QString *error);
    bool upsertMeta(QSqlDatabase &db, const QString &key, const QString &value, QString *error) const;
    std::optional<std::vector<std::pair<QString, QString>>> metaRowsWithPrefix(const QString &prefix, bool withValues,
                                                                               QString *error) const;
    bool connectionLost(QSqlDatabase &db) const;
    bool reconnect(QString *error) const;
    // Runs `body`, once more after making a lost server connection again.
    bool read(const Body &body, QString *error) const;
    // Runs `body` in a transaction, retrying while the file is locked or the
    // server reports a collision with another client.
    bool transact(const Body &body, QString *error, const Landed &landed = {}) const;
    bool allStored(QSqlDatabase &db, const std::vector<TakeInfo> &takes) const;
    bool requireWritable(QString *error) const;
    std::optional<std::vector<TakeInfo>> insert(QSqlDatabase &db, const std::vector<Take> &takes,
                                                const std::vector<qint64> &ids, const std::vector<QDateTime> &created,
                                                QString *error) const;

    QString m_connection;
    QString m_clientId; // the payload of this client's change notifications
    QString m_path;
    bool m_readOnly = false;
    QString m_readOnlyReason;
    bool m_server = false;
    bool m_watching = false;
    std::function<void(const QString &)> m_onReconnect;
};

} // namespace motiondex
