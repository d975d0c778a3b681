// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "message_log.h"

#include <QBrush>
#include <QColor>
#include <QLocale>

namespace motiondex {

int MessageLog::rowCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : int(m_messages.size());
}

QVariant MessageLog::data(const QModelIndex &index, int role) const
{
    if (!index.isValid() || index.row() >= m_messages.size())
        return {};
    const Notification &n = m_messages.at(index.row());
    switch (role) {
    case Qt::DisplayRole:
        return QStringLiteral("%1  %2").arg(QLocale().toString(n.time.time(), QStringLiteral("HH:mm:ss")), n.text);
    case Qt::ToolTipRole: return n.details.isEmpty() ? n.text : n.text + QLatin1Char('\n') + n.details;
    case Qt::ForegroundRole:
        return n.severity == Notification::Severity::Error     ? QBrush(QColor(0xb9, 0x1c, 0x1c))
               : n.severity == Notification::Severity::Warning ? QBrush(QColor(0x9a, 0x34, 0x12))
                                                               : QVariant();
    default: return {};
    }
}

void MessageLog::add(const Notification &notification)
{
    if (m_messages.size() >= kMaxMessages) {
        beginRemoveRows({}, 0, 0);
        m_messages.removeFirst();
        endRemoveRows();
    }
    beginInsertRows({}, int(m_messages.size()), int(m_messages.size()));
    m_messages.append(notification);
    endInsertRows();
    emit added(notification);
}

QStringList MessageLog::texts() const
{
    QStringList texts;
    for (const Notification &n : m_messages)
        texts << n.text;
    return texts;
}

} // namespace motiondex
