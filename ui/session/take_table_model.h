// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include "library_types.h"
#include "session_records.h"

#include <QAbstractTableModel>
#include <QHash>
#include <QSortFilterProxyModel>
#include <QTimer>

#include <vector>

namespace motiondex {

// The takes of one open library, as its worker reported them.
//
// Large batches (opening or bulk-importing thousands of takes) are not
// inserted at once: a sorted proxy and the view do work per inserted row, so
// the rows arrive in chunks of at most insertChunk, one chunk per event-loop
// turn. Until then they are pending: counted by totalCount(), labels() and
// typicalFrames(), but not yet rows.
class TakeTableModel : public QAbstractTableModel
{
    Q_OBJECT

public:
    enum Column { Label, Performer, Source, Created, Frames, Duration, Attributes, Indexed, Lessons, ColumnCount };
    enum Role { IdRole = Qt::UserRole + 1 };

    static constexpr int insertChunk = 256;

    explicit TakeTableModel(QObject *parent = nullptr);

    int rowCount(const QModelIndex &parent = {}) const override;
    int columnCount(const QModelIndex &parent = {}) const override;
    QVariant data(const QModelIndex &index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;
    Qt::ItemFlags flags(const QModelIndex &index) const override;
    // Editing a label only asks for it (labelEditRequested): the change goes
    // through the undo stack and the worker, then comes back as setLabel().
    bool setData(const QModelIndex &index, const QVariant &value, int role = Qt::EditRole) override;
    QStringList mimeTypes() const override;

    void reset(const QList<TakeInfo> &takes);
    void add(const QList<TakeInfo> &takes);
    void remove(const QList<qint64> &ids);
    void setLabel(qint64 id, const QString &label);
    void setLabels(const QList<qint64> &ids, const QStringList &labels);
    // The lessons of each label (session_records.h), for the Lessons column: a
    // take shows its sign's lessons, whatever its label becomes.
    void setLessons(const QList<Lesson> &lessons);
    // Whether each listed take is in the index, and why not (only id, indexed and reason are read).
    void setStatus(const QList<TakeInfo> &takes);

    int rowOf(qint64 id) const; // -1 for a take that is not (yet) a row
    const TakeInfo &at(int row) const { return m_takes.at(row); }
    const QList<TakeInfo> &takes() const { return m_takes; }
    // Rows plus takes still pending insertion.
    int totalCount() const { return int(m_takes.size() + m_pending.size()); }
    bool isInserting() const { return !m_pending.isEmpty(); }
    QStringList labels() const; // distinct, sorted
    QString labelOf(qint64 id) const;
    QList<qint64> idsWithLabel(const QString &label) const; // rows and pending
    // Median take length in frames (the default live-matching window).
    int typicalFrames() const;

    // Sort keys for TakeFilterModel, without QVariant or QFileInfo per comparison.
    qint64 createdKey(int row) const { return m_createdMs[std::size_t(row)]; }
    const QString &sourceName(int row) const { return m_sourceNames.at(row); }
    QString lessonsOf(const QString &label) const { return m_lessonsByLabel.value(label); }

signals:
    void labelEditRequested(qint64 id, const QString &oldLabel, const QString &newLabel);
    // The set of distinct labels changed (not emitted for a new take of a known label).
    void labelsChanged();
    // The last pending chunk became rows.
    void insertionFinished();

private:
    void insertNow(const QList<TakeInfo> &takes);
    void insertPendingChunk();
    void appendKeys(const TakeInfo &take);
    bool countLabel(const QString &label, int delta); // true when the set of labels changed

    QList<TakeInfo> m_takes;
    QList<TakeInfo> m_pending;
    std::vector<qint64> m_createdMs;
    QStringList m_sourceNames;
    QHash<qint64, int> m_rowById;
    QHash<QString, int> m_labelCounts;
    QHash<QString, QString> m_lessonsByLabel; // "Lesson 1, Lesson 2"
    QTimer m_feeder;
};

// Search over every column; numbers sort as numbers.
class TakeFilterModel : public QSortFilterProxyModel
{
    Q_OBJECT

public:
    explicit TakeFilterModel(QObject *parent = nullptr);

protected:
    bool lessThan(const QModelIndex &left, const QModelIndex &right) const override;
};

} // namespace motiondex
