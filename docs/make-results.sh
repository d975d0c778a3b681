#!/usr/bin/env bash
# SPDX-FileCopyrightText: 2026 MotionDex developers
# SPDX-License-Identifier: MIT
# Re-measures every figure in docs/results.md: runs motiondex-cli eval/bench on
# ../shared/data, writes docs/results/*.json, draws docs/results/*.png with
# gnuplot and prints the markdown tables (docs/results/tables.md).
# Usage: docs/make-results.sh [build-dir]      (build first: cmake --build --preset default)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
data=${MOTIONDEX_SHARED_DATA:-$root/../shared/data}
out=$root/docs/results
cli=$build/app/cli/motiondex-cli
mkdir -p "$out"
command -v gnuplot >/dev/null || { [ "$(id -u)" -eq 0 ] && apt-get install -y -q --no-install-recommends gnuplot-nox >/dev/null; }

auslan=(--alias her=his_hers)
levels=5,6,7,8,9,10,11,12
eps=1.5,1.2,1.0,0.9,0.8,0.7,0.6,0.5

# Section 6 is the paper's configuration: raw values and its one-path tree search
# (the application's defaults are centred input and exact search, docs/make-search-results.sh).
run() {
    local name=$1; shift
    local paper=(--search tree)
    [[ " $* " == *" --normalise "* ]] || paper+=(--normalise none)
    echo "== $name: motiondex-cli eval ${paper[*]} $*" >&2
    "$cli" eval "${paper[@]}" "$@" --json "$out/$name.json" >"$out/$name.txt"
}

# Figure 6 (pruning at full recall against levels) and Figure 7 (ε at 7 levels).
run auslan-levels  "$data/auslan-hq" "${auslan[@]}" --levels $levels --epsilon 1.0
run auslan-epsilon "$data/auslan-hq" "${auslan[@]}" --levels 7 --epsilon $eps
run auslan-epsilon-q90 "$data/auslan-hq" "${auslan[@]}" --levels 7 --epsilon $eps --delta quantile:0.9
run auslan-epsilon-q50 "$data/auslan-hq" "${auslan[@]}" --levels 7 --epsilon $eps --delta quantile:0.5
run auslan-channels "$data/auslan-hq" "${auslan[@]}" --levels 9 --epsilon 1.0 --normalise channels
for s in 1 2 3 4 5 6; do
    run "session$s-levels"  "$data/auslan-hq/tctodd$s" "${auslan[@]}" --levels $levels --epsilon 1.0
    run "session$s-epsilon" "$data/auslan-hq/tctodd$s" "${auslan[@]}" --levels 7 --epsilon $eps
    run "session$s-epsilon-q90" "$data/auslan-hq/tctodd$s" "${auslan[@]}" --levels 7 --epsilon $eps --delta quantile:0.9
    run "session$s-channels" "$data/auslan-hq/tctodd$s" "${auslan[@]}" --levels 9 --epsilon 1.0 --normalise channels
    # Held out: the other five sessions are the library (Z, ranges, δ); this one only queries.
    run "holdout$s" "$data/auslan-hq" "${auslan[@]}" --holdout tctodd$s --levels 9 --epsilon 1.0,0.8
    run "holdout$s-q50" "$data/auslan-hq" "${auslan[@]}" --holdout tctodd$s --levels 9 --epsilon 1.2,1.0 --delta quantile:0.5
done
run hdm05-levels  "$data/hdm05" --label-from folder --levels $levels --epsilon 0.8
run hdm05-epsilon "$data/hdm05" --label-from folder --levels 7 --epsilon $eps
run bandai-levels  "$data/bandai-namco-ds2" --levels $levels --epsilon 0.8
run bandai-epsilon "$data/bandai-namco-ds2" --levels 7 --epsilon $eps
run bandai-epsilon-q90 "$data/bandai-namco-ds2" --levels 7 --epsilon $eps --delta quantile:0.9
run hugadb-levels  "$data/hugadb" --window 128 --levels $levels --epsilon 0.8
run hugadb-epsilon "$data/hugadb" --window 128 --levels 7 --epsilon $eps

echo "== bench: motiondex-cli bench" >&2
"$cli" bench --json "$out/bench.json" --formats-json "$out/formats.json" >"$out/bench.txt"

echo "== GUI benchmark: motiondex --benchmark" >&2
QT_QPA_PLATFORM=offscreen "$build/app/gui/motiondex" --benchmark --json "$out/gui-bench.json" \
    --play "$data/hdm05/1/HDM_bd_depositFloorR_001_120.amc" >"$out/gui-bench.txt" 2>&1
echo "== devices benchmark" >&2
"$build/devices/motiondex-devices-bench" --json "$out/devices-bench.json" >"$out/devices-bench.txt"

python3 "$root/docs/results-tables.py" "$out" >"$out/tables.md"

if command -v gnuplot >/dev/null; then
    python3 "$root/docs/results-tables.py" "$out" --dat
    gnuplot -e "dir='$out'" "$root/docs/results.gp"
fi
echo "wrote $out" >&2

# Splice the fresh tables into docs/results.md between its markers.
python3 - "$root/docs/results.md" "$out/tables.md" <<'PY'
import re, sys
doc, tables = open(sys.argv[1]).read(), open(sys.argv[2]).read()
new = re.sub(r"(<!-- tables:begin -->\n).*?(<!-- tables:end -->)", lambda m: m.group(1) + tables + "\n" + m.group(2), doc, flags=re.S)
open(sys.argv[1], "w").write(new)
PY
