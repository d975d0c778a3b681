# SPDX-FileCopyrightText: 2026 MotionDex developers
# SPDX-License-Identifier: MIT

motiondex_add_test(devices_report_parser
    SOURCES tst_report_parser.cpp
    LIBRARIES motiondex-devices)
target_compile_definitions(tst_devices_report_parser PRIVATE
    MOTIONDEX_UDEV_RULES="${PROJECT_SOURCE_DIR}/packaging/udev/70-motiondex-hid.rules")
