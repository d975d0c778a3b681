#!/usr/bin/env bash
# SPDX-FileCopyrightText: 2026 MotionDex developers
# SPDX-License-Identifier: MIT
# Builds the Debian package. Its path is the only line on stdout (the build
# talks on stderr), so deb=$(packaging/build-deb.sh) works.
#
#   packaging/build-deb.sh [BUILD_DIR]
#
# Without BUILD_DIR: a Release build of its own in build-deb/ (no test suites;
# incremental when build-deb/ exists, CLEAN=1 starts it afresh). With
# BUILD_DIR: an existing configured build is packaged as it is (its build type
# and flags; run-tests.sh passes build/ so that CI does not compile everything
# twice). Either way the installed executables are stripped (CPack), the
# manual pages are required (help2man), and dpkg-shlibdeps computes the
# library dependencies. Needs packaging/install-deps.sh's packages.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"

if [ $# -ge 1 ]; then
    build=$(cd "$1" && pwd)
    [ -f "$build/CMakeCache.txt" ] || { echo "build-deb: $build is not a configured build" >&2; exit 2; }
    # Only switch the manual pages on; everything else stays as configured.
    cmake -S "$root" -B "$build" -DMOTIONDEX_MAN_PAGES=ON >&2
else
    build="$root/build-deb"
    [ "${CLEAN:-0}" = "1" ] && rm -rf "$build"
    cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DMOTIONDEX_BUILD_TESTS=OFF \
        -DMOTIONDEX_WERROR="$([ "${CI:-}" = "true" ] && echo ON || echo OFF)" -DMOTIONDEX_MAN_PAGES=ON >&2
fi
cmake --build "$build" >&2

out="$build/deb"
rm -rf "$out"
mkdir -p "$out"
# Files 0644 and directories 0755 in the package whatever the umask here.
(umask 022 && cpack -G DEB --config "$build/CPackConfig.cmake" -B "$out" >&2)
deb=$(ls "$out"/motiondex_*.deb)
[ "$(echo "$deb" | wc -l)" -eq 1 ] || { echo "build-deb: expected one package in $out, found: $deb" >&2; exit 1; }
echo "$deb"
