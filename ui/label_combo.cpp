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

void LabelCombo::setPrefix(const QString &prefix)
{
    m_prefix = prefix.trimmed();
    refresh();
}

void LabelCombo::refresh()
{
    QStringList labels;
    if (m_session)
        for (const TakeInfo &t : m_session->takes()->takes())
            if (!t.label.isEmpty() && t.label.startsWith(m_prefix, Qt::CaseInsensitive) && !labels.contains(t.label))
                labels << t.label;
    labels.sort(Qt::CaseInsensitive);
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
