# SPDX-FileCopyrightText: 2026 MotionDex developers
# SPDX-License-Identifier: MIT

motiondex_add_test(core_signature SOURCES tst_core_signature.cpp LIBRARIES motiondex-core)
