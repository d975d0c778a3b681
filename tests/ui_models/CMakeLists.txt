# SPDX-FileCopyrightText: 2026 MotionDex developers
# SPDX-License-Identifier: MIT

motiondex_add_test(ui_models SOURCES tst_ui_models.cpp LIBRARIES motiondex-ui)
