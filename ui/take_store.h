#pragma once

#include "library_types.h"

#include <QSqlDatabase>
#include <QString>

#include <functional>
#include <optional>
#include <vector>

namespace motiondex {

// The persistent take library: one SQLite file through Qt SQL. Frames are a
// BLOB of little-endian doubles, row by row, with rows and cols beside it.
//
// A QSqlDatabase connection belongs to the thread that opened it, so a store
// is created, used and destroyed in one thread (the index worker's). Every
// write runs in a transaction: a crash leaves the file as of the last commit.
class TakeStore
{
public:
    static constexpr int schemaVersion = 1;

    TakeStore();
    ~TakeStore();
    TakeStore(const TakeStore &) = delete;
    TakeStore &operator=(const TakeStore &) = delete;

    // Creates the file when it does not exist. On failure returns false and
    // sets `error` to a message a user can act on (corrupt, read-only, locked).
    bool open(const QString &path, QString *error);
    void close();
    bool isOpen() const;
    QString path() const { return m_path; }

    std::vector<TakeInfo> list(QString *error = nullptr) const;
    std::optional<Take> take(qint64 id) const;
    // Every take, for rebuilding the index: id and take.
    template<typename F> bool forEach(F &&visit) const;

    // One transaction for the whole batch; returns the new rows, or nothing on failure.
    std::optional<std::vector<TakeInfo>> add(const std::vector<Take> &takes, QString *error);
    bool setLabel(qint64 id, const QString &label, QString *error);
    bool remove(const QList<qint64> &ids, QString *error);

    static QByteArray encodeFrames(const Eigen::MatrixXd &frames);
    static Eigen::MatrixXd decodeFrames(const QByteArray &blob, int rows, int cols);

private:
    bool createSchema(QString *error);
    bool forEachRow(const std::function<void(qint64, Take &&)> &visit) const;

    QString m_connection;
    QString m_path;
};

template<typename F> bool TakeStore::forEach(F &&visit) const
{
    return forEachRow(std::function<void(qint64, Take &&)>(std::forward<F>(visit)));
}

} // namespace motiondex
