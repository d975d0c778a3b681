# SPDX-FileCopyrightText: 2026 MotionDex developers
# SPDX-License-Identifier: MIT

motiondex_add_test(devices_uhid
    SOURCES tst_uhid.cpp
    LIBRARIES motiondex-devices)
