# SPDX-FileCopyrightText: 2026 MotionDex developers
# SPDX-License-Identifier: MIT

# Desktop integration and the Debian package (cpack -G DEB in the build folder).
include(GNUInstallDirs)
install(FILES motiondex.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES motiondex.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
# Lets the logged-in user open hidraw gloves without root (README: "HID gloves").
install(FILES udev/70-motiondex-hid.rules DESTINATION lib/udev/rules.d)

set(CPACK_PACKAGE_NAME motiondex)
set(CPACK_PACKAGE_CONTACT "MotionDex developers")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Capture, label and search data-glove gestures and motion capture")
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libqt6widgets6, libqt6charts6, libqt6sql6-sqlite, libqt6concurrent6, libhidapi-hidraw0, libudev1")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
include(CPack)
