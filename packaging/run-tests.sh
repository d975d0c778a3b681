#!/usr/bin/env bash
# SPDX-FileCopyrightText: 2026 MotionDex developers
# SPDX-License-Identifier: MIT
# The single test command (README, and CI through .ci/run). In order:
#   deps      packaging/install-deps.sh (installs only what is missing)
#   build     configure + build: the "ci" preset (warnings are errors) when
#             CI=true, else the "default" preset (both build into build/)
#   format    packaging/check-format.sh: C++ files changed since
#             .clang-format-base must be clang-formatted
#   fuzz      tests/fuzz/run-fuzzers.sh: each libFuzzer harness for FUZZ_SECONDS
#   tests     every QTest suite through CTest
#   package   packaging/check-package.sh build: the Debian package from the
#             build above (stripped; no second compilation), lintian with no
#             error or warning, then as root install it, run the installed
#             motiondex-cli --version and an offscreen GUI start on its demo
#             library, remove and purge it. Not root and not CI: the install
#             part is skipped with a message; under CI=true nothing skips.
#   asan      build-asan/ (ASan + UBSan, assertions on), every suite (CI=true or SANITIZERS=1)
#   tsan      build-tsan/ (TSan), the ui_*, devices_*, session_* suites and tsan_canary (CI=true or SANITIZERS=1)
# Every phase runs even when an earlier one failed (a phase whose build failed
# says so instead of testing); the end prints each phase's result and time,
# and the exit status is non-zero if any phase failed.
#
#   FUZZ_SECONDS=N  seconds per fuzz harness (default 60; 0 skips fuzzing,
#                   which the summary reports as skipped)
#   SANITIZERS=1    also run the asan and tsan phases (two more builds: about
#                   30 minutes on two cores). On by default under CI=true
#                   (SANITIZERS=0 turns them off there), off otherwise.
#   CI=true         what CI sets: the ci preset (warnings are errors), the
#                   sanitizer phases, and tests that need ../shared/data fail
#                   instead of skipping.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"

ci=false
[ "${CI:-}" = "true" ] && ci=true
preset=default
$ci && preset=ci
sanitizers=${SANITIZERS:-$($ci && echo 1 || echo 0)}
fuzz_seconds=${FUZZ_SECONDS:-60}
# The sanitizer options come from tests/CMakeLists.txt (and run-fuzzers.sh);
# under CI nothing from the environment is appended to them.
$ci && unset ASAN_OPTIONS UBSAN_OPTIONS LSAN_OPTIONS TSAN_OPTIONS

logs="$root/build-logs"
mkdir -p "$logs"
summary=()      # "phase|result|wall seconds|cpu seconds|note"
failed=0
main_ctest_line=""

# CPU seconds (user + system) used so far by finished child processes; a
# phase's share tells its cost apart from a busy machine's wall-clock time.
# (times runs in this shell, not in a $(...) subshell, which has no children.)
cpu_file="$logs/.cpu-times"
child_cpu() {   # sets $cpu_now
    times > "$cpu_file"
    cpu_now=$(tail -1 "$cpu_file" | awk '{ n = 0; for (i = 1; i <= 2; i++) { split($i, t, /[ms]/); n += t[1] * 60 + t[2] } printf "%d", n }')
}
# phase NAME NOTE COMMAND...: runs COMMAND, records its result and duration.
phase() {
    local name=$1 note=$2 start cpu status
    shift 2
    echo
    echo "=== run-tests: $name: $*"
    start=$(date +%s)
    child_cpu
    cpu=$cpu_now
    set +e
    "$@"
    status=$?
    set -e
    child_cpu
    local took=$(( $(date +%s) - start )) used=$(( cpu_now - cpu ))
    if [ "$status" -eq 0 ]; then
        summary+=("$name|ok|$took|$used|$note")
    else
        summary+=("$name|FAILED (exit $status)|$took|$used|$note")
        failed=1
    fi
    return "$status"
}
skip_phase() {   # NAME REASON
    echo
    echo "=== run-tests: $1: not run: $2"
    summary+=("$1|not run|0|0|$2")
}
# run_ctest LOG ARGS...: ctest (behind the words in ctest_wrap, if any) with its
# output also kept in LOG; the exit status is ctest's.
ctest_wrap=()
run_ctest() {
    local log=$1
    shift
    "${ctest_wrap[@]}" ctest "$@" 2>&1 | tee "$log"
}
run_logged() {   # LOG COMMAND...: COMMAND with its output also kept in LOG
    local log=$1
    shift
    "$@" 2>&1 | tee "$log"
}
ctest_line() { grep -E 'tests passed, [0-9]+ tests? failed out of' "$1" | tail -1 || true; }
ctest_not_run() {   # the suites CTest reports as skipped/not run, one line
    sed -n '/^The following tests did not run:/,/^$/p' "$1" | sed -n 's/^[[:space:]]*[0-9]* - //p' | paste -sd ' ' || true
}
# tsan_wrap: TSan (gcc 12) maps its shadow at fixed addresses; with more than
# 28 bits of mmap randomisation (newer kernels) it aborts with "unexpected
# memory mapping". Turning ASLR off for the tsan tests avoids that.
tsan_wrap=()
if [ "$(cat /proc/sys/vm/mmap_rnd_bits 2>/dev/null || echo 28)" -gt 28 ] && setarch "$(uname -m)" -R true 2>/dev/null; then
    tsan_wrap=(setarch "$(uname -m)" -R)
