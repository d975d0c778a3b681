#!/usr/bin/env bash
# SPDX-FileCopyrightText: 2026 MotionDex developers
# SPDX-License-Identifier: MIT
# Cutting a student's attempts from a live stream by motion (core/motion_segmenter.h;
# docs/results.md, "Cutting attempts from a stream"). Each Auslan session's 285
# signs are joined into one stream with 1 s pauses (the hands move slowly to
# where the next sign begins, with sensor noise), and the segmenter's cuts are
# scored against the signs' own bounds.
#   Tuning, sessions 1-5: the onset and offset speeds (each session swept in its
#   own spread), then the lead and tail kept and the shortest attempt, on
#   session 5 graded against a library of sessions 1-4.
#   Report, session 6 (held out): cut with the chosen defaults in the spread of
#   a library of sessions 1-5 and graded against it, beside its whole files.
# Usage: docs/segment-study.sh [build-dir] [out-dir]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
out=${2:-$root/docs/results}
data=${MOTIONDEX_SHARED_DATA:-$root/../shared/data}/auslan-hq
cli=$build/app/cli/motiondex-cli
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

{
    echo "== tuning: onset/offset sweep per session (1-5)"
    for s in 1 2 3 4 5; do
        "$cli" segment "$data"/tctodd$s/*.tsd --sweep --json "$work/sweep$s.json"
    done
    echo "== tuning: lead and tail, session 5 against a library of sessions 1-4"
    "$cli" library create "$work/s14.motiondex" >/dev/null
    "$cli" library import "$work/s14.motiondex" "$data"/tctodd[1-4] --alias her=his_hers >/dev/null
    for lead_tail in "0 0" "0.1 0" "0.2 0" "0.3 0" "0 0.25" "0.05 0.25" "0.1 0.25" "0.2 0.25" "0.3 0.25"; do
        set -- $lead_tail
        echo "-- lead $1 s, tail $2 s"
        "$cli" segment "$data"/tctodd5/*.tsd --library "$work/s14.motiondex" --lead "$1" --tail "$2"
    done
    echo "== tuning: the shortest attempt (seconds of motion), session 5 against sessions 1-4"
    for minimum in 0.1 0.15 0.2 0.3; do
        echo "-- minimum $minimum s"
        "$cli" segment "$data"/tctodd5/*.tsd --library "$work/s14.motiondex" --minimum "$minimum"
    done
} >"$out/segment-tuning.txt"

"$cli" library create "$work/s15.motiondex" >/dev/null
"$cli" library import "$work/s15.motiondex" "$data"/tctodd[1-5] --alias her=his_hers >/dev/null
"$cli" segment "$data"/tctodd6/*.tsd --library "$work/s15.motiondex" --json "$out/segment-auslan6.json" \
    | tee "$out/segment-auslan6.txt"
