# SPDX-FileCopyrightText: 2026 MotionDex developers
# SPDX-License-Identifier: MIT

motiondex_add_test(devices_hid_source
    SOURCES tst_hid_source.cpp fake_hid_transport.h
    LIBRARIES motiondex-devices)
