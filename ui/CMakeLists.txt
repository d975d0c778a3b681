# motiondex-ui: the widgets, models, index worker and SQLite take library of the
# desktop application. app/gui/main.cpp only starts it.

add_library(motiondex-ui STATIC
    about_dialog.cpp
    application.cpp
    benchmark.cpp
    demo_library.cpp
    import_options_dialog.cpp
    index_worker.cpp
    library_types.cpp
    live_plot.cpp
    main_window.cpp
    match_model.cpp
    psi_bar_delegate.cpp
    query_runner.cpp
    sweep.cpp
    take_store.cpp
    take_table_model.cpp
    tuning_panel.cpp
)
target_include_directories(motiondex-ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(motiondex-ui PUBLIC motiondex-core Qt6::Core Qt6::Gui Qt6::Widgets Qt6::Charts Qt6::Sql Qt6::Concurrent)
target_link_libraries(motiondex-ui PUBLIC motiondex-devices)
target_compile_definitions(motiondex-ui PRIVATE MOTIONDEX_VERSION="${PROJECT_VERSION}")
