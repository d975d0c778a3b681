# SPDX-FileCopyrightText: 2026 MotionDex developers
# SPDX-License-Identifier: MIT

motiondex_add_test(ui_practice SOURCES tst_ui_practice.cpp LIBRARIES motiondex-ui)
