# SPDX-FileCopyrightText: 2026 MotionDex developers
# SPDX-License-Identifier: MIT

motiondex_add_test(core_search SOURCES tst_core_search.cpp LIBRARIES motiondex-core)
