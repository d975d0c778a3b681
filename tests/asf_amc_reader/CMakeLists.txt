# SPDX-FileCopyrightText: 2026 MotionDex developers
# SPDX-License-Identifier: MIT

motiondex_add_test(asf_amc_reader SOURCES tst_asf_amc_reader.cpp LIBRARIES motiondex-core)
