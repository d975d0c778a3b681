# SPDX-FileCopyrightText: 2026 MotionDex developers
# SPDX-License-Identifier: MIT

add_executable(motiondex-cli
    main.cpp
    cli_common.cpp
    bench_command.cpp
    compare_command.cpp
    hostile_bench.cpp
    eval_command.cpp
    info_command.cpp
    library_command.cpp
    open_library.cpp
    practice_command.cpp
    segment_command.cpp
    query_command.cpp
    store_bench.cpp
)
target_link_libraries(motiondex-cli PRIVATE motiondex-session motiondex-report motiondex-core Qt6::Core Qt6::Gui)
target_compile_definitions(motiondex-cli PRIVATE MOTIONDEX_SHARED_DATA="${MOTIONDEX_SHARED_DATA}"
                                              MOTIONDEX_VERSION="${PROJECT_VERSION}")
install(TARGETS motiondex-cli RUNTIME DESTINATION bin)
