// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

class QCoreApplication;

namespace motiondex {

// Installs the translations of the user's locale: Qt's own (qtbase_<locale>.qm
// from Qt's translations folder: the standard buttons, file dialogs, context
// menus) and MotionDex's (motiondex_<locale>.qm, built into the application by
// the build's translation step). A missing file leaves that part in English.
// Returns how many translators were installed.
int installTranslations(QCoreApplication &app);

} // namespace motiondex
