# SPDX-FileCopyrightText: 2026 MotionDex developers
# SPDX-License-Identifier: MIT

motiondex_add_test(cli_compare SOURCES tst_cli_compare.cpp LIBRARIES Qt6::Core motiondex-core)
target_compile_definitions(tst_cli_compare PRIVATE MOTIONDEX_CLI="$<TARGET_FILE:motiondex-cli>")
add_dependencies(tst_cli_compare motiondex-cli)
