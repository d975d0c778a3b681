# SPDX-FileCopyrightText: 2026 MotionDex developers
# SPDX-License-Identifier: MIT

# One folder per suite; each is a QTest executable registered with CTest.
set(MOTIONDEX_TEST_COMMON ${CMAKE_CURRENT_SOURCE_DIR}/common)

# A suite counts as skipped ("Not Run" in CTest's summary) when at least one of
# its test functions was skipped (QSKIP) and none failed. The expression matches
# QTest's closing lines, for example
#   Totals: 4 passed, 0 failed, 1 skipped, 0 blacklisted, 12ms
#   ********* Finished testing of tst_devices_uhid *********
# and only when they end the output. CTest's SKIP_REGULAR_EXPRESSION wins over
# the exit code and over FAIL_REGULAR_EXPRESSION, so matching QTest's
# "SKIP   :" lines alone would report a suite with a skipped and a failed
# function, or with a sanitizer report at exit (LeakSanitizer prints after the
# totals), as skipped instead of failed. Under CI=true the tests that need
# ../shared/data QFAIL instead of QSKIP (tests/common/shared_data.h), so their
# suites fail.
set(MOTIONDEX_QTEST_SKIPPED
    "Totals: [0-9]+ passed, 0 failed, [1-9][0-9]* skipped, [^\n]*\n\\*+ Finished testing of [^\n]*\\*+\n*$")

# Runtime options of the sanitizer builds (MOTIONDEX_SANITIZE, the asan and
# tsan presets): stop at the first report and fail. They are prepended to
# whatever ASAN_OPTIONS/UBSAN_OPTIONS/LSAN_OPTIONS/TSAN_OPTIONS hold, so a
# developer can append options (TSAN_OPTIONS=halt_on_error=0 to see every
# report); packaging/run-tests.sh clears those variables first. The
# suppression files name only uninstrumented libraries (Qt, glib, glibc), never
# project code.
set(MOTIONDEX_SANITIZER_DIR ${CMAKE_CURRENT_SOURCE_DIR}/sanitizers)
set(MOTIONDEX_SANITIZER_ENVIRONMENT "")
if(MOTIONDEX_SANITIZE STREQUAL "address")
    set(MOTIONDEX_SANITIZER_ENVIRONMENT
        "ASAN_OPTIONS=string_prepend:halt_on_error=1:abort_on_error=0:detect_leaks=1:check_initialization_order=1:strict_init_order=1:detect_stack_use_after_return=1:"
        "UBSAN_OPTIONS=string_prepend:halt_on_error=1:print_stacktrace=1:"
        "LSAN_OPTIONS=string_prepend:suppressions=${MOTIONDEX_SANITIZER_DIR}/lsan.supp:print_suppressions=0:")
elseif(MOTIONDEX_SANITIZE STREQUAL "thread")
    set(MOTIONDEX_SANITIZER_ENVIRONMENT
        "TSAN_OPTIONS=string_prepend:halt_on_error=1:second_deadlock_stack=1:ignore_noninstrumented_modules=1:suppressions=${MOTIONDEX_SANITIZER_DIR}/tsan.supp:print_suppressions=0:")
endif()

function(motiondex_add_test name)
    cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES" ${ARGN})
    add_executable(tst_${name} ${ARG_SOURCES})
    target_link_libraries(tst_${name} PRIVATE Qt6::Test ${ARG_LIBRARIES})
    target_compile_definitions(tst_${name} PRIVATE MOTIONDEX_SHARED_DATA="${MOTIONDEX_SHARED_DATA}")
    target_include_directories(tst_${name} PRIVATE ${MOTIONDEX_TEST_COMMON})
    add_test(NAME ${name} COMMAND tst_${name})
    set_tests_properties(${name} PROPERTIES
        ENVIRONMENT "QT_QPA_PLATFORM=offscreen"
        ENVIRONMENT_MODIFICATION "${MOTIONDEX_SANITIZER_ENVIRONMENT}"
        SKIP_REGULAR_EXPRESSION "${MOTIONDEX_QTEST_SKIPPED}")
    # Build targets for the sanitizer presets: every suite, and the suites the
    # tsan preset runs (the threaded ui_*, devices_* and session_* ones).
    add_dependencies(motiondex-test-suites tst_${name})
    if(name MATCHES "^(ui|devices|session|tsan)_")
        add_dependencies(motiondex-ui-devices-test-suites tst_${name})
    endif()
endfunction()

# A second run of a suite's back-end-neutral test functions against a library on
# PostgreSQL: the suite reads MOTIONDEX_TEST_BACKEND=postgresql and starts a
# throw-away server (tests/common/postgres_server.h) for its libraries.
function(motiondex_add_postgresql_run name suite)
    add_test(NAME ${name} COMMAND tst_${suite} ${ARGN})
    set_tests_properties(${name} PROPERTIES
        ENVIRONMENT "QT_QPA_PLATFORM=offscreen;MOTIONDEX_TEST_BACKEND=postgresql"
        ENVIRONMENT_MODIFICATION "${MOTIONDEX_SANITIZER_ENVIRONMENT}"
        SKIP_REGULAR_EXPRESSION "${MOTIONDEX_QTEST_SKIPPED}")
endfunction()

add_custom_target(motiondex-test-suites)
add_custom_target(motiondex-ui-devices-test-suites)

file(GLOB test_dirs LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${test_dirs})
    if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${dir} AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt
       AND NOT dir STREQUAL "fuzz")
        if((dir MATCHES "^ui_" AND NOT TARGET motiondex-ui) OR (dir MATCHES "^devices_" AND NOT TARGET motiondex-devices))
            continue()
        endif()
        add_subdirectory(${dir})
    endif()
endforeach()
