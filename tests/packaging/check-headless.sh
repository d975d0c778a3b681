#!/usr/bin/env bash
# SPDX-FileCopyrightText: 2026 MotionDex developers
# SPDX-License-Identifier: MIT
# PROGRAM --version prints "<name> VERSION" and PROGRAM --help a usage, both
# with exit status 0, without a display.
#   tests/packaging/check-headless.sh PROGRAM VERSION
set -euo pipefail
program=${1:?usage: check-headless.sh PROGRAM VERSION}
version=${2:?usage: check-headless.sh PROGRAM VERSION}
for var in DISPLAY WAYLAND_DISPLAY QT_QPA_PLATFORM; do
    [ -z "${!var:-}" ] || { echo "FAIL: $var is set ('${!var}'): this test needs no display"; exit 1; }
done
out=$("$program" --version) || { echo "FAIL: $program --version: exit status $?"; exit 1; }
echo "$out"
echo "$out" | head -1 | grep -Eq "^(MotionDex|motiondex-cli) ${version//./\\.}$" ||
    { echo "FAIL: $program --version does not print the version $version"; exit 1; }
out=$("$program" --help) || { echo "FAIL: $program --help: exit status $?"; exit 1; }
echo "$out" | grep -q "^Usage: " || { echo "FAIL: $program --help prints no usage"; exit 1; }
echo "$program: --version and --help without a display"
