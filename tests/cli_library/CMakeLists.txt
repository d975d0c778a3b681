# SPDX-FileCopyrightText: 2026 MotionDex developers
# SPDX-License-Identifier: MIT

motiondex_add_test(cli_library SOURCES tst_cli_library.cpp LIBRARIES Qt6::Core Qt6::Sql)
target_compile_definitions(tst_cli_library PRIVATE MOTIONDEX_CLI="$<TARGET_FILE:motiondex-cli>")
add_dependencies(tst_cli_library motiondex-cli)

# The same subcommands against a library on PostgreSQL: the tests that are not
# about files (locks, bytes compared, foreign files) run with server libraries.
motiondex_add_postgresql_run(cli_library_postgresql cli_library import query remove relabel lesson check configure)
