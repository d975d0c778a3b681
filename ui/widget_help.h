// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include <QString>

class QAction;
class QWidget;

namespace motiondex {

// Gives a control what a screen reader announces (its accessible name), what
// the mouse shows (the tooltip) and what Help ▸ What's This (Shift+F1) shows;
// the What's This text is the tooltip when no longer explanation is given.
void describeControl(QWidget *widget, const QString &name, const QString &toolTip, const QString &whatsThis = {});

// The What's This text of an action (its tooltip when empty); tool buttons
// showing the action take it over.
void describeAction(QAction *action, const QString &whatsThis = {});

// What the verdict and the Ψ column mean, shared by the match list, the verdict
// label and the tuning panel so that they say the same thing.
QString psiExplanation();
QString verdictExplanation();

} // namespace motiondex
