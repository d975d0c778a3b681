// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include "library_types.h"

#include <QJsonObject>
#include <QSqlDatabase>
#include <QString>

#include <functional>
#include <optional>
#include <vector>

namespace motiondex {

// The persistent take library: one SQLite file through Qt SQL. Frames are a
// BLOB of little-endian doubles, row by row, with rows, cols and a checksum
// beside them; the library's parameters, channel layout and last derivation
// are JSON values in its meta table.
//
// A QSqlDatabase connection belongs to the thread that opened it, so a store
// is created, used and destroyed in one thread (the library worker's).
//
// Opening never writes until the file is known to be new and empty, or a
// MotionDex library of a schema this version knows; a newer one is refused
// untouched. Every write is one transaction; a write that finds the file
// locked by another program is retried for a few seconds before it fails.
class LibraryStore
{
public:
    static constexpr int schemaVersion = 2;

    LibraryStore();
    ~LibraryStore();
    LibraryStore(const LibraryStore &) = delete;
    LibraryStore &operator=(const LibraryStore &) = delete;

    // Creates the file when it does not exist. On failure returns false and
    // sets `error` to a message a user can act on (not a library, newer,
    // damaged, locked).
    bool open(const QString &path, QString *error);
    void close();
    bool isOpen() const;
    // A file this user may not write is opened read-only: it can be searched, not edited.
    bool isReadOnly() const { return m_readOnly; }
    QString path() const { return m_path; }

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
    bool setMeta(const QString &key, const QJsonObject &value, QString *error);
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
    bool inspect(QSqlDatabase &db, int *version, QString *error);
    bool migrate(int from, QString *error);
    // Runs `body` in a transaction, retrying while the file is locked.
    bool transact(const std::function<bool(QSqlDatabase &, QString *)> &body, QString *error) const;
    bool requireWritable(QString *error) const;
    std::optional<std::vector<TakeInfo>> insert(QSqlDatabase &db, const std::vector<Take> &takes,
                                                const std::vector<qint64> &ids, const std::vector<QDateTime> &created,
                                                QString *error) const;

    QString m_connection;
    QString m_path;
    bool m_readOnly = false;
};

} // namespace motiondex
