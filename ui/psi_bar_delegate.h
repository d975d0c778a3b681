// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include <QStyledItemDelegate>

namespace motiondex {

// Draws a Psi score (Qt::UserRole, in [0,1]) as a bar behind its number, so
// that how well an attempt matches reads at a glance.
class PsiBarDelegate : public QStyledItemDelegate
{
public:
    using QStyledItemDelegate::QStyledItemDelegate;
    void paint(QPainter *painter, const QStyleOptionViewItem &option, const QModelIndex &index) const override;
};

} // namespace motiondex
