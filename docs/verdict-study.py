#!/usr/bin/env python3
# SPDX-FileCopyrightText: 2026 MotionDex developers
# SPDX-License-Identifier: MIT
"""Chooses the verdict's score and false-accept rate on tuning data only.

Reads the label scores `motiondex-cli eval --dump-label-scores` wrote for
tuning splits (a library of some Auslan sessions, another session querying,
ten labels left out of the library) and, for each score and each calibrated
false-accept rate, calibrates as the index does (VerdictCalibration::fit with
pooled thresholds: every library take left out with its group; a wrong answer
is a best match of another label, or the best match once the take's own
label is left out as well) and counts what the held-out queries get.

Usage: docs/verdict-study.py DUMP.jsonl...   (prints a markdown table)
"""
import json
import math
import sys

SCORES = ("psi", "margin", "ratio")
RATES = (0.01, 0.03, 0.05, 0.10, 0.15, 0.20, 0.30)


def evidence(best, drop=None):
    ranked = [b for b in best if b[0] != drop]
    if not ranked:
        return None
    return ranked[0][0], ranked[0][1], ranked[1][1] if len(ranked) > 1 else 0.0


def score(kind, e):
    _, psi, other = e
    if kind == "psi":
        return psi
    if kind == "margin":
        return psi - other
    return max(1.0 - other, 0.0) / max(1.0 - psi, 1e-6)


def threshold(wrong, rate):
    wrong = sorted(wrong)
    allowed = int(math.floor(rate * len(wrong)))
    if allowed >= len(wrong):
        return wrong[0]
    return math.nextafter(wrong[len(wrong) - allowed - 1], math.inf)


def split(path, kind, rate):
    rows = [json.loads(line) for line in open(path)]
    library = [r for r in rows if r["library_take"]]
    queries = [r for r in rows if not r["library_take"]]
    wrong = []
    for r in library:
        e = evidence(r["best"])
        if e and e[0] != r["label"]:
            wrong.append(score(kind, e))
        u = evidence(r["best"], drop=r["label"])
        if u:
            wrong.append(score(kind, u))
    t = threshold(wrong, rate)
    right = bad = false_accept = enrolled = unknown = 0
    for r in queries:
        e = evidence(r["best"])
        accepted = e is not None and score(kind, e) >= t
        if r["enrolled"]:
            enrolled += 1
            right += accepted and e[0] == r["label"]
            bad += accepted and e[0] != r["label"]
        else:
            unknown += 1
            false_accept += accepted
    return right / enrolled, bad / enrolled, false_accept / max(unknown, 1)


def main(paths):
    print("| score | calibrated false-accept rate | match, right label % | match, wrong label % | "
          "unknown labels accepted % |")
    print("|---|---:|---:|---:|---:|")
    for kind in SCORES:
        for rate in RATES:
            runs = [split(p, kind, rate) for p in paths]
            mean = [100 * sum(r[i] for r in runs) / len(runs) for i in range(3)]
            print(f"| {kind} | {100 * rate:.0f}% | {mean[0]:.1f} | {mean[1]:.2f} | {mean[2]:.1f} |")


if __name__ == "__main__":
    main(sys.argv[1:])
