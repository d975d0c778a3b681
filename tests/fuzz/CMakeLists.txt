# SPDX-FileCopyrightText: 2026 MotionDex developers
# SPDX-License-Identifier: MIT

# libFuzzer harnesses, one per reader and two for the HID device formats
# (configure with the "fuzz" preset: clang, ASan, UBSan). tests/fuzz/run-fuzzers.sh
# builds seed corpora from ../shared/data and tests/fuzz/seeds/ and runs each
# harness for a bounded time; crashes found are kept in
# tests/fuzz/regressions/<harness>/ and replayed by the same script.
# -fno-sanitize-recover=all: a UBSan report aborts the input like an ASan one
# (libFuzzer keeps it as a crash) instead of printing and carrying on; the root
# CMakeLists.txt adds the same flag to motiondex-core in the fuzz build.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "MOTIONDEX_FUZZ needs clang (use the 'fuzz' preset)")
endif()

# A harness linked to `library` (motiondex-core unless given).
function(motiondex_add_fuzzer name)
    cmake_parse_arguments(ARG "" "LIBRARY" "" ${ARGN})
    if(NOT ARG_LIBRARY)
        set(ARG_LIBRARY motiondex-core)
    endif()
    add_executable(${name} ${ARG_UNPARSED_ARGUMENTS})
    target_link_libraries(${name} PRIVATE ${ARG_LIBRARY})
    target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all
                           -fno-omit-frame-pointer)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
endfunction()

motiondex_add_fuzzer(fuzz_delimited_text fuzz_delimited_text.cpp)
motiondex_add_fuzzer(fuzz_c3d fuzz_c3d.cpp)
motiondex_add_fuzzer(fuzz_bvh fuzz_bvh.cpp)
motiondex_add_fuzzer(fuzz_asf_amc fuzz_asf_amc.cpp)
motiondex_add_fuzzer(fuzz_trc_reader fuzz_trc_reader.cpp)
motiondex_add_fuzzer(fuzz_mvnx_reader fuzz_mvnx_reader.cpp)

# The HID device formats: report descriptors and decoders (fuzz_hid_descriptor)
# and JSON device profiles (fuzz_device_profile). The fuzz build stops before
# devices/ (MOTIONDEX_CORE_ONLY), and motiondex-devices brings hidapi, udev and
# threads the harnesses do not need, so the pure parsing sources are compiled
# here into a library of their own, instrumented like motiondex-core. Of
# motiondex-core they need only InputError (and header-only input_limits.h),
# so input_error.cpp is compiled in too: these harnesses neither wait for the
# readers' build nor depend on it. They use Qt Core (QString, QJsonDocument):
# without it they are not built and run-fuzzers.sh says so.
find_package(Qt6 6.4 COMPONENTS Core)
if(Qt6Core_FOUND)
    set(devices ${PROJECT_SOURCE_DIR}/devices)
    add_library(motiondex-fuzz-device-formats STATIC
        ${PROJECT_SOURCE_DIR}/core/input_error.cpp
        ${devices}/device_profile.cpp
        ${devices}/device_profiles.qrc # Q_INIT_RESOURCE in device_profile.cpp needs it
        ${devices}/hid_device_info.cpp
        ${devices}/report_decoder.cpp
        ${devices}/report_descriptor_parser.cpp)
    set_target_properties(motiondex-fuzz-device-formats PROPERTIES AUTORCC ON)
    target_include_directories(motiondex-fuzz-device-formats PUBLIC ${devices} ${PROJECT_SOURCE_DIR}/core)
    target_link_libraries(motiondex-fuzz-device-formats PUBLIC Qt6::Core)
    target_compile_features(motiondex-fuzz-device-formats PUBLIC cxx_std_20)
    target_compile_options(motiondex-fuzz-device-formats PRIVATE -fsanitize=fuzzer-no-link,address,undefined
                           -fno-omit-frame-pointer)

    motiondex_add_fuzzer(fuzz_hid_descriptor fuzz_hid_descriptor.cpp LIBRARY motiondex-fuzz-device-formats)
    motiondex_add_fuzzer(fuzz_device_profile fuzz_device_profile.cpp LIBRARY motiondex-fuzz-device-formats)
else()
    message(WARNING "Qt6 Core not found (Debian: qt6-base-dev): fuzz_hid_descriptor and fuzz_device_profile are not built")
endif()
