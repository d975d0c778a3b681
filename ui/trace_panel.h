// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include <QWidget>

class QChart;
class QLabel;
class QTableView;

namespace motiondex {

class LibrarySession;
struct QueryOutcome;

// The Traversal trace tab: for the current session's last query, the tree
// path level by level (chart and table), what the exact search did (takes
// bounded, Ψ-scored, why it stopped), and why one chosen take was or was not
// a candidate. Redrawn only while visible.
class TracePanel : public QWidget
{
    Q_OBJECT

public:
    explicit TracePanel(QWidget *parent = nullptr);

    void setSession(LibrarySession *session);
    // The take whose pruning is explained (0: none).
    void setExplainedTake(qint64 id);
    QLabel *explanationLabel() const { return m_explanation; }

protected:
    void showEvent(QShowEvent *event) override;

private:
    void refresh();
    void updateExplanation();

    LibrarySession *m_session = nullptr;
    qint64 m_take = 0;
    bool m_dirty = false;
    QChart *m_chart = nullptr;
    QTableView *m_table = nullptr;
    QLabel *m_status = nullptr;
    QLabel *m_search = nullptr;
    QLabel *m_explanation = nullptr;
};

} // namespace motiondex
