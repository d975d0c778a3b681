# SPDX-FileCopyrightText: 2026 MotionDex developers
# SPDX-License-Identifier: MIT

# motiondex-session: one open library (store, worker thread, index, models of
# its takes and matches), with no widgets, so that the desktop application and
# motiondex-cli's `library` commands run the same code. Qt Gui only for the
# colours of the trace model's highlighted row.

add_library(motiondex-session STATIC
    comparison.cpp comparison.h
    library_location.cpp library_location.h
    library_params.cpp library_params.h
    library_session.cpp library_session.h
    library_store.cpp library_store.h
    library_types.cpp library_types.h
    library_worker.cpp library_worker.h
    match_model.cpp match_model.h
    practice_attempt.cpp practice_attempt.h
    query_export.cpp query_export.h
    query_runner.cpp query_runner.h
    session_manager.cpp session_manager.h
    session_records.cpp session_records.h
    setting_names.cpp setting_names.h
    sweep.cpp sweep.h
    take_table_model.cpp take_table_model.h
)
target_include_directories(motiondex-session PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(motiondex-session PUBLIC motiondex-core motiondex-devices motiondex-report Qt6::Core Qt6::Gui Qt6::Sql Qt6::Concurrent)
