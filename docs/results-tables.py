#!/usr/bin/env python3
# SPDX-FileCopyrightText: 2026 MotionDex developers
# SPDX-License-Identifier: MIT
"""Turns the JSON rows docs/make-results.sh wrote into markdown tables (stdout)
or, with --dat, into the .dat files docs/results.gp plots."""
import json
import statistics
import sys
from pathlib import Path

out = Path(sys.argv[1])
rows = {p.stem: json.loads(p.read_text()) for p in out.glob("*.json")}
pct = lambda v: f"{100 * v:.1f}"


def by(name, key):
    return {r[key]: r for r in rows[name]}


def sessions(suffix):
    return [rows[f"session{s}-{suffix}"] for s in range(1, 7) if f"session{s}-{suffix}" in rows]


def session_mean(suffix, key, index):
    values = [runs[index][key] for runs in sessions(suffix)]
    return statistics.mean(values), min(values), max(values)


if "--dat" in sys.argv:
    with open(out / "fig6.dat", "w") as f:
        f.write("# levels auslan sessions hdm05 bandai hugadb (pruning %)\n")
        for i, r in enumerate(rows["auslan-levels"]):
            vals = [r["pruning_rate"], session_mean("levels", "pruning_rate", i)[0]]
            vals += [rows[n][i]["pruning_rate"] for n in ("hdm05-levels", "bandai-levels", "hugadb-levels")]
            f.write(f"{r['levels']} " + " ".join(pct(v) for v in vals) + "\n")
    for name in ("auslan-epsilon", "auslan-epsilon-q90", "auslan-epsilon-q50", "bandai-epsilon", "bandai-epsilon-q90",
                 "hdm05-epsilon", "hugadb-epsilon"):
        with open(out / f"{name}.dat", "w") as f:
            f.write("# epsilon pruning recall\n")
            for r in rows[name]:
                f.write(f"{r['epsilon']} {pct(r['pruning_rate'])} {pct(r['recall'])}\n")
    with open(out / "sessions-epsilon.dat", "w") as f:
        f.write("# epsilon pruning recall (mean of the six sessions; largest spread, then q=0.9)\n")
        for i, r in enumerate(rows["session1-epsilon"]):
            m = [session_mean(s, k, i)[0] for s in ("epsilon", "epsilon-q90") for k in ("pruning_rate", "recall")]
            f.write(f"{r['epsilon']} " + " ".join(pct(v) for v in m) + "\n")
    sys.exit(0)

print("### Pruning at full recall against tree levels (the paper's Figure 6)\n")
print("Pruning rate % (recall %). Auslan ε = 1.0; the motion-capture sets ε = 0.8, as in the paper's figure. "
      "δ = the largest same-label spread.\n")
print("| levels | Auslan, 1,710 takes | Auslan, one session (mean, min–max) | HDM05 | Bandai-Namco | HuGaDB windows |")
print("|---:|---:|---:|---:|---:|---:|")
for i, r in enumerate(rows["auslan-levels"]):
    mean, lo, hi = session_mean("levels", "pruning_rate", i)
    cells = [f"{pct(r['pruning_rate'])} ({pct(r['recall'])})", f"{pct(mean)} ({pct(lo)}–{pct(hi)})"]
    cells += [f"{pct(rows[n][i]['pruning_rate'])} ({pct(rows[n][i]['recall'])})"
              for n in ("hdm05-levels", "bandai-levels", "hugadb-levels")]
    print(f"| {r['levels']} | " + " | ".join(cells) + " |")

print("\n### Pruning and recall against ε at 7 levels (the paper's Figure 7)\n")
print("Pruning % / recall %.\n")
cols = [("Auslan δ max", "auslan-epsilon"), ("Auslan δ q0.9", "auslan-epsilon-q90"), ("Auslan δ q0.5", "auslan-epsilon-q50"),
        ("Bandai δ max", "bandai-epsilon"), ("Bandai δ q0.9", "bandai-epsilon-q90"), ("HDM05 δ max", "hdm05-epsilon"),
        ("HuGaDB δ max", "hugadb-epsilon")]
print("| ε | sessions δ max | sessions δ q0.9 | " + " | ".join(c for c, _ in cols) + " |")
print("|---:|" + "---:|" * (len(cols) + 2))
for i, r in enumerate(rows["auslan-epsilon"]):
    cells = []
    for suffix in ("epsilon", "epsilon-q90"):
        p, r_ = session_mean(suffix, "pruning_rate", i)[0], session_mean(suffix, "recall", i)[0]
        cells.append(f"{pct(p)} / {pct(r_)}")
    cells += [f"{pct(rows[n][i]['pruning_rate'])} / {pct(rows[n][i]['recall'])}" for _, n in cols]
    print(f"| {r['epsilon']:.1f} | " + " | ".join(cells) + " |")

print("\n### What Psi ranks among the survivors (9 levels; ε = 1.0 Auslan, 0.8 motion capture; δ max)\n")
print("| library | takes | labels | pruning % | mean candidates | top-1 over candidates % | top-1 full scan % "
      "| full-scan top-1 kept % | search µs | insert µs | features µs |")
