#!/usr/bin/env bash
# SPDX-FileCopyrightText: 2026 MotionDex developers
# SPDX-License-Identifier: MIT
# Installs the Debian 12 packages MotionDex builds, runs and tests with.
# Idempotent: installs only what is missing. Needs root (or sudo).
set -euo pipefail

packages=(
    build-essential cmake ninja-build pkg-config   # toolchain
    qt6-base-dev qt6-base-dev-tools                # Qt Core/Gui/Widgets/Sql/Concurrent/Test
    libqt6opengl6-dev libgl-dev libglx-dev         # Qt Charts' OpenGL dependency
    qt6-charts-dev                                 # live plots and evaluation charts
    qt6-tools-dev qt6-l10n-tools                   # Qt6 LinguistTools: lupdate/lrelease build the translations
    qt6-translations-l10n                          # Qt's own .qm files: standard buttons and dialogs in the user's language
    libqt6sql6-sqlite                              # the SQLite driver behind the take library
    libqt6sql6-psql                                # the PostgreSQL driver behind shared server libraries
    postgresql                                     # tests/store_postgresql starts a throw-away server (initdb, pg_ctl)
    libeigen3-dev                                  # the SVDs and linear algebra in core/
    libhidapi-dev                                  # HID data gloves (hidraw backend)
    libudev-dev                                    # hot-plug events for the HID device list
    xvfb xauth fonts-dejavu-core                   # GUI tests and screenshots without a display; the reports' font
    poppler-utils                                  # tests read the printed PDF reports back (pdfinfo, pdftotext)
    clang libclang-rt-14-dev                       # libFuzzer harnesses of the readers
    clang-format                                   # packaging/check-format.sh (clang-format 14)
    # The Debian package (packaging/build-deb.sh) and its checks:
    dpkg-dev file                                  # CPack's dependencies: dpkg-shlibdeps reads the ELF files file(1) finds
    help2man                                       # manual pages from each program's --help and --version
    lintian                                        # run-tests.sh's package phase: the .deb must be lintian-clean
    appstream                                      # appstreamcli validate on the AppStream metainfo (tests/packaging)
    desktop-file-utils                             # desktop-file-validate on the desktop entry (tests/packaging)
    shared-mime-info libxml2-utils                 # update-mime-database and xmllint on the MIME types (tests/packaging)
)

missing=()
for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
    SUDO=""
    [ "$(id -u)" -eq 0 ] || SUDO="sudo"
    echo "Installing: ${missing[*]}"
    $SUDO apt-get update -q
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
