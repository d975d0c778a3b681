# SPDX-FileCopyrightText: 2026 MotionDex developers
# SPDX-License-Identifier: MIT

motiondex_add_test(cli_library SOURCES tst_cli_library.cpp LIBRARIES Qt6::Core Qt6::Sql)
target_compile_definitions(tst_cli_library PRIVATE MOTIONDEX_CLI="$<TARGET_FILE:motiondex-cli>")
add_dependencies(tst_cli_library motiondex-cli)
