#!/usr/bin/env python3
# SPDX-FileCopyrightText: 2026 MotionDex developers
# SPDX-License-Identifier: MIT
"""Markdown tables of docs/make-search-results.sh's eval rows (docs/results/search/*.json).

Usage: docs/search-tables.py DIR
"""
import json
import os
import sys

NORMS = ("none", "channels", "centred", "centred-scaled")
SETS = (("auslan", "Auslan (glove, 22 channels)"), ("hugadb", "HuGaDB (gait sensors, 38 channels, 128-frame windows)"),
        ("bandai", "Bandai-Namco (body capture, BVH positions)"), ("hdm05", "HDM05 (body capture, ASF/AMC positions)"))


def row(d, name):
    path = os.path.join(d, name + ".json")
    if not os.path.exists(path):
        return None
    rows = json.load(open(path))
    return rows[0] if rows else None


def pct(x):
    return "—" if x is None else f"{100 * x:.1f}"


def tune_rows(d, key, norm):
    if key == "auslan":
        return [row(d, f"norm-tune-auslan{s}-{norm}") for s in range(1, 6)]
    return [row(d, f"norm-tune-{key}-{norm}")]


def mean_top1(rows):
    rows = [r for r in rows if r]
    if not rows:
        return None
    return sum(r["top1_label_accuracy"] for r in rows) / len(rows)


def normalisation(d):
    print("| data set | split | queries | " + " | ".join(NORMS) + " |")
    print("|---|---|---:|" + "---:|" * len(NORMS))
    for key, title in SETS:
        for split in ("tune", "report"):
            if split == "tune":
                cells = [mean_top1(tune_rows(d, key, n)) for n in NORMS]
                rows = [r for r in tune_rows(d, key, "centred") if r]
                what = "tuning (mean of 5 splits)" if key == "auslan" else "tuning"
            else:
                rows = [row(d, f"norm-report-{key}-centred")]
                cells = [mean_top1([row(d, f"norm-report-{key}-{n}")]) for n in NORMS]
                what = "**report**"
            queries = sum(r["queries"] for r in rows if r)
            print(f"| {title} | {what} | {queries} | " + " | ".join(pct(c) for c in cells) + " |")


def verdict(d):
    # The application's answer is the one after the DTW second opinion (dtw_rerank, the library's
    # 5); its verdict is judged on the label that comes first. Ψ's own top-1 stands beside it.
    print("| run | queries (enrolled / unknown) | top-1, Ψ | top-1, the application (DTW reorders Ψ's 5 best) | "
          "match, right label | match, wrong label | unknown accepted | uncertain | calibration |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---|")
    for name, what in (("verdict-report-auslan", "session 6 vs library 1–5"),
                       ("verdict-report-auslan-exclude10", "the same, 10 labels left out of the library")):
        r = row(d, name)
        if not r:
            continue
        shown = "_dtw_rerank" if r.get("dtw_rerank", 0) > 0 else ""
        print(f"| {what} | {r['enrolled_queries']} / {r['unknown_queries']} | {pct(r['top1_label_accuracy'])} | "
              f"{pct(r['top1_label_accuracy' + shown]) if shown else '—'} | "
              f"{pct(r['verdict_accepted_correct' + shown])} | {pct(r['verdict_accepted_wrong' + shown])} | "
              f"{pct(r['verdict_false_accept' + shown]) if r['unknown_queries'] else '—'} | "
              f"{pct(r['verdict_uncertain' + shown])} | "
              f"{r['verdict_score']}, FAR {r['verdict_far']}, {r['calibration_group']} groups |")


def search(d):
    print("| library | takes | search | top-k = full scan | Ψ-scored share | query µs | full scan µs | "
          "speed-up | top-1 |")
    print("|---|---:|---|---:|---:|---:|---:|---:|---:|")
    for key, title in SETS[:3]:
        for mode in ("exact", "tree", "scan"):
            r = row(d, f"search-{key}-{mode}")
            if not r:
                continue
            speed = r["full_scan_query_us"] / r["query_us"] if r["query_us"] else 0
            print(f"| {title.split(' (')[0]} | {r['takes']} | {mode} | {r['topk_equal_full_scan']:.3f} | "
                  f"{pct(r['psi_evaluated_fraction'])}% | {r['query_us']:.0f} | {r['full_scan_query_us']:.0f} | "
                  f"{speed:.1f}× | {pct(r['top1_label_accuracy'])} |")


def main(d):
    print("#### Top-1 label accuracy (%) by input normalisation\n")
    normalisation(d)
    print("\n#### Verdict on held-out Auslan (%)\n")
    verdict(d)
    print("\n#### Search modes on the report splits (top-10, one run each)\n")
    search(d)


if __name__ == "__main__":
    main(sys.argv[1])
