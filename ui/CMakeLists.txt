# SPDX-FileCopyrightText: 2026 MotionDex developers
# SPDX-License-Identifier: MIT

# motiondex-ui: the widgets of the desktop application: the main window shell,
# one panel per tab, the capture controller, dialogs and charts. Everything
# that belongs to one open library lives in ui/session (motiondex-session).
# app/gui/main.cpp only starts it.

add_library(motiondex-ui STATIC
    about_dialog.cpp
    background_writer.cpp
    comparison_panel.cpp
    help_browser.cpp
    capture_controller.cpp
    chart_format.cpp
    demo_library.cpp
    import_options_dialog.cpp
    label_combo.cpp
    library_panel.cpp
    live_plot.cpp
    main_window.cpp
    message_log.cpp
    motion_file_dialog.cpp
    motion_player.cpp
    motion_view.cpp
    practice_panel.cpp
    psi_bar_delegate.cpp
    record_panel.cpp
    result_table.cpp
    server_library_dialog.cpp
    trace_panel.cpp
    translations.cpp
    tuning_panel.cpp
    undo_commands.cpp
    welcome_dialog.cpp
    widget_help.cpp
)
target_include_directories(motiondex-ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(motiondex-ui PUBLIC motiondex-session motiondex-devices motiondex-core
                      Qt6::Core Qt6::Gui Qt6::Widgets Qt6::Charts Qt6::Concurrent)
target_compile_definitions(motiondex-ui PRIVATE MOTIONDEX_VERSION="${PROJECT_VERSION}")

# The user guide and its screenshots, built into the application so that F1
# works from the build tree and from the installed package alike.
set(motiondex_guide_files user-guide.md)
file(GLOB motiondex_guide_images RELATIVE ${CMAKE_SOURCE_DIR}/docs CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/docs/screenshots/*.png)
list(APPEND motiondex_guide_files ${motiondex_guide_images})
list(TRANSFORM motiondex_guide_files PREPEND ${CMAKE_SOURCE_DIR}/docs/ OUTPUT_VARIABLE motiondex_guide_paths)
foreach(file ${motiondex_guide_files})
    set_source_files_properties(${CMAKE_SOURCE_DIR}/docs/${file} PROPERTIES QT_RESOURCE_ALIAS ${file})
endforeach()
qt_add_resources(motiondex-ui motiondex_guide PREFIX /help FILES ${motiondex_guide_paths})

# Translations: lupdate (target motiondex-ui_lupdate, or update_translations)
# refreshes resources/translations/*.ts from the sources; lrelease compiles
# them into .qm files embedded under :/i18n, which installTranslations() loads.
# Needs Qt6 LinguistTools (Debian: qt6-tools-dev, qt6-l10n-tools).
find_package(Qt6 REQUIRED COMPONENTS LinguistTools)
file(GLOB motiondex_ts_files CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/resources/translations/motiondex_*.ts)
# The strings of ui/session (the match and take models) are the window's too.
file(GLOB motiondex_tr_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h
     ${CMAKE_CURRENT_SOURCE_DIR}/session/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/session/*.h)
qt_add_translations(motiondex-ui TS_FILES ${motiondex_ts_files} RESOURCE_PREFIX /i18n SOURCES ${motiondex_tr_sources}
                    LUPDATE_OPTIONS -no-obsolete -locations none)

