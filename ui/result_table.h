// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include <QString>
#include <QStringList>

class QTableWidget;
class QTableWidgetItem;

namespace motiondex {

// The read-only tables of results the Practice and Compare tabs show: whole
// rows selected, columns as wide as their cells, the last one stretched.
QTableWidget *makeResultTable(const QStringList &headers, const QString &objectName);
QTableWidgetItem *resultCell(const QString &text); // selectable, not editable

} // namespace motiondex
