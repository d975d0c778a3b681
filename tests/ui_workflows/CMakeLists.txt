# SPDX-FileCopyrightText: 2026 MotionDex developers
# SPDX-License-Identifier: MIT

motiondex_add_test(ui_workflows SOURCES tst_ui_workflows.cpp LIBRARIES motiondex-ui)
