# SPDX-FileCopyrightText: 2026 MotionDex developers
# SPDX-License-Identifier: MIT

# The desktop-integration files in packaging/ against Debian's own validators
# (a shell script, not a QTest: the checks are the tools). Exit 77 is a skip:
# a validator is not installed (under CI=true that is a failure instead).
add_test(NAME packaging_metadata COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check-metadata.sh ${CMAKE_SOURCE_DIR})
set_tests_properties(packaging_metadata PROPERTIES SKIP_RETURN_CODE 77)

# Both programs answer --version and --help without a display (no DISPLAY,
# WAYLAND_DISPLAY or QT_QPA_PLATFORM): help2man makes the manual pages that
# way, and a user on a text console or over ssh expects it.
foreach(program IN ITEMS motiondex motiondex-cli)
    if(TARGET ${program})
        add_test(NAME packaging_headless_${program}
                 COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check-headless.sh $<TARGET_FILE:${program}> ${PROJECT_VERSION})
        set(environment DISPLAY=unset: WAYLAND_DISPLAY=unset: QT_QPA_PLATFORM=unset: ${MOTIONDEX_SANITIZER_ENVIRONMENT})
        set_tests_properties(packaging_headless_${program} PROPERTIES ENVIRONMENT_MODIFICATION "${environment}")
    endif()
endforeach()
