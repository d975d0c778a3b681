#include "take_table_model.h"

#include <QFileInfo>
#include <QLocale>

#include <algorithm>

namespace motiondex {

int TakeTableModel::rowCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : int(m_takes.size());
}

int TakeTableModel::columnCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant TakeTableModel::data(const QModelIndex &index, int role) const
{
    if (!index.isValid() || index.row() >= m_takes.size())
        return {};
    const TakeInfo &t = m_takes.at(index.row());
    if (role == IdRole)
        return t.id;
    if (role == Qt::ToolTipRole && index.column() == Source)
        return t.source;
    if (role == Qt::TextAlignmentRole && index.column() >= Frames)
        return int(Qt::AlignRight | Qt::AlignVCenter);
    if (role == Qt::EditRole && index.column() == Label)
        return t.label;
    if (role == Qt::UserRole) { // sort key
        switch (index.column()) {
        case Created: return t.created;
        case Frames: return t.frames;
        case Duration: return t.durationSeconds();
        case Attributes: return t.attributes;
        default: break;
        }
    }
    if (role != Qt::DisplayRole)
        return {};
    switch (index.column()) {
    case Label: return t.label;
    case Performer: return t.performer;
    case Source: {
        const QFileInfo file(t.source);
        return file.fileName().isEmpty() ? t.source : file.fileName();
    }
    case Created: return QLocale().toString(t.created, QLocale::ShortFormat);
    case Frames: return t.frames;
    case Duration: return t.frameRate > 0 ? QStringLiteral("%1 s").arg(t.durationSeconds(), 0, 'f', 2) : QStringLiteral("–");
    case Attributes: return t.attributes;
    default: return {};
    }
}

QVariant TakeTableModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
        return QAbstractTableModel::headerData(section, orientation, role);
    switch (section) {
    case Label: return tr("Label");
    case Performer: return tr("Performer");
    case Source: return tr("Source");
    case Created: return tr("Date");
    case Frames: return tr("Frames");
    case Duration: return tr("Duration");
    case Attributes: return tr("Channels");
    default: return {};
    }
}

Qt::ItemFlags TakeTableModel::flags(const QModelIndex &index) const
{
    Qt::ItemFlags f = QAbstractTableModel::flags(index);
    if (index.isValid() && index.column() == Label)
        f |= Qt::ItemIsEditable;
    return f;
}

bool TakeTableModel::setData(const QModelIndex &index, const QVariant &value, int role)
{
    if (role != Qt::EditRole || index.column() != Label || index.row() >= m_takes.size())
        return false;
    const QString label = value.toString().trimmed();
    const TakeInfo &t = m_takes.at(index.row());
    if (label.isEmpty() || label == t.label)
        return false;
    emit labelEditRequested(t.id, t.label, label);
    return true;
}

QStringList TakeTableModel::mimeTypes() const
{
    return {QStringLiteral("text/uri-list")};
}

void TakeTableModel::reset(const QList<TakeInfo> &takes)
{
    beginResetModel();
    m_takes = takes;
    reindex();
    endResetModel();
}

void TakeTableModel::add(const QList<TakeInfo> &takes)
{
    if (takes.isEmpty())
        return;
    beginInsertRows({}, int(m_takes.size()), int(m_takes.size() + takes.size() - 1));
    m_takes += takes;
    reindex();
    endInsertRows();
}

void TakeTableModel::remove(const QList<qint64> &ids)
{
    // Reset rather than many removeRows: deletions are batches of selections.
    QList<TakeInfo> kept;
    const QSet<qint64> gone(ids.begin(), ids.end());
    for (const TakeInfo &t : std::as_const(m_takes))
        if (!gone.contains(t.id))
            kept.append(t);
    reset(kept);
}

void TakeTableModel::setLabel(qint64 id, const QString &label)
{
    const int row = rowOf(id);
    if (row < 0)
        return;
    m_takes[row].label = label;
    emit dataChanged(index(row, Label), index(row, Label));
}

int TakeTableModel::rowOf(qint64 id) const
{
    return m_rowById.value(id, -1);
}

QStringList TakeTableModel::labels() const
{
    QStringList result;
    for (const TakeInfo &t : m_takes)
        result << t.label;
    result.removeDuplicates();
    result.sort(Qt::CaseInsensitive);
    return result;
}

QString TakeTableModel::labelOf(qint64 id) const
{
    const int row = rowOf(id);
    return row < 0 ? QString() : m_takes.at(row).label;
}

int TakeTableModel::typicalFrames() const
{
    if (m_takes.isEmpty())
        return 0;
    std::vector<int> frames;
    for (const TakeInfo &t : m_takes)
        frames.push_back(t.frames);
    std::nth_element(frames.begin(), frames.begin() + frames.size() / 2, frames.end());
    return frames[frames.size() / 2];
}

void TakeTableModel::reindex()
{
    m_rowById.clear();
    for (int i = 0; i < m_takes.size(); ++i)
        m_rowById.insert(m_takes.at(i).id, i);
}

TakeFilterModel::TakeFilterModel(QObject *parent)
    : QSortFilterProxyModel(parent)
{
    setFilterCaseSensitivity(Qt::CaseInsensitive);
    setFilterKeyColumn(-1);
    setSortCaseSensitivity(Qt::CaseInsensitive);
}

bool TakeFilterModel::lessThan(const QModelIndex &left, const QModelIndex &right) const
{
    const QVariant l = left.data(Qt::UserRole);
    const QVariant r = right.data(Qt::UserRole);
    if (l.isValid() && r.isValid())
        return QVariant::compare(l, r) == QPartialOrdering::Less;
    return QSortFilterProxyModel::lessThan(left, right);
}

} // namespace motiondex
