// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "label_combo.h"

#include "library_session.h"

namespace motiondex {

LabelCombo::LabelCombo(QWidget *parent)
    : QComboBox(parent)
{
    setMinimumContentsLength(16);
}

void LabelCombo::setSession(LibrarySession *session)
{
    if (m_session)
        disconnect(m_session->takes(), nullptr, this, nullptr);
    m_session = session;
    if (session) {
        TakeTableModel *takes = session->takes();
        connect(takes, &QAbstractItemModel::rowsInserted, this, &LabelCombo::refresh);
        connect(takes, &QAbstractItemModel::rowsRemoved, this, &LabelCombo::refresh);
        connect(takes, &QAbstractItemModel::dataChanged, this, &LabelCombo::refresh);
        connect(takes, &QAbstractItemModel::modelReset, this, &LabelCombo::refresh);
    }
    refresh();
}

bool LabelCombo::select(const QString &label)
{
    const int i = findText(label);
    if (i >= 0)
        setCurrentIndex(i);
    return i >= 0;
}

void LabelCombo::setFilter(const QString &prefix, std::optional<QStringList> only)
{
    m_prefix = prefix.trimmed();
    m_only = std::move(only);
    refresh();
}

void LabelCombo::refresh()
{
    // From the model's label counts, not a pass over its takes: this runs on every
    // insertion, and a scan of 10,000 takes with a list lookup each cost the GUI
    // thread ~10 ms per enrolled take (motiondex --benchmark).
    QStringList labels;
    if (m_session)
        for (const QString &label : m_session->takes()->labels())
            if (!label.isEmpty() && label.startsWith(m_prefix, Qt::CaseInsensitive)
                && (!m_only || m_only->contains(label)))
                labels << label; // labels() is sorted already
    QStringList shown;
    for (int i = 0; i < count(); ++i)
        shown << itemText(i);
    if (shown != labels) {
        const QString current = currentText();
        const QSignalBlocker block(this);
        clear();
        addItems(labels);
        setCurrentIndex(std::max(0, int(labels.indexOf(current))));
    }
    emit labelsChanged(int(labels.size()));
}

} // namespace motiondex
