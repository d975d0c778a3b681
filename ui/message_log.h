// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include "library_types.h"

#include <QAbstractListModel>

namespace motiondex {

// Every message the application gave, newest last, so that a status-bar
// message that was replaced can still be read back (View ▸ Messages).
class MessageLog : public QAbstractListModel
{
    Q_OBJECT

public:
    using QAbstractListModel::QAbstractListModel;
    static constexpr int kMaxMessages = 2000;

    int rowCount(const QModelIndex &parent = {}) const override;
    QVariant data(const QModelIndex &index, int role = Qt::DisplayRole) const override;

    void add(const Notification &notification);
    const QList<Notification> &messages() const { return m_messages; }
    QStringList texts() const;

signals:
    void added(const motiondex::Notification &notification);

private:
    QList<Notification> m_messages;
};

} // namespace motiondex
