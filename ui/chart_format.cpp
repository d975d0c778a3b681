// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "chart_format.h"

#include <QAbstractAxis>
#include <QChart>

#include <algorithm>
#include <array>
#include <cmath>

namespace motiondex {

QString formatBytes(std::size_t bytes)
{
    if (bytes < 1024)
        return QStringLiteral("%1 B").arg(bytes);
    if (bytes < 1024 * 1024)
        return QStringLiteral("%1 KiB").arg(bytes / 1024.0, 0, 'f', 1);
    return QStringLiteral("%1 MiB").arg(bytes / (1024.0 * 1024.0), 0, 'f', 1);
}

double niceStep(double raw, double minimum)
{
    raw = std::max({raw, minimum, 1e-12});
    const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (m * magnitude >= raw * (1.0 - 1e-9))
            return std::max(minimum, m * magnitude);
    return std::max(minimum, 10.0 * magnitude);
}

QString tickLabelFormat(double step)
{
    const int decimals = step >= 1.0 ? 0 : std::min(6, int(std::ceil(-std::log10(step) - 1e-9)));
    return QStringLiteral("%.%1f").arg(decimals);
}

namespace {

// Blue, orange, red, teal, green, olive, purple, pink, brown, grey: 4.9:1 to 7.6:1 on white.
constexpr std::array<QRgb, 10> kChannelColors = {0x1f5fa8, 0xb45309, 0xc0262d, 0x0f766e, 0x2e7d32,
                                                 0x8a6d00, 0x8e44ad, 0xc2185b, 0x6d4c41, 0x4b5563};

double linearChannel(double c)
{
    return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

} // namespace

QColor channelColor(int channel)
{
    const int n = channelColorCount();
    return QColor::fromRgb(kChannelColors[std::size_t(((channel % n) + n) % n)]);
}

int channelColorCount()
{
    return int(kChannelColors.size());
}

double relativeLuminance(const QColor &color)
{
    const QColor rgb = color.toRgb();
    return 0.2126 * linearChannel(rgb.redF()) + 0.7152 * linearChannel(rgb.greenF())
           + 0.0722 * linearChannel(rgb.blueF());
}

double contrastRatio(const QColor &a, const QColor &b)
{
    const double la = relativeLuminance(a), lb = relativeLuminance(b);
    return (std::max(la, lb) + 0.05) / (std::min(la, lb) + 0.05);
}

QList<QColor> chartBackgrounds(const QChart &chart)
{
    const QBrush brush = chart.isPlotAreaBackgroundVisible() ? chart.plotAreaBackgroundBrush()
                                                             : chart.backgroundBrush();
    QList<QColor> colors;
    if (const QGradient *gradient = brush.gradient()) {
        for (const QGradientStop &stop : gradient->stops())
            colors << stop.second;
    } else {
        colors << brush.color();
    }
    return colors;
}

void clearChart(QChart *chart)
{
    chart->removeAllSeries();
    for (QAbstractAxis *axis : chart->axes()) {
        chart->removeAxis(axis);
        delete axis;
    }
}

} // namespace motiondex
