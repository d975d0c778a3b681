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
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets Charts Sql Concurrent Test)
find_package(PkgConfig REQUIRED)
pkg_check_modules(HIDAPI REQUIRED IMPORTED_TARGET hidapi-hidraw)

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
