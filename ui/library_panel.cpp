// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "library_panel.h"

#include "chart_format.h"
#include "library_session.h"
#include "setting_names.h"
#include "widget_help.h"

#include <QAction>
#include <QDir>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QTableView>
#include <QToolButton>
#include <QVBoxLayout>

namespace motiondex {

QString describeIndex(const IndexSummary &s)
{
    const IndexStats &st = s.stats;
    QString text = QObject::tr("<b>%1</b>").arg(s.stateText().toHtmlEscaped());
    if (st.takes == 0) {
        text += QObject::tr("<br>No take is indexed yet: import or record takes.");
    } else {
        QStringList entries;
        for (int e : st.entriesPerLevel)
            entries << QString::number(e);
        const double takes = double(std::max<std::size_t>(st.takes, 1));
        text += QObject::tr("<br><b>%1</b> takes indexed").arg(st.takes);
        if (s.unindexed > 0)
            text += QObject::tr(", <font color='#9a3412'>%n not indexable</font> (see the Indexed column)", nullptr,
                                int(s.unindexed));
        text += QObject::tr(
                    "<br>Normalisation: %1 · search: %2<br>%3 levels, ε = %4<br>Entries per level: %5<br>"
                    "Tree: %6 of %7 levels as nodes, %8 leaves; a take is in %9 leaves on average")
                    .arg(normalisationText(s.params.normalisation), searchModeText(s.params.search))
                    .arg(st.levels)
                    .arg(s.params.epsilon)
                    .arg(entries.join(QStringLiteral(" · ")))
                    .arg(st.materialisedLevels)
                    .arg(st.levels)
                    .arg(st.treeLeaves)
                    .arg(st.meanReplication, 0, 'f', 1);
        text += QObject::tr("<br>Memory: %1 (tree %2, exact search %3, Ψ %4, frames for DTW %5)")
                    .arg(formatBytes(st.treeBytes + st.exactIndexBytes + st.signatureBytes + st.framesBytes),
                         formatBytes(st.treeBytes), formatBytes(st.exactIndexBytes), formatBytes(st.signatureBytes),
                         formatBytes(st.framesBytes));
        text += QObject::tr("<br>Last rebuild: %1 ms for %2 takes (insert %3 µs per take, calibration %4 ms)")
                    .arg(s.buildMs, 0, 'f', 0)
                    .arg(s.derivedTakes)
                    .arg(1000.0 * st.insertMs / takes, 0, 'f', 1)
                    .arg(st.calibrationMs, 0, 'f', 0);
        if (s.builtAt.isValid())
            text += QObject::tr(" at %1").arg(QLocale().toString(s.builtAt.time(), QStringLiteral("HH:mm:ss")));
    }
    if (!s.error.isEmpty())
        text += QObject::tr("<br><font color='#b00'>Last rebuild failed: %1</font>").arg(s.error.toHtmlEscaped());
    return text;
}

LibraryPanel::LibraryPanel(const QList<QAction *> &actions, QWidget *parent)
    : QWidget(parent)
{
    m_header = new QLabel;
    m_header->setObjectName(QStringLiteral("libraryLabel"));
    m_header->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_search = new QLineEdit;
    m_search->setObjectName(QStringLiteral("searchEdit"));
    m_search->setPlaceholderText(tr("Search label, performer, source, lesson…"));
    m_search->setClearButtonEnabled(true);
    describeControl(m_search, tr("Search the library"),
                    tr("Show only the takes whose label, performer, source or lessons contain this text (Ctrl+F)"));
    connect(m_search, &QLineEdit::textChanged, this, [this](const QString &text) {
        if (m_session)
            m_session->setFilterText(text);
    });

    m_view = new QTableView;
    m_view->setObjectName(QStringLiteral("takeTable"));
    m_view->setSortingEnabled(true);
    m_view->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_view->setSelectionMode(QAbstractItemView::ExtendedSelection);
    m_view->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed);
    m_view->verticalHeader()->setDefaultSectionSize(22);
    m_view->verticalHeader()->hide();
    m_view->setAlternatingRowColors(true);
    describeControl(
        m_view, tr("Takes of the library"),
        tr("The takes of the library: double-click a label to rename it, Enter or a double-click elsewhere matches "
           "the take; select several with Ctrl or Shift"),
        tr("<p>Every take of the open library, one per row: its label (what it shows, e.g. a sign), performer, "
           "source file, when it was added, its frames and whether it is in the index.</p>"
           "<p>Double-click a <b>label</b> to change it. Enter or a double-click on another column "
           "<b>matches</b> the take against the rest of the library (Ctrl+M). Select several rows with Ctrl or "
           "Shift to relabel (F2), export (Ctrl+E) or delete (Del) them together; Edit ▸ Undo takes it back. Click a "
           "column header to sort.</p>"));
    connect(m_view, &QTableView::activated, this, [this](const QModelIndex &index) {
        if (index.column() != TakeTableModel::Label)
            emit takeActivated(index.data(TakeTableModel::IdRole).toLongLong());
    });

    auto *toolbar = new QHBoxLayout;
    for (QAction *action : actions) {
        auto *button = new QToolButton;
        button->setDefaultAction(action); // the action keeps the shortcut and the enabled state
        button->setToolButtonStyle(Qt::ToolButtonTextOnly);
        toolbar->addWidget(button);
    }
    toolbar->addStretch();
    toolbar->addWidget(m_search, 1);

