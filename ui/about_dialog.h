// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include <QString>

class QWidget;

namespace motiondex {

// Credits what the application bundles and the method it implements.
void showAboutDialog(QWidget *parent);
QString aboutText();

} // namespace motiondex
