# SPDX-FileCopyrightText: 2026 MotionDex developers
# SPDX-License-Identifier: MIT

# Desktop integration and the Debian package. packaging/build-deb.sh makes the
# package (its own Release build in build-deb/, then cpack -G DEB); README,
# "Debian package", says what it installs and why CPack rather than debhelper.
include(GNUInstallDirs)
set(MOTIONDEX_APP_ID io.github.motiondex.MotionDex)
install(FILES motiondex.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES motiondex.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
install(FILES ${MOTIONDEX_APP_ID}.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
# shared-mime-info's dpkg trigger rebuilds the MIME cache from this folder.
install(FILES motiondex-mime.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages RENAME motiondex.xml)
# Lets the logged-in user open hidraw gloves without root (README: "HID gloves").
install(FILES udev/70-motiondex-hid.rules DESTINATION lib/udev/rules.d)

# /usr/share/doc/motiondex: the machine-readable (DEP-5) copyright file made
# from LICENSE, so that the licence text has one source, and the Debian
# changelog, gzipped without a timestamp (gzip -n) as Debian policy asks. The
# package is native (version 0.1.0, no Debian revision: upstream packages
# itself), so its changelog is changelog.gz, not changelog.Debian.gz (lintian:
# wrong-name-for-changelog-of-native-package); a "-1" revision would make it a
# first upload to Debian that must close an ITP bug (initial-upload-closes-no-bugs).
set(doc_dir ${CMAKE_INSTALL_DATADIR}/doc/motiondex)
file(READ ${CMAKE_SOURCE_DIR}/LICENSE license_text)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/LICENSE)
string(REGEX MATCH "Copyright \\(c\\) ([^\n]+)" _ "${license_text}")
set(copyright_holder "${CMAKE_MATCH_1}")
if(copyright_holder STREQUAL "")
    message(FATAL_ERROR "LICENSE has no 'Copyright (c) ...' line for the Debian copyright file")
endif()
# DEP-5 licence text: the lines after the copyright line, each indented by one
# space, an empty line written as " .".
string(REGEX REPLACE "^.*Copyright \\(c\\) [^\n]+\n\n" "" license_body "${license_text}")
string(STRIP "${license_body}" license_body)
string(REGEX REPLACE "\n\n" "\n.\n" license_body "${license_body}")
string(REGEX REPLACE "\n" "\n " license_body "${license_body}")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/copyright
     "Format: https://www.debian.org/doc/packaging-manuals/copyright-format/1.0/\n"
     "Upstream-Name: MotionDex\n"
     "Source: https://github.com/motiondex/motiondex\n"
     "\n"
     "Files: *\n"
     "Copyright: ${copyright_holder}\n"
     "License: Expat\n"
     "\n"
     "License: Expat\n"
     " ${license_body}\n")
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/copyright DESTINATION ${doc_dir})
# The user guide as a file too (F1 shows the copy built into the application),
# with the screenshots its links point at.
install(FILES ${CMAKE_SOURCE_DIR}/docs/user-guide.md DESTINATION ${doc_dir})
install(DIRECTORY ${CMAKE_SOURCE_DIR}/docs/screenshots DESTINATION ${doc_dir} FILES_MATCHING PATTERN "*.png")

# A version bump updates the changelog and the AppStream releases too.
file(STRINGS deb/changelog changelog_head LIMIT_COUNT 1)
file(READ ${MOTIONDEX_APP_ID}.metainfo.xml metainfo_text)
if(NOT changelog_head MATCHES "^motiondex \\(${PROJECT_VERSION}\\) ")
    message(FATAL_ERROR "packaging/deb/changelog's first entry is not version ${PROJECT_VERSION}: ${changelog_head}")
endif()
if(NOT metainfo_text MATCHES "<release version=\"${PROJECT_VERSION}\"")
    message(FATAL_ERROR "packaging/${MOTIONDEX_APP_ID}.metainfo.xml has no <release> for ${PROJECT_VERSION}")
endif()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS deb/changelog ${MOTIONDEX_APP_ID}.metainfo.xml)

find_program(MOTIONDEX_GZIP gzip REQUIRED)
add_custom_command(OUTPUT changelog.gz
                   COMMAND ${MOTIONDEX_GZIP} -9nc ${CMAKE_CURRENT_SOURCE_DIR}/deb/changelog > changelog.gz
                   DEPENDS deb/changelog VERBATIM)
