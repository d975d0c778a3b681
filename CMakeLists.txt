# SPDX-FileCopyrightText: 2026 MotionDex developers
# SPDX-License-Identifier: MIT

cmake_minimum_required(VERSION 3.24)
project(MotionDex VERSION 0.1.0 DESCRIPTION "Capture, label and search motion" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

# core/ is plain C++20 + Eigen so that the fuzz build (clang + libFuzzer) needs nothing else.
option(MOTIONDEX_CORE_ONLY "Build only core/ (and the fuzz harnesses if enabled)" OFF)
option(MOTIONDEX_BUILD_TESTS "Build the QTest suites" ON)
option(MOTIONDEX_FUZZ "Build libFuzzer harnesses for the readers (clang only)" OFF)
option(MOTIONDEX_BUILD_DEVICES "Build devices/ (hidapi gloves, replay source)" ON)
option(MOTIONDEX_BUILD_GUI "Build ui/ and the desktop application" ON)

# The shared recordings sit beside the checkout; tests and benchmarks read them from there.
set(MOTIONDEX_SHARED_DATA "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH "Folder of the shared public recordings")

add_compile_options(-Wall -Wextra -Wpedantic)

# CI builds with warnings as errors (the "ci" preset); local builds only warn.
option(MOTIONDEX_WERROR "Treat compiler warnings as errors" OFF)
if(MOTIONDEX_WERROR)
    add_compile_options(-Werror)
endif()

# Sanitizer builds (the "asan" and "tsan" presets): "address" is ASan + UBSan,
# "thread" is TSan. Every report aborts the program (no recovery), so a test
# with a report fails. tests/sanitizers/ holds the runtime options and the
# suppressions for the uninstrumented Qt/glib libraries.
set(MOTIONDEX_SANITIZE "" CACHE STRING "Sanitizers for the whole build: empty, address or thread")
set_property(CACHE MOTIONDEX_SANITIZE PROPERTY STRINGS "" address thread)
if(MOTIONDEX_SANITIZE STREQUAL "address")
    add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
    add_link_options(-fsanitize=address,undefined)
elseif(MOTIONDEX_SANITIZE STREQUAL "thread")
    add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
    add_link_options(-fsanitize=thread)
elseif(NOT MOTIONDEX_SANITIZE STREQUAL "")
    message(FATAL_ERROR "MOTIONDEX_SANITIZE must be empty, address or thread, not '${MOTIONDEX_SANITIZE}'")
endif()
if(MOTIONDEX_FUZZ)
    if(NOT MOTIONDEX_SANITIZE STREQUAL "")
        message(FATAL_ERROR "MOTIONDEX_FUZZ brings its own sanitizers; leave MOTIONDEX_SANITIZE empty")
    endif()
    # The fuzz targets add -fsanitize=...,undefined themselves; a UBSan report
    # must abort (a crash libFuzzer keeps), not print and carry on.
    add_compile_options(-fno-sanitize-recover=all)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)

add_subdirectory(core)

if(MOTIONDEX_FUZZ)
    add_subdirectory(tests/fuzz)
endif()

if(MOTIONDEX_CORE_ONLY)
    return()
endif()

set(CMAKE_AUTOMOC ON)
set(CMAKE_AUTORCC ON)
set(CMAKE_AUTOUIC OFF)
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets Charts Sql Concurrent Network Test)
find_package(PkgConfig REQUIRED)
pkg_check_modules(HIDAPI REQUIRED IMPORTED_TARGET hidapi-hidraw)

add_subdirectory(ui/report)
add_subdirectory(ui/session)
if(MOTIONDEX_BUILD_DEVICES AND EXISTS "${CMAKE_SOURCE_DIR}/devices/CMakeLists.txt")
    add_subdirectory(devices)
endif()
if(MOTIONDEX_BUILD_GUI AND MOTIONDEX_BUILD_DEVICES AND EXISTS "${CMAKE_SOURCE_DIR}/ui/CMakeLists.txt")
    add_subdirectory(ui)
endif()
add_subdirectory(app)

if(MOTIONDEX_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
endif()

if(EXISTS "${CMAKE_SOURCE_DIR}/packaging/CMakeLists.txt")
    add_subdirectory(packaging)
endif()
