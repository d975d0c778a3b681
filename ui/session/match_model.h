// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include "motion_index.h"

#include <QAbstractTableModel>

namespace motiondex {

// The top-k of the current query, best first (the DTW second opinion's order
// for the matches it measured: QueryResult::matches).
class MatchModel : public QAbstractTableModel
{
    Q_OBJECT

public:
    enum Column { Rank, Label, Psi, Dtw, Take, ColumnCount };

    using QAbstractTableModel::QAbstractTableModel;

    int rowCount(const QModelIndex &parent = {}) const override;
    int columnCount(const QModelIndex &parent = {}) const override;
    QVariant data(const QModelIndex &index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

    void setMatches(const std::vector<Match> &matches);
    const std::vector<Match> &matches() const { return m_matches; }

private:
    std::vector<Match> m_matches;
};

// One row per tree level the query descended.
class TraceModel : public QAbstractTableModel
{
    Q_OBJECT

public:
    enum Column { Level, Value, Entry, Interval, NodeEntries, Occupied, Candidates, ColumnCount };

    using QAbstractTableModel::QAbstractTableModel;

    int rowCount(const QModelIndex &parent = {}) const override;
    int columnCount(const QModelIndex &parent = {}) const override;
    QVariant data(const QModelIndex &index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

    void setTrace(const std::vector<TraceStep> &trace, int highlightLevel = 0);
    const std::vector<TraceStep> &trace() const { return m_trace; }

private:
    std::vector<TraceStep> m_trace;
    int m_highlight = 0;
};

} // namespace motiondex
