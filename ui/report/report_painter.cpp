// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "report_painter.h"

#include <QFontMetricsF>
#include <QPagedPaintDevice>
#include <QPageLayout>
#include <QPainterPath>

#include <algorithm>
#include <cmath>

namespace motiondex::report {

namespace {

constexpr double kBodyPoints = 9.0;
constexpr double kBarRowPoints = 11.0;
constexpr double kLineChartPoints = 190.0;
constexpr double kFooterPoints = 16.0; // kept free at the bottom of each page
const QColor kInk(0x20, 0x20, 0x20);
const QColor kGrid(0xd8, 0xd8, 0xd8);
const QColor kHeaderFill(0xee, 0xee, 0xee);
const QColor kBar(0x3b, 0x6e, 0xa8);

QString tickText(double value)
{
    return QString::number(std::abs(value) < 1e-12 ? 0.0 : value, 'g', 4);
}

// Ticks of an axis that counts things, without the ones between two whole numbers.
std::vector<double> wholeTicks(std::vector<double> ticks)
{
    std::erase_if(ticks, [](double t) { return std::abs(t - std::round(t)) > 1e-9; });
    return ticks;
}

} // namespace

std::vector<double> niceTicks(double low, double high, int count)
{
    if (!(high > low) || !std::isfinite(low) || !std::isfinite(high))
        return {low};
    const double rough = (high - low) / std::max(1, count);
    const double magnitude = std::pow(10.0, std::floor(std::log10(rough)));
    double step = magnitude;
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (m * magnitude >= rough) {
            step = m * magnitude;
            break;
        }
    std::vector<double> ticks;
    for (double t = std::ceil(low / step - 1e-9) * step; t <= high + 1e-9 * step; t += step)
        ticks.push_back(t);
    return ticks;
}

ReportPainter::ReportPainter(QPagedPaintDevice &device, QString footer)
    : m_device(device)
    , m_footer(std::move(footer))
{
    m_device.setPageLayout(QPageLayout(QPageSize(QPageSize::A4), QPageLayout::Portrait, QMarginsF(18, 16, 18, 14),
                                       QPageLayout::Millimeter));
    if (!m_painter.begin(&m_device))
        return;
    m_scale = m_device.logicalDpiY() / 72.0;
    m_width = m_device.width() / m_scale;
    m_height = m_device.height() / m_scale - kFooterPoints;
    m_painter.setRenderHint(QPainter::Antialiasing);
    setFont(kBodyPoints);
}

ReportPainter::~ReportPainter()
{
    if (!m_painter.isActive())
        return;
    drawFooter();
    m_painter.end();
}

void ReportPainter::setFont(double points, bool bold)
{
    QFont font(QStringLiteral("DejaVu Sans"));
    font.setStyleHint(QFont::SansSerif);
    // No ligatures: shaped, "different" would be stored as "di\uFB00erent", and a
    // reader searching the PDF for a sign or a channel would not find it.
    font.setStyleStrategy(QFont::PreferNoShaping);
    font.setPointSizeF(points);
    font.setBold(bold);
    m_painter.setFont(font);
    m_painter.setPen(kInk);
}

double ReportPainter::lineHeight() const
{
    return QFontMetricsF(m_painter.font(), &m_device).height() / m_scale;
}

void ReportPainter::reserve(double points)
{
    if (m_y > 0.0 && m_y + points > m_height)
        newPage();
}

void ReportPainter::newPage()
{
    drawFooter();
    m_device.newPage();
    ++m_page;
    m_y = 0.0;
}

void ReportPainter::drawFooter()
{
    const QFont saved = m_painter.font();
    setFont(7.5);
    m_painter.setPen(Qt::gray);
    const double y = m_height + kFooterPoints - lineHeight();
    drawText(0, y, m_width * 0.8, m_footer);
    drawText(0, y, m_width, QStringLiteral("page %1").arg(m_page), Qt::AlignRight);
    m_painter.setFont(saved);
    m_painter.setPen(kInk);
}

void ReportPainter::drawText(double x, double y, double width, const QString &text, int flags)
{
    const QFontMetricsF metrics(m_painter.font(), &m_device);
    const QString shown = metrics.elidedText(text, Qt::ElideRight, u(width));
    m_painter.drawText(QRectF(u(x), u(y), u(width), metrics.height()), int(flags | Qt::AlignVCenter), shown);
}

void ReportPainter::title(const QString &text, const QString &subtitle)
{
    setFont(16.0, true);
    reserve(3 * lineHeight());
    drawText(0, m_y, m_width, text);
    m_y += lineHeight() + 2.0;
    setFont(kBodyPoints);
    m_painter.setPen(Qt::darkGray);
    drawText(0, m_y, m_width, subtitle);
    m_painter.setPen(kInk);
    m_y += lineHeight() + 4.0;
    m_painter.drawLine(QPointF(0, u(m_y)), QPointF(u(m_width), u(m_y)));
    m_y += 10.0;
}

void ReportPainter::heading(const QString &text)
{
    setFont(11.5, true);
    reserve(4 * lineHeight()); // a heading is not left alone at the bottom of a page
    m_y += 6.0;
    drawText(0, m_y, m_width, text);
    m_y += lineHeight() + 3.0;
    setFont(kBodyPoints);
}

void ReportPainter::paragraph(const QString &text)
{
    setFont(kBodyPoints);
    const QRectF bounds = m_painter.boundingRect(QRectF(0, 0, u(m_width), u(m_height)), Qt::TextWordWrap, text);
    const double height = bounds.height() / m_scale;
    reserve(height);
    m_painter.drawText(QRectF(0, u(m_y), u(m_width), bounds.height()), Qt::TextWordWrap, text);
    m_y += height + 5.0;
}

void ReportPainter::facts(const std::vector<std::pair<QString, QString>> &facts)
{
    setFont(kBodyPoints);
    const double row = lineHeight() * 1.2;
    const double nameWidth = std::min(150.0, m_width * 0.3);
    for (const auto &[name, value] : facts) {
        reserve(row);
        setFont(kBodyPoints, true);
        drawText(0, m_y, nameWidth, name);
        setFont(kBodyPoints);
        drawText(nameWidth, m_y, m_width - nameWidth, value);
        m_y += row;
    }
    m_y += 5.0;
}

void ReportPainter::table(const QStringList &headers, const std::vector<QStringList> &rows,
                          const std::vector<QColor> &rowMarks, double fontPoints)
{
    const double pad = 3.0;
    // Each column as wide as its widest cell; when they do not fit, the last
    // column (the free text) gives way first and is elided, then all of them.
    std::vector<double> natural(std::size_t(headers.size()), 0.0);
    const auto measure = [&](const QStringList &cells, bool header) {
        setFont(fontPoints, header);
        const QFontMetricsF metrics(m_painter.font(), &m_device);
        for (int c = 0; c < std::min(cells.size(), headers.size()); ++c)
            natural[std::size_t(c)] = std::max(natural[std::size_t(c)],
                                               metrics.horizontalAdvance(cells[c]) / m_scale + 2 * pad + 1.0);
    };
    measure(headers, true);
    for (const QStringList &cells : rows)
        measure(cells, false);
    double total = 0.0;
    for (double w : natural)
        total += w;
    if (total > m_width && !natural.empty()) {
        const double others = total - natural.back();
        natural.back() = std::max(m_width - others, std::min(natural.back(), m_width * 0.2));
        total = others + natural.back();
    }
    const double stretch = m_width / total; // > 1 spreads a narrow table, < 1 squeezes (and elides) a wide one
    std::vector<double> x{0.0};
    for (double w : natural)
        x.push_back(x.back() + w * stretch);

    setFont(fontPoints);
    const double row = lineHeight() * 1.3;
    const auto drawRow = [&](const QStringList &cells, bool header) {
        setFont(fontPoints, header);
        for (int c = 0; c < cells.size() && std::size_t(c) + 1 < x.size(); ++c)
            drawText(x[std::size_t(c)] + pad, m_y + (row - lineHeight()) / 2,
                     x[std::size_t(c) + 1] - x[std::size_t(c)] - 2 * pad, cells[c]);
        m_y += row;
    };
    const auto drawHeader = [&] {
        m_painter.fillRect(QRectF(0, u(m_y), u(m_width), u(row)), kHeaderFill);
        drawRow(headers, true);
    };
    reserve(3 * row);
    drawHeader();
    for (std::size_t r = 0; r < rows.size(); ++r) {
        if (m_y + row > m_height) {
            newPage();
            drawHeader();
        }
        if (r < rowMarks.size() && rowMarks[r].isValid())
            m_painter.fillRect(QRectF(0, u(m_y + 1), u(2.5), u(row - 2)), rowMarks[r]);
        m_painter.setPen(kGrid);
        m_painter.drawLine(QPointF(0, u(m_y + row)), QPointF(u(m_width), u(m_y + row)));
        drawRow(rows[r], false);
    }
    m_y += 6.0;
}

void ReportPainter::barChart(const BarChart &chart)
{
    setFont(kBodyPoints);
    const QFontMetricsF metrics(m_painter.font(), &m_device);
    double labelWidth = 0.0;
    for (const QString &label : chart.labels)
        labelWidth = std::max(labelWidth, metrics.horizontalAdvance(label) / m_scale + 6.0);
    labelWidth = std::min(labelWidth, m_width * 0.35);
    const double valueWidth = 36.0;
    const double left = labelWidth, right = m_width - valueWidth;
    double top = 0.0;
    for (double v : chart.values)
        top = std::max(top, v);
    for (const auto &guide : chart.guides)
        top = std::max(top, guide.first);
    std::vector<double> ticks = niceTicks(0.0, top > 0.0 ? top : 1.0, 6);
    if (chart.wholeValues)
        ticks = wholeTicks(std::move(ticks));
    const double axisMax = std::max(ticks.back(), top > 0.0 ? top : 1.0);
    const auto xOf = [&](double v) { return left + (right - left) * std::clamp(v / axisMax, 0.0, 1.0); };
    const double axisHeight = 2.2 * lineHeight();

    // In parts of as many rows as fit on a page, every part on the same scale.
    std::size_t first = 0;
    do {
        setFont(10.0, true);
        const double titleHeight = lineHeight() + 2 * lineHeight();
        reserve(titleHeight + 4 * kBarRowPoints + axisHeight);
        drawText(0, m_y, m_width, first == 0 ? chart.title : chart.title + QStringLiteral(" (continued)"));
        m_y += lineHeight() + 2.0;
        setFont(kBodyPoints);
        const double guideLabels = chart.guides.empty() ? 0.0 : lineHeight();
        m_y += guideLabels;
        const std::size_t fit = std::size_t(std::max(1.0, (m_height - m_y - axisHeight) / kBarRowPoints));
        const std::size_t last = std::min(chart.values.size(), first + fit);
        const double plotTop = m_y, plotBottom = m_y + double(last - first) * kBarRowPoints;
        m_painter.setPen(kGrid);
        for (double t : ticks)
            m_painter.drawLine(QPointF(u(xOf(t)), u(plotTop)), QPointF(u(xOf(t)), u(plotBottom)));
        for (std::size_t i = first; i < last; ++i) {
            const double y = plotTop + double(i - first) * kBarRowPoints;
            m_painter.setPen(kInk);
            drawText(0, y + (kBarRowPoints - lineHeight()) / 2, labelWidth - 4.0, chart.labels.value(int(i)),
                     Qt::AlignRight);
            const QColor color = i < chart.colors.size() ? chart.colors[i] : kBar;
            const double v = std::isfinite(chart.values[i]) ? chart.values[i] : 0.0;
            m_painter.fillRect(QRectF(u(left), u(y + 2.0), u(xOf(v) - left), u(kBarRowPoints - 4.0)), color);
            drawText(xOf(v) + 2.0, y + (kBarRowPoints - lineHeight()) / 2, valueWidth + (right - xOf(v)),
                     tickText(chart.values[i]));
        }
        for (const auto &[value, name] : chart.guides) {
            QPen pen(QColor(0xb0, 0x30, 0x30));
            pen.setStyle(Qt::DashLine);
            pen.setWidthF(u(0.8));
            m_painter.setPen(pen);
            m_painter.drawLine(QPointF(u(xOf(value)), u(plotTop - 2.0)), QPointF(u(xOf(value)), u(plotBottom)));
            m_painter.setPen(QColor(0xb0, 0x30, 0x30));
            drawText(xOf(value) - 60.0, plotTop - guideLabels - 1.0, 120.0, name, Qt::AlignHCenter);
        }
        m_painter.setPen(kInk);
        m_painter.drawLine(QPointF(u(left), u(plotBottom)), QPointF(u(right), u(plotBottom)));
        for (double t : ticks)
            drawText(xOf(t) - 20.0, plotBottom + 1.0, 40.0, tickText(t), Qt::AlignHCenter);
        drawText(left, plotBottom + lineHeight(), right - left, chart.valueAxis, Qt::AlignHCenter);
        m_y = plotBottom + axisHeight + 6.0;
        first = last;
    } while (first < chart.values.size());
}

void ReportPainter::lineChart(const LineChart &chart)
{
    setFont(10.0, true);
    reserve(lineHeight() + kLineChartPoints);
    drawText(0, m_y, m_width, chart.title);
    m_y += lineHeight() + 2.0;
    setFont(kBodyPoints);

    double xLow = INFINITY, xHigh = -INFINITY, yLow = INFINITY, yHigh = -INFINITY;
    for (const PlotSeries &s : chart.series)
        for (const QPointF &p : s.points)
            if (std::isfinite(p.x()) && std::isfinite(p.y())) {
                if (s.style != PlotSeries::Level) {
                    xLow = std::min(xLow, p.x());
                    xHigh = std::max(xHigh, p.x());
                }
                yLow = std::min(yLow, p.y());
                yHigh = std::max(yHigh, p.y());
            }
    if (!(xHigh >= xLow)) {
        paragraph(QStringLiteral("(nothing to plot)"));
        return;
    }
    if (xHigh - xLow < 1e-12) {
        xLow -= 1.0;
        xHigh += 1.0;
    }
    if (chart.wholeX) { // half a step either side: the first and last point are not cut by the frame
        xLow -= 0.5;
        xHigh += 0.5;
    }
    if (chart.ySpan) {
        yLow = std::min(yLow, chart.ySpan->first);
        yHigh = std::max(yHigh, chart.ySpan->second);
    }
    const double yPad = std::max(1e-6, 0.06 * (yHigh - yLow));
    yLow -= yPad;
    yHigh += yPad;
    std::vector<double> xTicks = niceTicks(xLow, xHigh, 7);
    if (chart.wholeX)
        xTicks = wholeTicks(std::move(xTicks));
    const std::vector<double> yTicks = niceTicks(yLow, yHigh, 5);
    const double left = 40.0, right = m_width - 4.0;
    const double top = m_y + lineHeight() + 4.0; // the legend's line
    const double bottom = m_y + kLineChartPoints - 2.6 * lineHeight();
    const auto px = [&](double x) { return u(left + (right - left) * (x - xLow) / (xHigh - xLow)); };
    const auto py = [&](double y) { return u(bottom - (bottom - top) * (y - yLow) / (yHigh - yLow)); };

    m_painter.setPen(kGrid);
    for (double t : yTicks)
        m_painter.drawLine(QPointF(u(left), py(t)), QPointF(u(right), py(t)));
    m_painter.setPen(kInk);
    m_painter.drawRect(QRectF(QPointF(u(left), u(top)), QPointF(u(right), u(bottom))));
    for (double t : yTicks)
        drawText(0, py(t) / m_scale - lineHeight() / 2, left - 3.0, tickText(t), Qt::AlignRight);
    for (double t : xTicks)
        drawText(px(t) / m_scale - 25.0, bottom + 1.0, 50.0, tickText(t), Qt::AlignHCenter);
    drawText(left, bottom + lineHeight() + 1.0, right - left, chart.xAxis, Qt::AlignHCenter);
    drawText(0, m_y, left + 80.0, chart.yAxis);

    double legendX = right;
    m_painter.save();
    m_painter.setClipRect(QRectF(QPointF(u(left), u(top)), QPointF(u(right), u(bottom))));
    for (const PlotSeries &s : chart.series) {
        QPen pen(s.color);
        pen.setWidthF(u(s.style == PlotSeries::Dots ? 0.6 : 1.1));
        if (s.style == PlotSeries::DashedLine || s.style == PlotSeries::Level)
            pen.setStyle(Qt::DashLine);
        m_painter.setPen(pen);
        if (s.style == PlotSeries::Level) {
            if (!s.points.empty() && std::isfinite(s.points.front().y()))
                m_painter.drawLine(QPointF(u(left), py(s.points.front().y())),
                                   QPointF(u(right), py(s.points.front().y())));
        } else if (s.style == PlotSeries::Dots) {
            m_painter.setBrush(s.color);
            for (const QPointF &p : s.points)
                m_painter.drawEllipse(QPointF(px(p.x()), py(p.y())), u(1.7), u(1.7));
            m_painter.setBrush(Qt::NoBrush);
        } else {
            QPainterPath path;
            for (std::size_t i = 0; i < s.points.size(); ++i) {
                const QPointF p(px(s.points[i].x()), py(s.points[i].y()));
                i == 0 ? path.moveTo(p) : path.lineTo(p);
            }
            m_painter.drawPath(path);
        }
    }
    m_painter.restore();
    // The legend, right-aligned on the line above the plot.
    const QFontMetricsF metrics(m_painter.font(), &m_device);
    for (auto s = chart.series.rbegin(); s != chart.series.rend(); ++s) {
        const double width = metrics.horizontalAdvance(s->name) / m_scale + 16.0;
        legendX -= width;
        m_painter.fillRect(QRectF(u(legendX), u(m_y + lineHeight() / 2 - 1.5), u(10.0), u(3.0)), s->color);
        m_painter.setPen(kInk);
        drawText(legendX + 12.0, m_y, width - 12.0, s->name);
    }
    m_y += kLineChartPoints + 6.0;
}

} // namespace motiondex::report
