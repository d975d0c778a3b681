# SPDX-FileCopyrightText: 2026 MotionDex developers
# SPDX-License-Identifier: MIT

motiondex_add_test(bvh_reader SOURCES tst_bvh_reader.cpp LIBRARIES motiondex-core)
