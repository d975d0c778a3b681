# SPDX-FileCopyrightText: 2026 MotionDex developers
# SPDX-License-Identifier: MIT

motiondex_add_test(devices_replay
    SOURCES tst_replay.cpp
    LIBRARIES motiondex-devices)
