#!/usr/bin/env bash
# SPDX-FileCopyrightText: 2026 MotionDex developers
# SPDX-License-Identifier: MIT
# Re-measures the figures of docs/results.md's "Input normalisation, exact
# search and verdict" section (issue 9): every setting is chosen on a tuning
# split and reported on a split it was not chosen on.
#
#   data set      tuning split                         report split
#   Auslan        library = 4 of sessions 1-5,          library = sessions 1-5,
#                 queries = the fifth (5 splits)        queries = session 6
#   HuGaDB        participants 01-07: each one's        participants 08-12, the same
#                 first walk queries the others         way
#   Bandai-Namco  the raise-up-* classes, take 005      the run/walk* classes, take 005
#                 of every class queries                 of every class queries
#   HDM05         classes 1-5, performer dg queries     classes 6-11, performer dg queries
#
# Writes docs/results/search/*.json (eval rows) and *.txt (their tables), then
# prints the markdown tables (docs/search-tables.py) to docs/results/search/tables.md.
# Usage: docs/make-search-results.sh [build-dir]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
data=${MOTIONDEX_SHARED_DATA:-$root/../shared/data}
out=$root/docs/results/search
cli=$build/app/cli/motiondex-cli
mkdir -p "$out"

run() { local name=$1; shift; echo "== $name: motiondex-cli eval $*" >&2; "$cli" eval "$@" --json "$out/$name.json" >"$out/$name.txt"; }

auslan=("$data/auslan-hq" --alias her=his_hers)
hugadb=("$data/hugadb" --window 128 --hop 64 --holdout-match '_00\.txt$')
bandai=("$data/bandai-namco-ds2" --holdout-match '_005\.bvh$')
hdm05=("$data/hdm05" --label-from folder --holdout-match '/HDM_dg_')

# 1. Input normalisation: top-1 of each setting (exact search = the full scan's top-1).
for norm in none channels centred centred-scaled; do
    for s in 1 2 3 4 5; do
        run "norm-tune-auslan$s-$norm" "${auslan[@]}" --subset 'tctodd[1-5]/' --holdout "tctodd$s" --normalise $norm
    done
    run "norm-report-auslan-$norm" "${auslan[@]}" --holdout tctodd6 --normalise $norm
    run "norm-tune-hugadb-$norm" "${hugadb[@]}" --subset 'walking_0[1-7]_' --normalise $norm
    run "norm-report-hugadb-$norm" "${hugadb[@]}" --subset 'walking_(0[89]|1[0-2])_' --normalise $norm
    run "norm-tune-bandai-$norm" "${bandai[@]}" --subset '_raise-up-' --normalise $norm
    run "norm-report-bandai-$norm" "${bandai[@]}" --subset '_(run|walk)' --normalise $norm
    run "norm-tune-hdm05-$norm" "${hdm05[@]}" --subset '/hdm05/[1-5]/' --normalise $norm
    run "norm-report-hdm05-$norm" "${hdm05[@]}" --subset '/hdm05/([6-9]|1[01])/' --normalise $norm
done

# 2. The verdict on the held-out session, defaults (chosen on sessions 1-5: docs/verdict.md),
#    sessions never vouch for each other; and with 10 labels left out of the library.
run verdict-report-auslan "${auslan[@]}" --holdout tctodd6 --calibration-group folder
run verdict-report-auslan-exclude10 "${auslan[@]}" --holdout tctodd6 --calibration-group folder --exclude-labels 10

# 3. The three search modes side by side on each report split (timed, one run each).
for search in exact tree scan; do
    run "search-auslan-$search" "${auslan[@]}" --holdout tctodd6 --search $search
    run "search-hugadb-$search" "${hugadb[@]}" --subset 'walking_(0[89]|1[0-2])_' --search $search
    run "search-bandai-$search" "${bandai[@]}" --subset '_(run|walk)' --search $search
done

# 4. How many singular vectors the exact search bounds (speed only: every depth returns the
#    full scan's top-k), on the tuning splits; the default (6) was chosen from these.
for m in 1 2 3 6; do
    run "bound-tune-auslan-m$m" "${auslan[@]}" --subset 'tctodd[1-5]/' --holdout tctodd5 --bound-vectors $m
    run "bound-tune-hugadb-m$m" "${hugadb[@]}" --subset 'walking_0[1-7]_' --bound-vectors $m
done
# The same tuning participants cut every 8 frames (12,841 windows): a library large enough
# that the search, not the query's signature, is most of a query's time.
for m in 1 3 6; do
    run "bound-tune-hugadb-hop8-m$m" "$data/hugadb" --window 128 --hop 8 --holdout-match '_00\.txt$' \
        --subset 'walking_0[1-7]_' --bound-vectors $m
done

python3 "$root/docs/search-tables.py" "$out" >"$out/tables.md"
echo "wrote $out/tables.md" >&2

# Splice the tables into docs/results.md between its search markers.
python3 - "$root/docs/results.md" "$out/tables.md" <<'PY'
import re, sys
doc, tables = open(sys.argv[1]).read(), open(sys.argv[2]).read()
new = re.sub(r"(<!-- search:begin -->\n).*?(<!-- search:end -->)", lambda m: m.group(1) + tables + "\n" + m.group(2), doc, flags=re.S)
open(sys.argv[1], "w").write(new)
PY
