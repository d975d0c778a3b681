// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "take_table_model.h"

#include <QFileInfo>
#include <QLocale>

#include <algorithm>
#include <limits>

namespace motiondex {

TakeTableModel::TakeTableModel(QObject *parent)
    : QAbstractTableModel(parent)
{
    m_feeder.setInterval(0);
    connect(&m_feeder, &QTimer::timeout, this, &TakeTableModel::insertPendingChunk);
}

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
    if (role == Qt::ToolTipRole && !t.indexed)
        return tr("Not searchable: %1").arg(t.reason);
    if (role == Qt::TextAlignmentRole && index.column() >= Frames && index.column() <= Indexed)
        return int(Qt::AlignRight | Qt::AlignVCenter);
    if (role == Qt::EditRole && index.column() == Label)
        return t.label;
    if (role == Qt::UserRole) { // sort key
        switch (index.column()) {
        case Created: return t.created;
        case Frames: return t.frames;
        case Duration: return t.durationSeconds();
        case Attributes: return t.attributes;
        case Indexed: return t.indexed;
        default: break;
        }
    }
    if (role != Qt::DisplayRole)
        return {};
    switch (index.column()) {
    case Label: return t.label;
    case Performer: return t.performer;
    case Source: return m_sourceNames.at(index.row());
    case Created: return QLocale().toString(t.created, QLocale::ShortFormat);
    case Frames: return t.frames;
    case Duration:
        return t.frameRate > 0 ? QStringLiteral("%1 s").arg(t.durationSeconds(), 0, 'f', 2) : QStringLiteral("–");
    case Attributes: return t.attributes;
    case Indexed: return t.indexed ? tr("yes") : tr("no: %1").arg(t.reason);
    case Lessons: return m_lessonsByLabel.value(t.label);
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
    case Indexed: return tr("Indexed");
    case Lessons: return tr("Lessons");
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
    m_feeder.stop();
    beginResetModel();
    m_takes.clear();
    m_pending.clear();
    m_createdMs.clear();
    m_sourceNames.clear();
    m_rowById.clear();
    m_labelCounts.clear();
    // The first chunk at once, the rest one chunk per event-loop turn.
    const qsizetype now = std::min<qsizetype>(takes.size(), insertChunk);
    m_takes = takes.mid(0, now);
    m_createdMs.reserve(std::size_t(takes.size()));
    for (int i = 0; i < m_takes.size(); ++i) {
        appendKeys(m_takes.at(i));
        m_rowById.insert(m_takes.at(i).id, i);
    }
    for (const TakeInfo &t : takes)
        countLabel(t.label, +1);
    if (now < takes.size()) {
        m_pending = takes.mid(now);
        m_feeder.start();
    }
    endResetModel();
    emit labelsChanged();
    if (m_pending.isEmpty())
        emit insertionFinished();
}

void TakeTableModel::add(const QList<TakeInfo> &takes)
{
    if (takes.isEmpty())
        return;
    bool labelsNew = false;
    for (const TakeInfo &t : takes)
        labelsNew = countLabel(t.label, +1) || labelsNew;
    if (m_pending.isEmpty() && takes.size() <= insertChunk) {
        insertNow(takes);
    } else {
        m_pending += takes;
        if (!m_feeder.isActive())
            m_feeder.start();
    }
    if (labelsNew)
        emit labelsChanged();
    if (m_pending.isEmpty())
        emit insertionFinished();
}

void TakeTableModel::insertNow(const QList<TakeInfo> &takes)
{
    const int first = int(m_takes.size());
    beginInsertRows({}, first, first + int(takes.size()) - 1);
    m_takes += takes;
    for (int i = first; i < m_takes.size(); ++i) {
        appendKeys(m_takes.at(i));
        m_rowById.insert(m_takes.at(i).id, i);
    }
    endInsertRows();
}

void TakeTableModel::insertPendingChunk()
{
    if (m_pending.isEmpty()) {
        m_feeder.stop();
        return;
    }
    const qsizetype n = std::min<qsizetype>(m_pending.size(), insertChunk);
    const QList<TakeInfo> chunk = m_pending.mid(0, n);
    m_pending.remove(0, n);
    insertNow(chunk);
    if (m_pending.isEmpty()) {
        m_feeder.stop();
        m_pending.squeeze();
        emit insertionFinished();
    }
}

void TakeTableModel::appendKeys(const TakeInfo &take)
{
    m_createdMs.push_back(take.created.isValid() ? take.created.toMSecsSinceEpoch()
                                                 : std::numeric_limits<qint64>::min());
    const QString name = QFileInfo(take.source).fileName();
    m_sourceNames.append(name.isEmpty() ? take.source : name);
}

bool TakeTableModel::countLabel(const QString &label, int delta)
{
    auto it = m_labelCounts.find(label);
    if (it == m_labelCounts.end()) {
        if (delta <= 0)
            return false;
        m_labelCounts.insert(label, delta);
        return true;
    }
    *it += delta;
    if (*it <= 0) {
        m_labelCounts.erase(it);
        return true;
    }
    return false;
}

void TakeTableModel::remove(const QList<qint64> &ids)
{
    // Reset rather than many removeRows: deletions are batches of selections.
    QList<TakeInfo> kept;
    const QSet<qint64> gone(ids.begin(), ids.end());
    for (const QList<TakeInfo> *list : {&m_takes, &m_pending})
        for (const TakeInfo &t : *list)
            if (!gone.contains(t.id))
                kept.append(t);
    reset(kept);
}

void TakeTableModel::setLabel(qint64 id, const QString &label)
{
    const int row = rowOf(id);
    TakeInfo *take = row >= 0 ? &m_takes[row] : nullptr;
    if (!take)
        for (TakeInfo &t : m_pending)
            if (t.id == id) {
                take = &t;
                break;
            }
    if (!take || take->label == label)
        return;
    const bool gone = countLabel(take->label, -1);
    const bool added = countLabel(label, +1);
    take->label = label;
    if (row >= 0)
        emit dataChanged(index(row, Label), index(row, Lessons)); // a sign's lessons are the label's
    if (gone || added)
        emit labelsChanged();
}

void TakeTableModel::setLabels(const QList<qint64> &ids, const QStringList &labels)
{
    for (qsizetype i = 0; i < ids.size() && i < labels.size(); ++i)
        setLabel(ids[i], labels[i]);
}

void TakeTableModel::setStatus(const QList<TakeInfo> &takes)
{
    QHash<qint64, const TakeInfo *> byId;
    for (const TakeInfo &t : takes)
        byId.insert(t.id, &t);
    for (TakeInfo &t : m_pending)
        if (const TakeInfo *s = byId.value(t.id)) {
            t.indexed = s->indexed;
            t.reason = s->reason;
        }
    int first = -1, last = -1;
    for (const TakeInfo &s : takes) {
        const int row = rowOf(s.id);
        if (row < 0)
            continue;
        m_takes[row].indexed = s.indexed;
        m_takes[row].reason = s.reason;
        first = first < 0 ? row : std::min(first, row);
        last = std::max(last, row);
    }
    if (first >= 0)
        emit dataChanged(index(first, 0), index(last, ColumnCount - 1));
}

int TakeTableModel::rowOf(qint64 id) const
{
    return m_rowById.value(id, -1);
}

QStringList TakeTableModel::labels() const
{
    QStringList result = m_labelCounts.keys();
    result.sort(Qt::CaseInsensitive);
    return result;
}

QString TakeTableModel::labelOf(qint64 id) const
{
    const int row = rowOf(id);
    if (row >= 0)
        return m_takes.at(row).label;
    for (const TakeInfo &t : m_pending)
        if (t.id == id)
            return t.label;
    return QString();
}

QList<qint64> TakeTableModel::idsWithLabel(const QString &label) const
{
    QList<qint64> ids;
    for (const QList<TakeInfo> *list : {&m_takes, &m_pending})
        for (const TakeInfo &t : *list)
            if (t.label == label)
                ids << t.id;
    return ids;
}

int TakeTableModel::typicalFrames() const
{
    if (totalCount() == 0)
        return 0;
    std::vector<int> frames;
    frames.reserve(std::size_t(totalCount()));
    for (const QList<TakeInfo> *list : {&m_takes, &m_pending})
        for (const TakeInfo &t : *list)
            frames.push_back(t.frames);
    std::nth_element(frames.begin(), frames.begin() + frames.size() / 2, frames.end());
    return frames[frames.size() / 2];
}

void TakeTableModel::setLessons(const QList<Lesson> &lessons)
{
    QHash<QString, QString> byLabel;
    for (const Lesson &lesson : lessons) // in name order: so is each take's list
        for (const QString &label : lesson.labels) {
            QString &names = byLabel[label];
            names += (names.isEmpty() ? QString() : QStringLiteral(", ")) + lesson.name;
        }
    if (byLabel == m_lessonsByLabel)
        return;
    m_lessonsByLabel = std::move(byLabel);
    if (!m_takes.isEmpty())
        emit dataChanged(index(0, Lessons), index(int(m_takes.size()) - 1, Lessons));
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
    // Typed keys straight from the model: a sort or a sorted insert into
    // 10,000 rows makes hundreds of thousands of comparisons.
    const auto *model = qobject_cast<const TakeTableModel *>(left.model());
    if (!model || left.column() != right.column())
        return QSortFilterProxyModel::lessThan(left, right);
    const int l = left.row(), r = right.row();
    const TakeInfo &a = model->at(l);
    const TakeInfo &b = model->at(r);
    const auto byId = [&](auto x, auto y) { return x != y ? x < y : a.id < b.id; };
    const auto byText = [&](const QString &x, const QString &y) {
        const int c = x.compare(y, sortCaseSensitivity());
        return c != 0 ? c < 0 : a.id < b.id;
    };
    switch (left.column()) {
    case TakeTableModel::Label: return byText(a.label, b.label);
    case TakeTableModel::Performer: return byText(a.performer, b.performer);
    case TakeTableModel::Source: return byText(model->sourceName(l), model->sourceName(r));
    case TakeTableModel::Created: return byId(model->createdKey(l), model->createdKey(r));
    case TakeTableModel::Frames: return byId(a.frames, b.frames);
    case TakeTableModel::Duration: return byId(a.durationSeconds(), b.durationSeconds());
    case TakeTableModel::Attributes: return byId(a.attributes, b.attributes);
    case TakeTableModel::Indexed: return byId(a.indexed, b.indexed);
    case TakeTableModel::Lessons: return byText(model->lessonsOf(a.label), model->lessonsOf(b.label));
    default: return QSortFilterProxyModel::lessThan(left, right);
    }
}

} // namespace motiondex
