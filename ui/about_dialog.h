// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include <QString>

class QMessageBox;
class QWidget;

namespace motiondex {

// Credits what the application bundles and the method it implements, and
// states the licences: MotionDex's own (MIT) and the libraries'.
QMessageBox *createAboutDialog(QWidget *parent);
void showAboutDialog(QWidget *parent);
QString aboutText();

} // namespace motiondex
