# SPDX-FileCopyrightText: 2026 MotionDex developers
# SPDX-License-Identifier: MIT

motiondex_add_test(devices_calibration
    SOURCES tst_calibration.cpp
    LIBRARIES motiondex-devices)
