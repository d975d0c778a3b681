#!/usr/bin/env bash
# SPDX-FileCopyrightText: 2026 MotionDex developers
# SPDX-License-Identifier: MIT
# Builds the fuzz preset and runs every harness for a bounded time on a seed
# corpus made from ../shared/data and tests/fuzz/seeds/<harness>/ (plus
# resources/devices/*.json for fuzz_device_profile). Kept crash inputs
# (tests/fuzz/regressions/<harness>/*) are replayed first.
#
#   FUZZ_SECONDS=N   seconds per harness (default 60; 0: replay kept inputs only).
#                    A harness may run for less: max_seconds below caps the
#                    two device-format harnesses at 30 s (their inputs are
#                    small and they reach nearly all the coverage of a 2-minute
#                    run in 30 s), so that CI time stays bounded as harnesses
#                    are added.
#   FUZZ_ONLY="a b"  run only these harnesses (names as in tests/fuzz/).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
data=${MOTIONDEX_SHARED_DATA:-$root/../shared/data}
seconds=${FUZZ_SECONDS:-60}
work=${FUZZ_WORK:-$root/build-fuzz/work}

# Any sanitizer report ends the run as a crash that libFuzzer keeps (the
# harnesses are also built with -fno-sanitize-recover=all): UBSan must not
# print and carry on, or a UB report would pass the fuzz phase.
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
export ASAN_OPTIONS=halt_on_error=1:abort_on_error=0:detect_leaks=1:symbolize=1

cmake --preset fuzz -S "$root" >/dev/null
if [ -n "${FUZZ_ONLY:-}" ]; then
    # shellcheck disable=SC2086
    cmake --build "$root/build-fuzz" --target $FUZZ_ONLY
else
    cmake --build "$root/build-fuzz"
fi

# harness -> find expression for its seeds in ../shared/data (empty: none there)
declare -A seeds=(
    [fuzz_delimited_text]="-name *.tsd -o -name *.csv -o -name HuGaDB_v1_walking_0*_00.txt"
    [fuzz_c3d]="-iname *.c3d"
    [fuzz_bvh]="-name *_001.bvh"
    [fuzz_asf_amc]="-name *_001_120.amc"
    [fuzz_trc_reader]="-iname *.trc"
    [fuzz_mvnx_reader]="-iname *.mvnx"
    [fuzz_hid_descriptor]=""
    [fuzz_device_profile]=""
)
# Per-harness caps on FUZZ_SECONDS and on the input length (default 262144).
# Descriptors are refused past 65,535 bytes, profiles past 1 MiB, and the
# seeds are a few hundred bytes: longer inputs only slow the search.
declare -A max_seconds=([fuzz_hid_descriptor]=30 [fuzz_device_profile]=30)
declare -A max_len=([fuzz_hid_descriptor]=16384 [fuzz_device_profile]=65536)

status=0
for harness in "${!seeds[@]}"; do
    if [ -n "${FUZZ_ONLY:-}" ] && [[ " $FUZZ_ONLY " != *" $harness "* ]]; then
        continue
    fi
    binary="$root/build-fuzz/tests/fuzz/$harness"
    if [ ! -x "$binary" ]; then
        echo "!! $harness was not built ($binary is missing)"
        status=1
        continue
    fi
    corpus="$work/$harness/corpus"
    mkdir -p "$corpus" "$work/$harness/artifacts"
    if [ -d "$data" ] && [ -n "${seeds[$harness]}" ]; then
        # Small seeds keep each run fast; cap their size and count.
        # shellcheck disable=SC2086
        # (head closes the pipe early: that is not a failure)
        { find "$data" \( ${seeds[$harness]} \) -size -200k -type f 2>/dev/null || true; } | head -40 | while read -r f; do
            cp "$f" "$corpus/$(basename "$f")"
        done || true
    fi
    # Seeds kept in the repository (descriptors from the tests, the HID
    # specification's examples; profiles) and the shipped profiles.
    if [ -d "$here/seeds/$harness" ]; then
        cp "$here/seeds/$harness"/* "$corpus/"
    fi
    if [ "$harness" = fuzz_device_profile ]; then
        cp "$root"/resources/devices/*.json "$corpus/"
    fi
    regressions="$here/regressions/$harness"
    if [ -d "$regressions" ] && [ -n "$(ls -A "$regressions")" ]; then
        echo "== $harness: replaying kept crash inputs"
        "$binary" "$regressions"/* || status=1
    fi
    run_seconds=$seconds
    if [ -n "${max_seconds[$harness]:-}" ] && [ "$run_seconds" -gt "${max_seconds[$harness]}" ]; then
        run_seconds=${max_seconds[$harness]}
    fi
    if [ "$run_seconds" -eq 0 ]; then # libFuzzer's -max_total_time=0 would never stop
        echo "== $harness: not fuzzed (FUZZ_SECONDS=0)"
        continue
    fi
    options=(-max_total_time="$run_seconds" -timeout=10 -rss_limit_mb=2048 -max_len="${max_len[$harness]:-262144}"
             -artifact_prefix="$work/$harness/artifacts/")
    if [ -f "$here/dicts/$harness.dict" ]; then
        options+=(-dict="$here/dicts/$harness.dict")
    fi
    echo "== $harness: fuzzing for ${run_seconds}s"
    if ! "$binary" "${options[@]}" "$corpus" 2>"$work/$harness/log.txt"; then
        echo "!! $harness found a crash; see $work/$harness/log.txt and artifacts/"
        tail -40 "$work/$harness/log.txt"
        status=1
    else
        grep -E '^(#[0-9]+.*DONE|Done)' "$work/$harness/log.txt" | tail -1 || true
    fi
done
exit $status
