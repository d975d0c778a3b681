#!/usr/bin/env bash
# SPDX-FileCopyrightText: 2026 MotionDex developers
# SPDX-License-Identifier: MIT
# Installs what is missing, builds MotionDex and starts the desktop application.
# On first start it opens its generated demo library (synthetic glove gestures)
# with demo takes to replay, so replay -> live matching works at once.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"

bash packaging/install-deps.sh
cmake --preset default
cmake --build --preset default

app=build/app/gui/motiondex
if [ ! -x "$app" ]; then
    echo "the desktop application was not built; starting the command-line tool instead" >&2
    exec build/app/cli/motiondex-cli --help
fi
if [ -z "${DISPLAY:-}" ] && [ -z "${WAYLAND_DISPLAY:-}" ]; then
    echo "no display: starting MotionDex under Xvfb (xvfb-run); use a desktop session to see the window" >&2
    exec xvfb-run -a "$app" "$@"
fi
exec "$app" "$@"
