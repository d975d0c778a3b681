# SPDX-FileCopyrightText: 2026 MotionDex developers
# SPDX-License-Identifier: MIT

motiondex_add_test(devices_call_inbox
    SOURCES tst_call_inbox.cpp
    LIBRARIES motiondex-devices)
