#!/usr/bin/env bash
# SPDX-FileCopyrightText: 2026 MotionDex developers
# SPDX-License-Identifier: MIT
# The therapist's comparison in windows, on HuGaDB (docs/results.md, "Comparing
# a new walk"): a library of five participants' earlier walks (the library of
# tests/cli_compare); each participant in turn is the patient, and every walk
# not in the library is compared in 128-frame windows every 64 frames with the
# patient's references: the patient's own new walks (should match), the other
# library participants' new walks and the walks of six participants the library
# has never seen (should not). The windows' thresholds come from the library
# alone (core/window_calibration.h) at the false-accept rate chosen on Auslan
# sessions 1-5 (docs/verdict.md). Which wrong windows calibrate them was chosen
# on the unseen participants' first walks (_00, "unseen, tuning"); their other
# 16 walks ("unseen, report") were not looked at for it.
# With `cycles` the walks are cut into gait cycles instead (compare --cycles),
# their thresholds calibrated on the library's cycles the same way.
# Usage: docs/compare-study.sh [build-dir] [out.json] [windows|cycles]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
cut=${3:-windows}
case $cut in
windows) cutArgs=(--window 128 --hop 64) ;;
cycles) cutArgs=(--cycles) ;;
*) echo "usage: $0 [build-dir] [out.json] [windows|cycles]" >&2; exit 2 ;;
esac
json=${2:-$root/docs/results/compare-$cut.json}
data=${MOTIONDEX_SHARED_DATA:-$root/../shared/data}/hugadb
cli=$build/app/cli/motiondex-cli
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

walk() { echo "$data/HuGaDB_v1_walking_$1.txt"; }
library=$work/gait.motiondex
"$cli" library create "$library" >/dev/null
refs=()
for t in 01_00 01_01 01_02 04_00 04_01 04_02 04_03 06_00 06_01 06_02 09_00 09_01 09_02 12_00 12_01 12_02; do
    refs+=("$(walk $t)")
done
"$cli" library import "$library" "${refs[@]}" >/dev/null
# 06_04 is byte-identical to 06_06, and 04_05 is shorter than a window: left out.
new=(01_03 04_04 06_06 09_03 09_04 12_03 12_04 12_05 12_06)
tuning=(03_00 05_00 07_00 08_00 10_00 11_00)
report=(03_01 05_01 05_02 05_03 07_01 07_02 07_03 07_04 08_01 08_02 10_01 10_02 10_03 11_01 11_02 11_03)
for patient in 01 04 06 09 12; do
    for w in "${new[@]}" "${tuning[@]}" "${report[@]}"; do
        "$cli" compare "$library" "$(walk "$w")" --reference-label "HuGaDB_v1_walking_$patient" \
            "${cutArgs[@]}" --csv "$work/p.csv" --json "$work/$patient-$w.json" >/dev/null
    done
done
python3 - "$work" "$json" "${tuning[*]}" <<'PY'
import json, pathlib, sys
work, out, tuning = pathlib.Path(sys.argv[1]), sys.argv[2], set(sys.argv[3].split())
library = {"01", "04", "06", "09", "12"}
kinds = ["own", "other", "unseen_tuning", "unseen_report"]
rows = {}
for f in sorted(work.glob("*-*.json")):
    patient, walk = f.stem.split("-")
    j = json.loads(f.read_text())
    verdicts = [w["verdict"] for w in j["windows"]]
    person = walk.split("_")[0]
    kind = ("own" if person == patient else "other" if person in library
            else "unseen_tuning" if walk in tuning else "unseen_report")
    r = rows.setdefault(patient, {k: [0, 0] for k in kinds})
    r["calibration"] = j.get("window_calibration")
    r[kind][0] += verdicts.count("match")
    r[kind][1] += len(verdicts)
def cell(a):
    return f"{a[0]:,} / {a[1]:,} ({100 * a[0] / a[1]:.1f}%)" if a[1] else "–"
print("| patient | own new walks | other library participants' new walks | unseen participants, tuning | unseen participants, report | threshold | references' own pieces |")
print("|---|---:|---:|---:|---:|---:|---:|")
total = {k: [0, 0] for k in kinds}
for p, r in sorted(rows.items()):
    c = r["calibration"] or {}
    for k in kinds:
        total[k][0] += r[k][0]; total[k][1] += r[k][1]
    ref = [c.get("reference_windows_accepted", 0), c.get("reference_windows", 0)]
    print(f"| {p} | " + " | ".join(cell(r[k]) for k in kinds) + f" | {c.get('match_threshold', float('nan')):.3f} | {cell(ref)} |")
print("| all | " + " | ".join(cell(total[k]) for k in kinds) + " | | |")
pathlib.Path(out).parent.mkdir(parents=True, exist_ok=True)
pathlib.Path(out).write_text(json.dumps({"patients": rows, "total": total}, indent=1) + "\n")
PY
