#pragma once

#include "library_types.h"

#include <QAbstractTableModel>
#include <QSortFilterProxyModel>

namespace motiondex {

// The takes of the open library, as the worker reported them.
class TakeTableModel : public QAbstractTableModel
{
    Q_OBJECT

public:
    enum Column { Label, Performer, Source, Created, Frames, Duration, Attributes, ColumnCount };
    enum Role { IdRole = Qt::UserRole + 1 };

    using QAbstractTableModel::QAbstractTableModel;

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

    int rowOf(qint64 id) const;
    const TakeInfo &at(int row) const { return m_takes.at(row); }
    const QList<TakeInfo> &takes() const { return m_takes; }
    QStringList labels() const; // distinct, sorted
    QString labelOf(qint64 id) const;
    // Median take length in frames (the default live-matching window).
    int typicalFrames() const;

signals:
    void labelEditRequested(qint64 id, const QString &oldLabel, const QString &newLabel);

private:
    QList<TakeInfo> m_takes;
    QHash<qint64, int> m_rowById;
    void reindex();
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
