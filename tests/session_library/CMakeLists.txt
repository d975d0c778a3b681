# SPDX-FileCopyrightText: 2026 MotionDex developers
# SPDX-License-Identifier: MIT

motiondex_add_test(session_library SOURCES tst_session_library.cpp LIBRARIES motiondex-session)
