# SPDX-FileCopyrightText: 2026 MotionDex developers
# SPDX-License-Identifier: MIT

motiondex_add_test(core_segmenter SOURCES tst_core_segmenter.cpp LIBRARIES motiondex-core Qt6::Core)
