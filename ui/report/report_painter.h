// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include <QColor>
#include <QFont>
#include <QPainter>
#include <QPointF>
#include <QString>
#include <QStringList>

#include <optional>
#include <utility>
#include <vector>

class QPagedPaintDevice;

namespace motiondex::report {

// A horizontal bar per row (labels on the left, so that long channel names
// stay readable), with vertical guide lines such as "the usual spread".
struct BarChart
{
    QString title;
    QString valueAxis;                              // what the bars measure, under the axis
    QStringList labels;                             // one per bar, top to bottom
    std::vector<double> values;                     // ≥ 0
    std::vector<QColor> colors;                     // one per bar, or empty for one colour
    std::vector<std::pair<double, QString>> guides; // value, its name
    bool wholeValues = false;                       // counts: no tick between two
};

// Points over x: lines (a score over time) or dots (one per attempt), or a
// level (a threshold): dashed at its first point's y across the whole plot,
// its x ignored.
struct PlotSeries
{
    QString name;
    QColor color;
    std::vector<QPointF> points;
    enum Style { Line, DashedLine, Dots, Level } style = Line;
};

struct LineChart
{
    QString title;
    QString xAxis;
    QString yAxis;
    std::vector<PlotSeries> series;
    bool wholeX = false;                                 // x counts (sessions, attempts): no tick between two
    std::optional<std::pair<double, double>> ySpan = {}; // the y axis spans at least this (a share: 0–100)
};

// Lays a report out from top to bottom on the pages of a paged device (A4,
// portrait): every call places its block under the previous one and starts a
// new page when it would not fit; a table repeats its header on each page.
// Lengths are in points (1/72 inch), whatever the device's resolution.
class ReportPainter
{
public:
    // `footer` is printed at the bottom of every page with the page number.
    ReportPainter(QPagedPaintDevice &device, QString footer);
    ~ReportPainter(); // ends the painting, closing the last page

    ReportPainter(const ReportPainter &) = delete;
    ReportPainter &operator=(const ReportPainter &) = delete;

    // False when the device could not be painted on (a file that cannot be opened).
    bool isActive() const { return m_painter.isActive(); }

    void title(const QString &text, const QString &subtitle);
    void heading(const QString &text);
    void paragraph(const QString &text);
    // "name: value" lines in two aligned columns.
    void facts(const std::vector<std::pair<QString, QString>> &facts);
    // A table whose columns are as wide as their cells, spread to the text
    // width; when that is too narrow the last column is elided first. A row
    // may carry a colour, marked at its left.
    void table(const QStringList &headers, const std::vector<QStringList> &rows,
               const std::vector<QColor> &rowMarks = {}, double fontPoints = 9.0);
    void barChart(const BarChart &chart);
    void lineChart(const LineChart &chart);

private:
    double u(double points) const { return points * m_scale; } // points → device units
    void setFont(double points, bool bold = false);
    double lineHeight() const;
    // Starts a new page unless `points` of height are left on this one.
    void reserve(double points);
    void newPage();
    void drawFooter();
    void drawText(double x, double y, double width, const QString &text, int flags = Qt::AlignLeft);

    QPagedPaintDevice &m_device;
    QPainter m_painter;
    QString m_footer;
    double m_scale = 1.0;  // device units per point
    double m_width = 0.0;  // text width, points
    double m_height = 0.0; // text height, points
    double m_y = 0.0;      // where the next block starts, points from the top margin
    int m_page = 1;
};

// Ticks at 1, 2 or 5 × 10ⁿ covering [low, high]: at most about `count` of them.
std::vector<double> niceTicks(double low, double high, int count = 6);

} // namespace motiondex::report
