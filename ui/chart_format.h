// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include <QColor>
#include <QList>
#include <QString>

#include <cstddef>

class QChart;

namespace motiondex {

// "12.3 KiB".
QString formatBytes(std::size_t bytes);

// An axis tick interval: 1, 2 or 5 times a power of ten, at least `raw` and at least `minimum`.
double niceStep(double raw, double minimum = 0.0);
// The printf format that labels ticks `step` apart without noise digits ("%.1f" for 0.5).
QString tickLabelFormat(double step);

// The colour of plot channel `channel` (the palette repeats after channelColorCount()).
// Every colour reaches a contrast of 4.5:1 (WCAG AA for text) against the white
// plot and list background, so thin one-pixel lines and the channel names stay
// readable; the hues follow the Tableau 10 order, darkened.
QColor channelColor(int channel);
int channelColorCount();

// WCAG 2.x relative luminance (0 black … 1 white) and contrast ratio (1 … 21).
double relativeLuminance(const QColor &color);
double contrastRatio(const QColor &a, const QColor &b);

// Removes and deletes every series and axis of `chart` (QChart::removeAxis only
// gives an axis back: it must be deleted, or each redraw leaks one).
void clearChart(QChart *chart);

// The colours a series is drawn on in `chart`: its plot area's brush (or the
// chart's, when the plot area has none), every stop of a gradient.
QList<QColor> chartBackgrounds(const QChart &chart);

} // namespace motiondex
