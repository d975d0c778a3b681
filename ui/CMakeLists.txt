# SPDX-FileCopyrightText: 2026 MotionDex developers
# SPDX-License-Identifier: MIT

# motiondex-ui: the widgets of the desktop application: the main window shell,
# one panel per tab, the capture controller, dialogs and charts. Everything
# that belongs to one open library lives in ui/session (motiondex-session).
# app/gui/main.cpp only starts it.

add_library(motiondex-ui STATIC
    about_dialog.cpp
    capture_controller.cpp
    chart_format.cpp
    demo_library.cpp
    import_options_dialog.cpp
    library_panel.cpp
    live_plot.cpp
    main_window.cpp
    message_log.cpp
    psi_bar_delegate.cpp
    record_panel.cpp
    trace_panel.cpp
    tuning_panel.cpp
    undo_commands.cpp
)
target_include_directories(motiondex-ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(motiondex-ui PUBLIC motiondex-session motiondex-devices motiondex-core
                      Qt6::Core Qt6::Gui Qt6::Widgets Qt6::Charts Qt6::Concurrent)
target_compile_definitions(motiondex-ui PRIVATE MOTIONDEX_VERSION="${PROJECT_VERSION}")
