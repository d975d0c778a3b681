# SPDX-FileCopyrightText: 2026 MotionDex developers
# SPDX-License-Identifier: MIT

# Only in the TSan build, where it must report its race (tst_tsan_canary.cpp:
# why). It passes when TSan's summary names the canary's function, whatever
# the exit status; a crash or a clean run fails it.
if(MOTIONDEX_SANITIZE STREQUAL "thread")
    motiondex_add_test(tsan_canary SOURCES tst_tsan_canary.cpp LIBRARIES motiondex-devices)
    set_tests_properties(tsan_canary PROPERTIES
        PASS_REGULAR_EXPRESSION "SUMMARY: ThreadSanitizer: data race [^\n]*raceThroughAQueuedCall")
endif()
