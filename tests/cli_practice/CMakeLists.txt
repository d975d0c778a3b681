# SPDX-FileCopyrightText: 2026 MotionDex developers
# SPDX-License-Identifier: MIT

motiondex_add_test(cli_practice SOURCES tst_cli_practice.cpp LIBRARIES Qt6::Core Qt6::Sql motiondex-core)
target_compile_definitions(tst_cli_practice PRIVATE MOTIONDEX_CLI="$<TARGET_FILE:motiondex-cli>")
add_dependencies(tst_cli_practice motiondex-cli)
