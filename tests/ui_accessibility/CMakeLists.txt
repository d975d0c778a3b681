# SPDX-FileCopyrightText: 2026 MotionDex developers
# SPDX-License-Identifier: MIT

motiondex_add_test(ui_accessibility SOURCES tst_ui_accessibility.cpp LIBRARIES motiondex-ui)
