// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include <QString>

#include <functional>

class QPagedPaintDevice;

namespace motiondex::report {

// Writes the pages `paint` lays out (practice_report.h, comparison_report.h)
// as a PDF file at `path`, titled `title`. The file is replaced only when the
// whole report was written. Needs a QGuiApplication (fonts); motiondex-cli
// makes one on the offscreen platform for --pdf. Returns an empty string, or
// why the file could not be written, naming it.
QString writePdf(const QString &path, const QString &title, const std::function<void(QPagedPaintDevice &)> &paint);

} // namespace motiondex::report
