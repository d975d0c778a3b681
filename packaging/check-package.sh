#!/usr/bin/env bash
# SPDX-FileCopyrightText: 2026 MotionDex developers
# SPDX-License-Identifier: MIT
# run-tests.sh's package phase: build the Debian package, require lintian to
# be clean, install it, run what it installed, remove and purge it, and check
# that nothing of it is left.
#
#   packaging/check-package.sh [BUILD_DIR]   BUILD_DIR as for build-deb.sh
#                                            (none: its own Release build)
#
# Installing needs root. Not root and not CI: the install part is skipped with
# a message (the exit status is then 0 for build + lintian). Under CI=true
# nothing skips: not being root fails.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
ci=false
[ "${CI:-}" = "true" ] && ci=true

deb=$(bash packaging/build-deb.sh "$@")
echo "package: $deb"
dpkg-deb --info "$deb"
dpkg-deb --contents "$deb"

# Every tag lintian has for a binary package, informational ones shown too;
# any error or warning fails (--fail-on). Informational tags are reported, not
# fatal. Lintian's default profile (debian).
echo "--- lintian --info --display-info --fail-on error,warning $(basename "$deb")"
lintian --info --display-info --fail-on error,warning "$deb"
echo "lintian: no errors, no warnings"

if [ "$(id -u)" -ne 0 ]; then
    if $ci; then
        echo "check-package: CI=true but not root: cannot install the package" >&2
        exit 1
    fi
    echo "check-package: not root: skipping install, run and removal (run as root, or CI=true as root, to do them)"
    exit 0
fi

if dpkg-query -W -f='${Status}' motiondex 2>/dev/null | grep -q "install ok installed"; then
    echo "check-package: motiondex is already installed here; not replacing someone's installation" >&2
    exit 1
fi
scratch=$(mktemp -d)
# Whatever happens below, leave the machine without the package.
cleanup() {
    if dpkg-query -W motiondex >/dev/null 2>&1; then
        DEBIAN_FRONTEND=noninteractive apt-get purge -y -q motiondex >/dev/null 2>&1 || true
    fi
    rm -rf "$scratch"
}
trap cleanup EXIT

echo "--- apt-get install ./$(basename "$deb")"
DEBIAN_FRONTEND=noninteractive apt-get install -y -q "$deb"
# The files the package ships (not its directories: /usr/bin and the like are shared).
dpkg-deb --fsys-tarfile "$deb" | tar -t | sed -n 's|^\./|/|p' | grep -v '/$' >"$scratch/files"
while read -r f; do
    [ -e "$f" ] || { echo "check-package: $f is not installed" >&2; exit 1; }
done <"$scratch/files"
# The triggers ran: shared-mime-info's (the library type is in the system
# database) and desktop-file-utils' (MotionDex opens it).
grep -qx application/x-motiondex-library /usr/share/mime/types ||
    { echo "check-package: the MIME database does not know application/x-motiondex-library" >&2; exit 1; }
grep -q '^application/x-motiondex-library=.*motiondex.desktop' /usr/share/applications/mimeinfo.cache ||
    { echo "check-package: mimeinfo.cache does not open application/x-motiondex-library with motiondex.desktop" >&2; exit 1; }

# Without a display (none of DISPLAY, WAYLAND_DISPLAY, QT_QPA_PLATFORM).
# HOME, TMPDIR and XDG_RUNTIME_DIR in the scratch folder: no settings, demo
# library or runtime files of the run are left behind.
nodisplay=(env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM HOME="$scratch" TMPDIR="$scratch" XDG_RUNTIME_DIR="$scratch")
echo "--- installed motiondex-cli --version, motiondex --version and --help, without a display"
"${nodisplay[@]}" /usr/bin/motiondex-cli --version
"${nodisplay[@]}" /usr/bin/motiondex --version
"${nodisplay[@]}" /usr/bin/motiondex --help >/dev/null
# A headless start of the GUI that loads its generated demo library, shows
# every view, saves a screenshot of each and quits by itself (--screenshots).
echo "--- installed motiondex --screenshots, offscreen"
mkdir -p "$scratch/shots"
env -u DISPLAY -u WAYLAND_DISPLAY QT_QPA_PLATFORM=offscreen HOME="$scratch" TMPDIR="$scratch" XDG_RUNTIME_DIR="$scratch" \
    timeout 300 /usr/bin/motiondex --screenshots "$scratch/shots"
shots=$(find "$scratch/shots" -name '*.png' -size +1k | wc -l)
[ "$shots" -ge 4 ] || { echo "check-package: the GUI saved $shots screenshots, expected 4" >&2; exit 1; }
echo "the installed GUI started offscreen, loaded the demo library and saved $shots screenshots"

echo "--- apt-get remove, then purge"
DEBIAN_FRONTEND=noninteractive apt-get remove -y -q motiondex
DEBIAN_FRONTEND=noninteractive apt-get purge -y -q motiondex
left=$(while read -r f; do [ -e "$f" ] && echo "$f"; done <"$scratch/files" || true)
# The package's own directories too (the others are shared with other packages).
for d in /usr/share/motiondex /usr/share/doc/motiondex; do
    [ ! -e "$d" ] || left+=" $d"
done
[ -z "$left" ] || { echo "check-package: left after purge: $left" >&2; exit 1; }
! grep -q motiondex /usr/share/applications/mimeinfo.cache 2>/dev/null ||
    { echo "check-package: mimeinfo.cache still names motiondex.desktop" >&2; exit 1; }
! dpkg-query -W motiondex >/dev/null 2>&1 || { echo "check-package: dpkg still knows motiondex" >&2; exit 1; }
! grep -qx application/x-motiondex-library /usr/share/mime/types ||
    { echo "check-package: the MIME database still has application/x-motiondex-library" >&2; exit 1; }
echo "removed and purged: none of the package's $(wc -l <"$scratch/files") files is left"
