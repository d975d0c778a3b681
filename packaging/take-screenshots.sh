#!/bin/sh
# SPDX-FileCopyrightText: 2026 MotionDex developers
# SPDX-License-Identifier: MIT
# Screenshots of each main view for docs/screenshots/, taken offscreen with
# QWidget::grab() by the application itself (--screenshots), on a freshly
# generated demo library so that the pictures do not depend on a user's data.
# Usage: packaging/take-screenshots.sh [build-dir] [output-dir]
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-"$here/build"}
out=${2:-"$here/docs/screenshots"}
mkdir -p "$out"
QT_QPA_PLATFORM=offscreen XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-/tmp} "$build/app/gui/motiondex" --screenshots "$out"
rm -f "$out/.screenshot-library.motiondex"
ls -l "$out"/*.png