add_custom_target(motiondex-changelog ALL DEPENDS changelog.gz)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/changelog.gz DESTINATION ${doc_dir})

# Manual pages from each program's own --help and --version (help2man), so they
# cannot drift from the options. Both programs answer those without a display.
# Off in developer builds, so that no build (the sanitizer ones included) runs
# the programs it builds; build-deb.sh switches it on, and then a missing
# help2man is an error, not a package without manual pages.
option(MOTIONDEX_MAN_PAGES "Make and install the manual pages (needs help2man)" OFF)
if(MOTIONDEX_MAN_PAGES)
    find_program(MOTIONDEX_HELP2MAN help2man)
    if(NOT MOTIONDEX_HELP2MAN)
        message(FATAL_ERROR "MOTIONDEX_MAN_PAGES=ON needs help2man (packaging/install-deps.sh installs it)")
    endif()
    set(man_pages "")
    foreach(program IN ITEMS motiondex motiondex-cli)
        if(NOT TARGET ${program})
            continue()
        endif()
        if(program STREQUAL "motiondex")
            set(name "capture, label and search motion (desktop application)")
        else()
            set(name "inspect, build and query MotionDex libraries from the command line")
        endif()
        # No display for --help/--version: the GUI must not need one here. The
        # program is found on PATH, not by its path in the build folder, which
        # Qt's "Usage:" line (argv[0]) would otherwise print into the page.
        add_custom_command(
            OUTPUT ${program}.1.gz
            COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY --unset=WAYLAND_DISPLAY --unset=QT_QPA_PLATFORM
                    sh -c "PATH=\"$1:$PATH\" exec \"$2\" --no-info --section=1 --name=\"$3\" --output=\"$4\" \"$5\""
                    sh $<TARGET_FILE_DIR:${program}> ${MOTIONDEX_HELP2MAN} ${name} ${program}.1 ${program}
            COMMAND ${MOTIONDEX_GZIP} -9nf ${program}.1
            DEPENDS ${program} VERBATIM)
        list(APPEND man_pages ${CMAKE_CURRENT_BINARY_DIR}/${program}.1.gz)
    endforeach()
    add_custom_target(motiondex-man-pages ALL DEPENDS ${man_pages})
    install(FILES ${man_pages} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
endif()

set(CPACK_PACKAGE_NAME motiondex)
set(CPACK_PACKAGE_VENDOR "MotionDex developers")
# Debian wants "Name <address>" (lintian: malformed-contact otherwise).
set(MOTIONDEX_MAINTAINER "MotionDex developers <motiondex@users.noreply.github.com>"
    CACHE STRING "Maintainer field of the Debian package")
set(CPACK_PACKAGE_CONTACT "${MOTIONDEX_MAINTAINER}")
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${MOTIONDEX_MAINTAINER}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "capture, label and search data-glove gestures and motion capture")
set(CPACK_PACKAGE_DESCRIPTION
    "MotionDex keeps libraries of motion takes - data-glove gestures and body
motion capture - and finds the takes most like a new recording, live from a
HID glove or from a file, with a verdict of match, uncertain or no match.

It reads delimited text (CSV, TSV), BVH, ASF/AMC, C3D, TRC and Xsens MVNX
takes. The package holds the desktop application (motiondex), the
command-line tool (motiondex-cli) and a udev rule that lets the logged-in user
open supported HID gloves without root.")
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "https://github.com/motiondex/motiondex")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
# dpkg-shlibdeps finds the libraries the executables link (libc6, Qt, hidapi,
# udev). Named by hand: the SQLite driver of Qt SQL, a plugin loaded at run
# time and not linked (Qt's xcb and offscreen platform plugins come with
# libqt6gui6, which shlibdeps finds).
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libqt6sql6-sqlite")
# Qt's own translations (standard buttons and dialogs; the application's are built
# in), the PostgreSQL driver for libraries on a server (a file needs only SQLite's),
# and DejaVu Sans, the font the printed reports ask for (any sans-serif serves).
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "qt6-translations-l10n, libqt6sql6-psql, fonts-dejavu-core")
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA ${CMAKE_CURRENT_SOURCE_DIR}/deb/postinst ${CMAKE_CURRENT_SOURCE_DIR}/deb/postrm)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
# Directories 0755 whatever the umask of the one who builds.
set(CPACK_INSTALL_DEFAULT_DIRECTORY_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE
                                               WORLD_READ WORLD_EXECUTE)
include(CPack)