fi

phase deps "" bash packaging/install-deps.sh || { echo "run-tests: installing the dependencies failed"; exit 1; }

build_ok=true
phase build "preset $preset" bash -c "cmake --preset $preset && cmake --build --preset $preset" || build_ok=false

phase format "since $(cut -c1-12 .clang-format-base 2>/dev/null)" bash packaging/check-format.sh || true

if [ "$fuzz_seconds" != "0" ]; then
    phase fuzz "${fuzz_seconds}s per harness" env FUZZ_SECONDS="$fuzz_seconds" bash tests/fuzz/run-fuzzers.sh || true
else
    skip_phase fuzz "FUZZ_SECONDS=0"
fi

if $build_ok; then
    phase tests "preset $preset" run_ctest "$logs/ctest-$preset.log" --preset "$preset" --timeout 600 || true
    main_ctest_line="$preset: $(ctest_line "$logs/ctest-$preset.log")"
    nr=$(ctest_not_run "$logs/ctest-$preset.log")
    [ -z "$nr" ] || summary[-1]+="; skipped: $nr"
else
    skip_phase tests "the $preset build failed"
    failed=1
fi

if $build_ok; then
    package_note="from build/; lintian, install, run, purge"
    [ "$(id -u)" -eq 0 ] || $ci || package_note="from build/; lintian only: install skipped (not root)"
    phase package "$package_note" run_logged "$logs/package.log" bash packaging/check-package.sh build || true
else
    skip_phase package "the $preset build failed"
    failed=1
fi

if [ "$sanitizers" = "1" ]; then
    if phase asan-build "build-asan" bash -c "cmake --preset asan && cmake --build --preset asan"; then
        phase asan-tests "all suites" run_ctest "$logs/ctest-asan.log" --preset asan || true
        nr=$(ctest_not_run "$logs/ctest-asan.log")
        summary[-1]+="; $(ctest_line "$logs/ctest-asan.log")${nr:+; skipped: $nr}"
    else
        skip_phase asan-tests "the asan build failed"
        failed=1
    fi
    if phase tsan-build "build-tsan, threaded suites" bash -c "cmake --preset tsan && cmake --build --preset tsan"; then
        ctest_wrap=("${tsan_wrap[@]}")
        phase tsan-tests "ui_*, devices_*, session_*, tsan_canary${tsan_wrap:+ (ASLR off)}" run_ctest "$logs/ctest-tsan.log" --preset tsan || true
        ctest_wrap=()
        nr=$(ctest_not_run "$logs/ctest-tsan.log")
        summary[-1]+="; $(ctest_line "$logs/ctest-tsan.log")${nr:+; skipped: $nr}"
    else
        skip_phase tsan-tests "the tsan build failed"
        failed=1
    fi
else
    skip_phase asan "run with SANITIZERS=1"
    skip_phase tsan "run with SANITIZERS=1"
fi

echo
echo "=== run-tests: summary (CI=${CI:-unset}; logs in build-logs/; wall clock, then CPU time of the phase)"
total=0
total_cpu=0
for row in "${summary[@]}"; do
    IFS='|' read -r name result took used note <<<"$row"
    total=$(( total + took ))
    total_cpu=$(( total_cpu + used ))
    printf '  %-11s %-18s %4dm%02ds %4dm%02ds  %s\n' "$name" "$result" $(( took / 60 )) $(( took % 60 )) \
        $(( used / 60 )) $(( used % 60 )) "$note"
done
printf '  %-11s %-18s %4dm%02ds %4dm%02ds\n' total "" $(( total / 60 )) $(( total % 60 )) \
    $(( total_cpu / 60 )) $(( total_cpu % 60 ))
[ "$failed" -eq 0 ] || echo "run-tests: some phase FAILED (see above)"
# The last line is CTest's summary of the main test run.
echo "${main_ctest_line:-CTest did not run}"
exit "$failed"
