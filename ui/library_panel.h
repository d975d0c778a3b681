// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include <QWidget>

class QAction;
class QLabel;
class QLineEdit;
class QTableView;

namespace motiondex {

class LibrarySession;
struct IndexSummary;

// The Library tab: the current session's takes (with their Indexed column),
// the search filter, the buttons of the library's actions and the index's
// statistics. It shows one session at a time; setSession() rebinds it.
class LibraryPanel : public QWidget
{
    Q_OBJECT

public:
    // `actions`: import files, import folder, export, relabel, delete, match, replay (shown as buttons).
    explicit LibraryPanel(const QList<QAction *> &actions, QWidget *parent = nullptr);

    void setSession(LibrarySession *session);
    QList<qint64> selectedIds() const;
    qint64 currentTakeId() const; // 0 when none
    QTableView *view() const { return m_view; }
    void focusSearch();

signals:
    void currentTakeChanged(qint64 id);
    void takeActivated(qint64 id); // double-click or Enter outside the label cell
    void labelEdited(qint64 id, const QString &from, const QString &to);

private:
    void showSummary(const IndexSummary &summary);
    void updateHeader();

    LibrarySession *m_session = nullptr;
    QLabel *m_header = nullptr;
    QLineEdit *m_search = nullptr;
    QTableView *m_view = nullptr;
    QLabel *m_stats = nullptr;
};

// The index statistics as the Library tab and the status bar word them.
QString describeIndex(const IndexSummary &summary);

} // namespace motiondex
