#!/usr/bin/env bash
# SPDX-FileCopyrightText: 2026 MotionDex developers
# SPDX-License-Identifier: MIT
# Validates the desktop-integration sources in packaging/: the AppStream
# metainfo (appstreamcli), the desktop entry (desktop-file-validate) and the
# MIME types (xmllint, then update-mime-database into a scratch database), and
# checks that they agree with each other and with the readers in core/readers/.
# The package itself is checked by lintian in run-tests.sh's package phase.
#
#   tests/packaging/check-metadata.sh SOURCE_DIR
#
# Exit 0 passed, 1 failed, 77 skipped (a tool is missing; under CI=true a
# missing tool fails instead, as missing shared data does in the QTest suites).
set -euo pipefail
src=${1:?usage: check-metadata.sh SOURCE_DIR}
pkg="$src/packaging"
metainfo="$pkg/io.github.motiondex.MotionDex.metainfo.xml"
desktop="$pkg/motiondex.desktop"
mime="$pkg/motiondex-mime.xml"
system_mime=/usr/share/mime/packages/freedesktop.org.xml

missing=()
for tool in appstreamcli desktop-file-validate xmllint update-mime-database; do
    command -v "$tool" >/dev/null || missing+=("$tool")
done
[ -f "$system_mime" ] || missing+=("$system_mime (shared-mime-info)")
if ((${#missing[@]})); then
    if [ "${CI:-}" = "true" ]; then
        echo "FAIL: missing under CI: ${missing[*]} (packaging/install-deps.sh installs them)"
        exit 1
    fi
    echo "SKIP: not installed: ${missing[*]} (packaging/install-deps.sh installs them)"
    exit 77
fi

failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT

# No network here or in CI: --no-net skips the check that the screenshot
# URLs answer. Warnings and errors fail (appstreamcli's exit status).
echo "--- appstreamcli validate --no-net $(basename "$metainfo")"
appstreamcli validate --no-net "$metainfo" || fail "appstreamcli validate"

# desktop-file-validate exits 0 on hints; any output at all fails here so that
# a hint is looked at, not ignored.
echo "--- desktop-file-validate $(basename "$desktop")"
out=$(desktop-file-validate "$desktop" 2>&1) || fail "desktop-file-validate: exit status"
[ -z "$out" ] || fail "desktop-file-validate: $out"

echo "--- xmllint and update-mime-database on $(basename "$mime")"
xmllint --noout "$mime" || fail "xmllint: not well-formed"
mkdir -p "$scratch/mime/packages"
cp "$system_mime" "$mime" "$scratch/mime/packages/"
# update-mime-database reports bad entries on stderr and still exits 0 (with
# the scratch folder as XDG_DATA_DIRS it does not also warn that it is unused).
err=$(XDG_DATA_HOME="$scratch" XDG_DATA_DIRS="$scratch" update-mime-database "$scratch/mime" 2>&1 >/dev/null) || fail "update-mime-database: exit status"
[ -z "$err" ] || fail "update-mime-database: $err"
globs="$scratch/mime/globs2"   # lines weight:type:pattern
known_types="$scratch/mime/types"

# Every type the desktop entry declares exists (ours or shared-mime-info's).
declared=$(sed -n 's/^MimeType=//p' "$desktop" | tr ';' '\n' | sed '/^$/d')
[ -n "$declared" ] || fail "motiondex.desktop declares no MimeType"
for type in $declared; do
    grep -qxF "$type" "$known_types" || fail "motiondex.desktop: MimeType $type is not defined"
done
# Every type our XML defines is one the desktop entry opens.
for type in $(sed -n 's/.*<mime-type type="\([^"]*\)".*/\1/p' "$mime"); do
    grep -qxF "$type" <<<"$declared" || fail "$type (motiondex-mime.xml) is missing from motiondex.desktop's MimeType"
done
# Each reader's extensions map to a declared type. Not .txt (text/plain: every
# text file would offer MotionDex), .tsd (the Auslan data set's own suffix) or
# .asf (Microsoft's Advanced Systems Format has it; .amc opens ASF/AMC).
exts=$(grep -ho 'extensions() const override { return {[^}]*}' "$src"/core/readers/*.h | grep -o '"\.[a-z0-9]*"' | tr -d '".')
[ -n "$exts" ] || fail "no reader extensions found in core/readers/*.h"
for ext in $exts; do
    case "$ext" in txt | tsd | asf) continue ;; esac
    type=$(awk -F: -v p="*.$ext" '$3 == p { print $2; exit }' "$globs")
    if [ -z "$type" ]; then
        fail ".$ext (core/readers) has no MIME type"
    elif ! grep -qxF "$type" <<<"$declared"; then
        fail ".$ext is $type, which motiondex.desktop does not declare"
    fi
done
# The library suffix, and the metainfo's references.
[ "$(awk -F: '$3 == "*.motiondex" { print $2 }' "$globs")" = application/x-motiondex-library ] ||
    fail "*.motiondex is not application/x-motiondex-library"
grep -q '<launchable type="desktop-id">motiondex.desktop</launchable>' "$metainfo" ||
    fail "the metainfo does not launch motiondex.desktop"
# appstreamcli accepts a component without an age rating; software centres
# then show the application as unrated.
grep -q '<content_rating type="oars-1.1"' "$metainfo" || fail "the metainfo has no OARS content_rating"
for shot in $(grep -o 'docs/screenshots/[^<]*' "$metainfo"); do
    [ -f "$src/$shot" ] || fail "the metainfo shows $shot, which is not in the repository"
done

if [ "$failures" -ne 0 ]; then
    echo "packaging metadata: $failures failure(s)"
    exit 1
fi
echo "packaging metadata: all checks passed"
