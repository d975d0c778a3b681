# SPDX-FileCopyrightText: 2026 MotionDex developers
# SPDX-License-Identifier: MIT

# Server libraries against a real PostgreSQL server the suite starts itself
# (tests/common/postgres_server.h): the CLI, two clients at once, roles, faults.
# Qt Network only for the relay that drops the network under a client (tcp_proxy.h).
motiondex_add_test(library_postgresql SOURCES tst_library_postgresql.cpp
                   LIBRARIES motiondex-session Qt6::Sql Qt6::Network)
target_compile_definitions(tst_library_postgresql PRIVATE MOTIONDEX_CLI="$<TARGET_FILE:motiondex-cli>")
add_dependencies(tst_library_postgresql motiondex-cli)
