# SPDX-FileCopyrightText: 2026 MotionDex developers
# SPDX-License-Identifier: MIT

motiondex_add_test(devices_monitor
    SOURCES tst_devices_monitor.cpp
    LIBRARIES motiondex-devices)
