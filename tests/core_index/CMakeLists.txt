# SPDX-FileCopyrightText: 2026 MotionDex developers
# SPDX-License-Identifier: MIT

motiondex_add_test(core_index SOURCES tst_core_index.cpp LIBRARIES motiondex-core)
