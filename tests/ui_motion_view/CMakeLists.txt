# SPDX-FileCopyrightText: 2026 MotionDex developers
# SPDX-License-Identifier: MIT

motiondex_add_test(ui_motion_view SOURCES tst_ui_motion_view.cpp LIBRARIES motiondex-ui)
