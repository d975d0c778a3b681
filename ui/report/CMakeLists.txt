# SPDX-FileCopyrightText: 2026 MotionDex developers
# SPDX-License-Identifier: MIT

# motiondex-report: the printable reports of the teacher's practice session and
# the therapist's comparison, painted with QPainter on any QPagedPaintDevice
# (a QPdfWriter for `motiondex-cli ... --pdf`; a QPrinter would print the same
# pages), so that every way out prints the same report. Qt Gui only: no widgets.

add_library(motiondex-report STATIC
    report_painter.cpp report_painter.h
    practice_report.cpp practice_report.h
    comparison_report.cpp comparison_report.h
    pdf_report.cpp pdf_report.h
)
target_include_directories(motiondex-report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(motiondex-report PUBLIC Qt6::Core Qt6::Gui)
