# SPDX-FileCopyrightText: 2026 MotionDex developers
# SPDX-License-Identifier: MIT

motiondex_add_test(c3d_reader SOURCES tst_c3d_reader.cpp LIBRARIES motiondex-core)
