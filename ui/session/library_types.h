// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include "motion_index.h"
#include "take.h"

#include <QDateTime>
#include <QList>
#include <QMetaType>
#include <QString>
#include <QStringList>

#include <atomic>
#include <memory>

namespace motiondex {

// The channels every take of a library has: their count and names, in order.
// A take of another layout is refused at import: it could never be searched.
struct LibraryLayout
{
    QStringList names;

    int count() const { return int(names.size()); }
    bool isEmpty() const { return names.isEmpty(); }
    bool operator==(const LibraryLayout &other) const = default;
    // "22 channels (sensor 1, sensor 2, …)".
    QString describe() const;
    // The name of channel `index` (0-based), "channel N" past the layout's end.
    QString name(qsizetype index) const;
    static LibraryLayout of(const Take &take);
    // A take of `other` can join a library of this layout: the same number of
    // channels, each of the same name or unnamed ("channel N") in either, so a
    // library made before a format's channels had names takes the named takes.
    bool accepts(const LibraryLayout &other) const;
    // This layout with its unnamed channels named as `other` names them (accepts(other) holds).
    LibraryLayout namedBy(const LibraryLayout &other) const;
};

// What of a query's answer an export writes (LibrarySession::exportQuery).
enum class QueryExport { Matches, Trace };

// What the library table shows of a take; the frames stay in the store.
struct TakeInfo
{
    qint64 id = 0;
    QString label;
    QString performer;
    QString source;
    QDateTime created;
    int frames = 0;
    int attributes = 0;
    double frameRate = 0.0;
    bool indexed = false;
    QString reason; // why it is not indexed (empty when it is)

    double durationSeconds() const { return frameRate > 0 ? frames / frameRate : 0.0; }
};

// The index the session serves, and how it relates to the library now.
struct IndexSummary
{
    enum class State {
        Empty,      // no takes
        UpToDate,   // derived from exactly the library's takes
        Rebuilding, // a derivation runs; the snapshot keeps serving
        Pending     // changes since the last derivation are in the overlay, projected with its Z
    };
    State state = State::Empty;
    IndexStats stats;
    IndexParams params;           // the parameters of the snapshot
    std::size_t derivedTakes = 0; // takes the last derivation saw
    std::size_t changesSinceDerivation = 0;
    std::size_t unindexed = 0; // library takes the index cannot hold (see TakeInfo::reason)
    double buildMs = 0.0;
    QDateTime builtAt;
    quint64 generation = 0; // increases with every derivation
    QString error;          // non-empty when the last derivation failed (the previous index stays)

    QString stateText() const;
};

// One file (or recording) of an import and what became of it.
struct ImportItem
{
    enum class Status { Imported, Refused, Failed };
    QString file;
    Status status = Status::Imported;
    qint64 id = 0;  // when imported
    QString reason; // when refused (unreadable, another layout) or failed (not stored)
};

struct ImportReport
{
    QList<ImportItem> items;
    bool cancelled = false;
    QList<qint64> importedIds() const;
    int count(ImportItem::Status status) const;
    // "285 take(s) imported, 2 refused" and the reasons, one per line.
    QString summary() const;
};

// A request's cancel flag, set from any thread; the worker looks at it between files.
using CancelToken = std::shared_ptr<std::atomic<bool>>;
inline CancelToken makeCancelToken()
{
    return std::make_shared<std::atomic<bool>>(false);
}

// Takes as they were in the store, for undoing a removal or an import.
struct StoredTake
{
    qint64 id = 0;
    Take take;
    QDateTime created;
};
using StoredTakes = std::vector<StoredTake>;
// Filled by the worker when it removes takes, read by it when it restores them.
// Requests run in order on the worker's thread, so an undo queued after a
// removal always finds its payload complete.
using UndoPayload = std::shared_ptr<StoredTakes>;

// A message for the notification log.
struct Notification
{
    enum class Severity { Info, Warning, Error };
    Notification() = default;
    Notification(Severity severity, QString text, QString details = {})
        : severity(severity)
        , text(std::move(text))
        , details(std::move(details))
    {}
    Severity severity = Severity::Info;
    QString text;
    QString details; // e.g. the list of refused files
    QDateTime time = QDateTime::currentDateTime();
};

} // namespace motiondex

Q_DECLARE_METATYPE(motiondex::TakeInfo)
Q_DECLARE_METATYPE(motiondex::IndexSummary)
Q_DECLARE_METATYPE(motiondex::Take)
Q_DECLARE_METATYPE(motiondex::IndexParams)
Q_DECLARE_METATYPE(motiondex::ImportReport)
Q_DECLARE_METATYPE(motiondex::Notification)
Q_DECLARE_METATYPE(motiondex::UndoPayload)
Q_DECLARE_METATYPE(motiondex::LibraryLayout)
