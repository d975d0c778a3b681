# SPDX-FileCopyrightText: 2026 MotionDex developers
# SPDX-License-Identifier: MIT

motiondex_add_test(core_evaluation SOURCES tst_core_evaluation.cpp LIBRARIES motiondex-core Qt6::Core)
target_compile_definitions(tst_core_evaluation PRIVATE MOTIONDEX_CLI="$<TARGET_FILE:motiondex-cli>")
add_dependencies(tst_core_evaluation motiondex-cli)
