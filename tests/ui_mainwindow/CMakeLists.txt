# SPDX-FileCopyrightText: 2026 MotionDex developers
# SPDX-License-Identifier: MIT

motiondex_add_test(ui_mainwindow SOURCES tst_ui_mainwindow.cpp LIBRARIES motiondex-ui)
