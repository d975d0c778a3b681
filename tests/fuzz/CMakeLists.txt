# libFuzzer harnesses, one per reader (configure with the "fuzz" preset: clang,
# ASan, UBSan). tests/fuzz/run-fuzzers.sh builds seed corpora from ../shared/data
# and runs each harness for a bounded time; crashes found are kept in
# tests/fuzz/regressions/<harness>/ and replayed by the same script.
# -fno-sanitize-recover=all: a UBSan report aborts the input like an ASan one
# (libFuzzer keeps it as a crash) instead of printing and carrying on; the root
# CMakeLists.txt adds the same flag to motiondex-core in the fuzz build.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "MOTIONDEX_FUZZ needs clang (use the 'fuzz' preset)")
endif()

function(motiondex_add_fuzzer name)
    add_executable(${name} ${ARGN})
    target_link_libraries(${name} PRIVATE motiondex-core)
    target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all
                           -fno-omit-frame-pointer)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
endfunction()

motiondex_add_fuzzer(fuzz_delimited_text fuzz_delimited_text.cpp)
motiondex_add_fuzzer(fuzz_c3d fuzz_c3d.cpp)
motiondex_add_fuzzer(fuzz_bvh fuzz_bvh.cpp)
motiondex_add_fuzzer(fuzz_asf_amc fuzz_asf_amc.cpp)