print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
def nine(name):
    return next(r for r in rows[name] if r["levels"] == 9)
table = [("Auslan, all sessions", nine("auslan-levels"))]
table += [(f"Auslan tctodd{s}", nine(f"session{s}-levels")) for s in range(1, 7)]
table += [("HDM05 (class = folder)", nine("hdm05-levels")), ("Bandai-Namco (content+style)", nine("bandai-levels")),
          ("HuGaDB 128-frame windows (participant)", nine("hugadb-levels"))]
for name, r in table:
    print(f"| {name} | {r['takes']} | {r['labels']} | {pct(r['pruning_rate'])} | {r['mean_candidates']:.1f} | "
          f"{pct(r['top1_indexed'])} | {pct(r['top1_full_scan'])} | {pct(r['full_scan_top1_kept'])} | "
          f"{r['search_us']:.3f} | {r['insert_us']:.1f} | {r['features_us']:.1f} |")

print("\n### One Auslan session held out (9 levels): the other five are the library, this one queries\n")
print("Pruning % / recall % / Psi top-1 over the candidates %. The library (1,425 takes) alone gives Z, the ranges and δ.\n")
print("| held-out session | δ max, ε 1.0 | δ max, ε 0.8 | δ q0.5, ε 1.2 | δ q0.5, ε 1.0 |")
print("|---|---:|---:|---:|---:|")
for s_ in range(1, 7):
    if f"holdout{s_}" not in rows:
        continue
    cells = [f"{pct(r['pruning_rate'])} / {pct(r['recall'])} / {pct(r['top1_indexed'])}"
             for r in rows[f"holdout{s_}"] + rows[f"holdout{s_}-q50"]]
    print(f"| tctodd{s_} | " + " | ".join(cells) + " |")

print("\n### Channel standardisation (an extension; 9 levels, ε = 1.0, δ max)\n")
print("| library | top-1 full scan, raw % | top-1 full scan, standardised % | pruning raw % | pruning standardised % |")
print("|---|---:|---:|---:|---:|")
pairs = [("Auslan, all sessions", nine("auslan-levels"), rows["auslan-channels"][0])]
pairs += [(f"Auslan tctodd{s}", nine(f"session{s}-levels"), rows[f"session{s}-channels"][0]) for s in range(1, 7)]
for name, raw, std in pairs:
    print(f"| {name} | {pct(raw['top1_full_scan'])} | {pct(std['top1_full_scan'])} | {pct(raw['pruning_rate'])} | "
          f"{pct(std['pruning_rate'])} |")

print("\n### Benchmark (`motiondex-cli bench`, one run)\n")
print("| library | takes | tree search ns | insert µs/take | features µs/take | top-k query µs | full Psi scan µs | "
      "speed-up | mean candidates | index bytes/take | node levels |")
print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
for r in rows["bench"]:
    print(f"| {r['library']} | {r['library_takes']} | {r['search_ns_per_query']:.0f} | {r['insert_us_per_take']:.1f} | "
          f"{r['features_us_per_take']:.1f} | {r['topk_query_us']:.1f} | {r['full_scan_query_us']:.1f} | "
          f"{r['topk_speedup']:.1f}× | {r['mean_candidates']:.1f} | {r['index_bytes_per_take']:.0f} | "
          f"{r['materialised_levels']}/{r['levels']} |")

print("\n### Load throughput per reader (`motiondex-cli bench --formats`)\n")
print("| format | files | MB | frames | MB/s | frames/s |")
print("|---|---:|---:|---:|---:|---:|")
for r in rows.get("formats", []):
    print(f"| {r['format']} | {r['files']} | {r['bytes'] / 1e6:.1f} | {int(r['frames'])} | {r['mb_per_s']:.1f} | "
          f"{r['frames_per_s']:.0f} |")

if "gui-bench" in rows:
    g = rows["gui-bench"]
    print("\n### Desktop application (`motiondex --benchmark`, offscreen, one run)\n")
    print(f"Library of {g['takes']} synthetic takes, a 100 Hz 22-channel replay stream.\n")
    print("| measure | result | target |")
    print("|---|---:|---:|")
    targets = {"longest GUI gap during bulk enroll": "< 16 ms", "longest GUI gap during single enrolls": "< 16 ms",
               "longest GUI gap during rebuild": "< 16 ms", "longest GUI gap while streaming": "< 16 ms",
               "ranking updates per second": "≥ 20", "last sample -> ranking, worst": "< 50 ms",
               "start-up to usable window": "< 1,000 ms", "longest GUI gap during 3-D playback": "< 16 ms",
               "3-D frames shown per second": "≥ 0.9 × min(rate, 60)",
               "practice attempts cut by motion (of 3)": "3", "attempt cut -> verdict shown, worst": "< 100 ms"}
    for key, value in g.items():
        if key in ("takes", "allGoalsMet"):
            continue
        if key.startswith("3-D playback speed"):
            targets[key] = "1 ± 0.05"
        unit = "" if "per second" in key or "(of" in key else "×" if "speed" in key else " ms"
        print(f"| {key} | {value:.1f}{unit} | {targets.get(key, '')} |")
