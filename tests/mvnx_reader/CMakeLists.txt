# SPDX-FileCopyrightText: 2026 MotionDex developers
# SPDX-License-Identifier: MIT

motiondex_add_test(mvnx_reader SOURCES tst_mvnx_reader.cpp LIBRARIES motiondex-core)
target_compile_definitions(tst_mvnx_reader PRIVATE MOTIONDEX_TEST_SAMPLES="${PROJECT_SOURCE_DIR}/tests/data")
