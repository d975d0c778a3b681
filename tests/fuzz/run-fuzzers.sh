#!/usr/bin/env bash
# Builds the fuzz preset and runs every harness for a bounded time (default 60 s
# each, FUZZ_SECONDS to change) on a seed corpus made from ../shared/data.
# Kept crash inputs (tests/fuzz/regressions/<harness>/*) are replayed first.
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
cmake --build "$root/build-fuzz"

# harness -> find expression for its seeds
declare -A seeds=(
    [fuzz_delimited_text]="-name *.tsd -o -name *.csv -o -name HuGaDB_v1_walking_0*_00.txt"
    [fuzz_c3d]="-iname *.c3d"
    [fuzz_bvh]="-name *_001.bvh"
    [fuzz_asf_amc]="-name *_001_120.amc"
)

status=0
for harness in "${!seeds[@]}"; do
    binary="$root/build-fuzz/tests/fuzz/$harness"
    if [ ! -x "$binary" ]; then
        echo "!! $harness was not built ($binary is missing)"
        status=1
        continue
    fi
    corpus="$work/$harness/corpus"
    mkdir -p "$corpus" "$work/$harness/artifacts"
    if [ -d "$data" ]; then
        # Small seeds keep each run fast; cap their size and count.
        # shellcheck disable=SC2086
        # (head closes the pipe early: that is not a failure)
        { find "$data" \( ${seeds[$harness]} \) -size -200k -type f 2>/dev/null || true; } | head -40 | while read -r f; do
            cp "$f" "$corpus/$(basename "$f")"
        done || true
    fi
    regressions="$here/regressions/$harness"
    if [ -d "$regressions" ] && [ -n "$(ls -A "$regressions")" ]; then
        echo "== $harness: replaying kept crash inputs"
        "$binary" "$regressions"/* || status=1
    fi
    echo "== $harness: fuzzing for ${seconds}s"
    if ! "$binary" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=262144 \
            -artifact_prefix="$work/$harness/artifacts/" "$corpus" 2>"$work/$harness/log.txt"; then
        echo "!! $harness found a crash; see $work/$harness/log.txt and artifacts/"
        tail -40 "$work/$harness/log.txt"
        status=1
    else
        grep -E '^(#[0-9]+.*DONE|Done)' "$work/$harness/log.txt" | tail -1 || true
    fi
done
exit $status
