// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include <QString>

#include <cstddef>

namespace motiondex {

// "12.3 KiB".
QString formatBytes(std::size_t bytes);

// An axis tick interval: 1, 2 or 5 times a power of ten, at least `raw` and at least `minimum`.
double niceStep(double raw, double minimum = 0.0);
// The printf format that labels ticks `step` apart without noise digits ("%.1f" for 0.5).
QString tickLabelFormat(double step);

} // namespace motiondex
