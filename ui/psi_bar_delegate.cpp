// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "psi_bar_delegate.h"

#include <QPainter>

namespace motiondex {

void PsiBarDelegate::paint(QPainter *painter, const QStyleOptionViewItem &option, const QModelIndex &index) const
{
    QStyledItemDelegate::paint(painter, option, QModelIndex()); // background and selection only
    const double psi = std::clamp(index.data(Qt::UserRole).toDouble(), 0.0, 1.0);
    QRectF bar = QRectF(option.rect).adjusted(2, 3, -2, -3);
    bar.setWidth(bar.width() * psi);
    painter->save();
    painter->setRenderHint(QPainter::Antialiasing);
    const QColor color = QColor::fromHsvF(0.33 * psi, 0.55, 0.9); // red (poor) to green (close)
    painter->setBrush(color);
    painter->setPen(Qt::NoPen);
    painter->drawRoundedRect(bar, 2, 2);
    painter->setPen(option.palette.color(QPalette::Text));
    painter->drawText(QRectF(option.rect).adjusted(6, 0, -6, 0), Qt::AlignVCenter | Qt::AlignLeft,
                      index.data(Qt::DisplayRole).toString());
    painter->restore();
}

} // namespace motiondex
