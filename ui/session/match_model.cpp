// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "match_model.h"

#include <QBrush>
#include <QColor>

namespace motiondex {

int MatchModel::rowCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : int(m_matches.size());
}

int MatchModel::columnCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant MatchModel::data(const QModelIndex &index, int role) const
{
    if (!index.isValid() || index.row() >= int(m_matches.size()))
        return {};
    const Match &m = m_matches[index.row()];
    if (role == Qt::UserRole)
        return m.psi;
    if (role != Qt::DisplayRole)
        return {};
    switch (index.column()) {
    case Rank: return index.row() + 1;
    case Label: return QString::fromStdString(m.label);
    case Psi: return QString::number(m.psi, 'f', 3);
    case Dtw: return m.dtw ? QString::number(*m.dtw, 'f', 3) : QString();
    case Take: return qlonglong(m.id);
    default: return {};
    }
}

QVariant MatchModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation == Qt::Horizontal && (role == Qt::ToolTipRole || role == Qt::WhatsThisRole)) {
        switch (section) {
        case Rank: return tr("Rank: 1 is the take most like the motion");
        case Label: return tr("The label of the matching take");
        case Psi:
            return tr(
                "Ψ (Psi), 0 to 1: how alike the two motions are. 1 is the same motion; values near 0 are "
                "unrelated. The verdict does not read Ψ alone: it compares the best label's Ψ with the best "
                "other label's, against thresholds calibrated on this library.");
        case Dtw:
            return tr(
                "DTW distance (dynamic time warping), the second opinion: Ψ's best few matches are compared "
                "with the motion frame by frame, and the nearest comes first. Smaller is closer; empty where "
                "it was not measured. Set how many on the Tuning tab.");
        case Take: return tr("The take's number in the library");
        default: return {};
        }
    }
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
        return QAbstractTableModel::headerData(section, orientation, role);
    switch (section) {
    case Rank: return tr("#");
    case Label: return tr("Label");
    case Psi: return tr("Psi");
    case Dtw: return tr("DTW");
    case Take: return tr("Take");
    default: return {};
    }
}

void MatchModel::setMatches(const std::vector<Match> &matches)
{
    // Same row count: only the values change, which keeps the view's selection and scroll.
    if (matches.size() == m_matches.size() && !matches.empty()) {
        m_matches = matches;
        emit dataChanged(index(0, 0), index(rowCount() - 1, ColumnCount - 1));
        return;
    }
    beginResetModel();
    m_matches = matches;
    endResetModel();
}

int TraceModel::rowCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : int(m_trace.size());
}

int TraceModel::columnCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant TraceModel::data(const QModelIndex &index, int role) const
{
    if (!index.isValid() || index.row() >= int(m_trace.size()))
        return {};
    const TraceStep &s = m_trace[index.row()];
    if (role == Qt::BackgroundRole && s.level == m_highlight)
        return QBrush(QColor(255, 224, 178));
    if (role == Qt::TextAlignmentRole)
        return int(Qt::AlignRight | Qt::AlignVCenter);
    if (role != Qt::DisplayRole)
        return {};
    switch (index.column()) {
    case Level: return s.level;
    case Value: return QString::number(s.value, 'f', 4);
    case Entry: return s.entry;
    case Interval: return QStringLiteral("[%1, %2]").arg(s.lower, 0, 'f', 4).arg(s.upper, 0, 'f', 4);
    case NodeEntries: return s.nodeEntries;
    case Occupied:
        return s.occupiedEntries < 0 ? QVariant(QStringLiteral("–"))
                                     : QVariant(s.occupiedEntries); // < 0: level not materialised
    case Candidates: return qulonglong(s.reachable);
    default: return {};
    }
}

QVariant TraceModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
        return QAbstractTableModel::headerData(section, orientation, role);
    switch (section) {
    case Level: return tr("Level");
    case Value: return tr("Query value");
    case Entry: return tr("Entry");
    case Interval: return tr("Entry interval");
    case NodeEntries: return tr("Entries in node");
    case Occupied: return tr("Occupied");
    case Candidates: return tr("Candidates left");
    default: return {};
    }
}

void TraceModel::setTrace(const std::vector<TraceStep> &trace, int highlightLevel)
{
    beginResetModel();
    m_trace = trace;
    m_highlight = highlightLevel;
    endResetModel();
}

} // namespace motiondex
