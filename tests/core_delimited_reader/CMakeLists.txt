# SPDX-FileCopyrightText: 2026 MotionDex developers
# SPDX-License-Identifier: MIT

motiondex_add_test(core_delimited_reader SOURCES tst_core_delimited_reader.cpp LIBRARIES motiondex-core)