    m_stats = new QLabel;
    m_stats->setObjectName(QStringLiteral("statsLabel"));
    m_stats->setWordWrap(true);
    m_stats->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_stats->setToolTip(tr("The state of the library's index and what it holds"));
    m_stats->setWhatsThis(
        tr("<p>The library's <b>index</b>: an interval tree over the takes' SVD feature vectors, rebuilt in the "
           "background after every change. ε and the levels are set in the Tuning tab.</p>"));
    auto *statsBox = new QGroupBox(tr("Index"));
    auto *statsLayout = new QVBoxLayout(statsBox);
    statsLayout->addWidget(m_stats);
    statsLayout->addStretch();
    statsBox->setMinimumWidth(260);
    statsBox->setMaximumWidth(360);

    auto *center = new QHBoxLayout;
    center->addWidget(m_view, 1);
    center->addWidget(statsBox);
    auto *layout = new QVBoxLayout(this);
    layout->addWidget(m_header);
    layout->addLayout(toolbar);
    layout->addLayout(center, 1);
    setSession(nullptr);
}

void LibraryPanel::setSession(LibrarySession *session)
{
    if (m_session)
        disconnect(m_session, nullptr, this, nullptr);
    m_session = session;
    if (!session) {
        m_view->setModel(nullptr);
        m_header->setText(tr("No library is open."));
        m_stats->setText(QString());
        return;
    }
    // A new model per session: nothing of the previous library can stay in the view.
    m_view->setModel(session->filteredTakes());
    {
        const QSignalBlocker block(m_search);
        m_search->setText(session->filterText());
    }
    auto *header = m_view->horizontalHeader();
    // Fixed widths: ResizeToContents measures every row, which stalls the GUI on a 10,000-take library.
    header->resizeSection(TakeTableModel::Label, 170); // wide enough for a file-derived label such as a walk's
    header->resizeSection(TakeTableModel::Performer, 110);
    header->resizeSection(TakeTableModel::Created, 130);
    header->resizeSection(TakeTableModel::Frames, 65);
    header->resizeSection(TakeTableModel::Duration, 75);
    header->resizeSection(TakeTableModel::Attributes, 70);
    header->resizeSection(TakeTableModel::Indexed, 70);
    header->resizeSection(TakeTableModel::Lessons, 110);
    header->setSectionResizeMode(TakeTableModel::Source, QHeaderView::Stretch);
    m_view->sortByColumn(TakeTableModel::Created, Qt::AscendingOrder);
    connect(m_view->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
            [this](const QModelIndex &current) {
                emit currentTakeChanged(current.isValid() ? current.data(TakeTableModel::IdRole).toLongLong() : 0);
            });
    connect(session->takes(), &TakeTableModel::labelEditRequested, this, &LibraryPanel::labelEdited);
    connect(session->takes(), &QAbstractItemModel::rowsInserted, this, &LibraryPanel::updateHeader);
    connect(session->takes(), &QAbstractItemModel::modelReset, this, &LibraryPanel::updateHeader);
    connect(session->takes(), &QAbstractItemModel::rowsRemoved, this, &LibraryPanel::updateHeader);
    connect(session, &LibrarySession::indexChanged, this, &LibraryPanel::showSummary);
    connect(session, &LibrarySession::opened, this, &LibraryPanel::updateHeader);
    connect(session, &LibrarySession::openFailed, this, &LibraryPanel::updateHeader);
    updateHeader();
    showSummary(session->summary());
    emit currentTakeChanged(0);
}

void LibraryPanel::updateHeader()
{
    if (!m_session)
        return;
    const QString path = QDir::toNativeSeparators(m_session->path()).toHtmlEscaped();
    switch (m_session->state()) {
    case LibrarySession::State::Opening: m_header->setText(tr("Opening %1…").arg(path)); break;
    case LibrarySession::State::Failed:
        m_header->setText(tr("No library open: %1").arg(m_session->failure().toHtmlEscaped()));
        break;
    case LibrarySession::State::Ready:
        m_header->setText(
            tr("Library: <b>%1</b> — %n take(s)%2", nullptr, m_session->takes()->totalCount())
                .arg(path, m_session->isReadOnly() ? tr(" (read-only: it can be searched, not changed)") : QString()));
        m_header->setToolTip(m_session->readOnlyReason());
        break;
    }
}

void LibraryPanel::showSummary(const IndexSummary &summary)
{
    m_stats->setText(describeIndex(summary));
}

QList<qint64> LibraryPanel::selectedIds() const
{
    QList<qint64> ids;
    if (!m_view->selectionModel())
        return ids;
    for (const QModelIndex &index : m_view->selectionModel()->selectedRows())
        ids << index.data(TakeTableModel::IdRole).toLongLong();
    return ids;
}

qint64 LibraryPanel::currentTakeId() const
{
    const QModelIndex current = m_view->currentIndex();
    return current.isValid() ? current.data(TakeTableModel::IdRole).toLongLong() : 0;
}

void LibraryPanel::focusSearch()
{
    m_search->setFocus();
    m_search->selectAll();
}

} // namespace motiondex
