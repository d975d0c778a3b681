// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "live_plot.h"

#include <QChart>
#include <QChartView>
#include <QHBoxLayout>
#include <QLineSeries>
#include <QListWidget>
#include <QMouseEvent>
#include <QTimer>
#include <QValueAxis>

#include "chart_format.h"
#include "widget_help.h"

#include <cmath>

namespace motiondex {

namespace {

// Ticks at round values (1, 2 or 5 × 10ⁿ) instead of five evenly spaced odd ones.
void setNiceTicks(QValueAxis *axis, double span)
{
    const double step = niceStep(span / 5.0);
    if (axis->tickType() != QValueAxis::TicksDynamic) {
        axis->setTickType(QValueAxis::TicksDynamic);
        axis->setTickAnchor(0.0);
    }
    if (axis->tickInterval() != step) {
        axis->setTickInterval(step);
        axis->setLabelFormat(tickLabelFormat(step));
    }
}

} // namespace

LivePlot::LivePlot(QWidget *parent)
    : QWidget(parent)
{
    m_chart = new QChart;
    m_chart->legend()->hide();
    m_chart->setMargins(QMargins(4, 4, 4, 4));
    m_x = new QValueAxis;
    m_x->setTitleText(tr("seconds"));
    m_y = new QValueAxis;
    m_chart->addAxis(m_x, Qt::AlignBottom);
    m_chart->addAxis(m_y, Qt::AlignLeft);
    m_view = new QChartView(m_chart, this);
    m_view->setRenderHint(QPainter::Antialiasing, false);
    m_view->setMinimumHeight(180);
    m_view->viewport()->setMouseTracking(true); // the resize cursor over a trim marker
    m_view->viewport()->installEventFilter(this);

    m_channelList = new QListWidget(this);
    m_channelList->setObjectName(QStringLiteral("channelList"));
    m_channelList->setMaximumWidth(150);
    m_channelList->setToolTip(tr("Channels shown in the plot"));
    connect(m_channelList, &QListWidget::itemChanged, this, &LivePlot::onItemChanged);

    auto *layout = new QHBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_view, 1);
    layout->addWidget(m_channelList);

    m_timer = new QTimer(this);
    // 25 Hz: smooth enough for a scrolling plot, and leaves the GUI thread time
    // between frames for 22 channels of chart geometry and painting.
    m_timer->setInterval(40);
    connect(m_timer, &QTimer::timeout, this, [this] {
        if (m_dirty)
            redraw();
    });
    m_timer->start();
}

void LivePlot::setTitle(const QString &title)
{
    m_chart->setTitle(title);
}

void LivePlot::describe(const QString &what, const QString &whatsThis)
{
    describeControl(m_view, tr("Plot of the %1").arg(what), tr("The channels of the %1 over time").arg(what),
                    whatsThis);
    describeControl(
        m_channelList, tr("Channels of the %1").arg(what),
        tr("Channels of the %1: untick a channel to hide it in the plot; each name has its line's colour").arg(what));
}

QList<QColor> LivePlot::plotBackgrounds() const
{
    return chartBackgrounds(*m_chart);
}

QColor LivePlot::listBackground() const
{
    return m_channelList->palette().color(QPalette::Base);
}

void LivePlot::setChannels(const QStringList &names, double rate)
{
    for (QLineSeries *s : m_series) {
        m_chart->removeSeries(s);
        delete s;
    }
    m_series.clear();
    m_channelList->clear();
    m_rate = rate > 0 ? rate : 100.0;
    for (int i = 0; i < names.size(); ++i) {
        auto *series = new QLineSeries;
        series->setName(names.at(i));
        series->setUseOpenGL(false);
        m_chart->addSeries(series);
        // One-pixel lines: the raster engine draws them directly; the theme's
        // two-pixel pen goes through the path stroker, many times slower for 22 channels.
        series->setPen(QPen(channelColor(i), 1.0));
        series->attachAxis(m_x);
        series->attachAxis(m_y);
        m_series.push_back(series);
        auto *item = new QListWidgetItem(names.at(i), m_channelList);
        item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
        item->setCheckState(Qt::Checked);
        item->setForeground(channelColor(i));
    }
    clear();
}

void LivePlot::setWindowSeconds(double seconds)
{
    m_windowSeconds = std::max(0.5, seconds);
    m_dirty = true;
}

void LivePlot::clear()
{
    m_window.clear();
    m_totalFrames = 0;
    m_review = false;
    m_minY = 0.0;
    m_maxY = 1.0;
    m_trimFirst = m_trimLast = -1;
    m_dragging = -1;
    if (m_trimStart) {
        m_trimStart->clear();
        m_trimEnd->clear();
    }
    m_dirty = true;
}

void LivePlot::appendFrame(const double *values, int count)
{
    if (m_review)
        clear();
    m_window.emplace_back(values, values + count);
    ++m_totalFrames;
    const std::size_t capacity = std::size_t(std::ceil(m_windowSeconds * m_rate));
    while (m_window.size() > capacity)
        m_window.pop_front();
    m_dirty = true;
}

void LivePlot::showTake(const Eigen::MatrixXd &frames, double rate)
{
    m_window.clear();
    m_rate = rate > 0 ? rate : 100.0;
    for (Eigen::Index r = 0; r < frames.rows(); ++r) {
        std::vector<double> row(frames.cols());
        for (Eigen::Index c = 0; c < frames.cols(); ++c)
            row[c] = frames(r, c);
        m_window.push_back(std::move(row));
    }
    m_totalFrames = m_window.size();
    m_review = true;
    redraw();
}

void LivePlot::setTrim(int firstFrame, int lastFrame)
{
    if (!m_trimStart) {
        m_trimStart = new QLineSeries;
        m_trimEnd = new QLineSeries;
        for (QLineSeries *s : {m_trimStart, m_trimEnd}) {
            QPen pen(Qt::black);
            pen.setWidth(2);
            pen.setStyle(Qt::DashLine);
            s->setPen(pen);
            m_chart->addSeries(s);
            s->attachAxis(m_x);
            s->attachAxis(m_y);
        }
    }
    m_trimFirst = firstFrame;
    m_trimLast = lastFrame;
    updateTrimMarkers();
}

void LivePlot::updateTrimMarkers()
{
    if (!m_trimStart || m_trimFirst < 0)
        return;
    const double a = m_trimFirst / m_rate;
    const double b = m_trimLast / m_rate;
    m_trimStart->replace(QList<QPointF>{{a, m_minY}, {a, m_maxY}});
    m_trimEnd->replace(QList<QPointF>{{b, m_minY}, {b, m_maxY}});
}

void LivePlot::setCursorSeconds(double seconds)
{
    if (!m_cursor) {
        m_cursor = new QLineSeries;
        QPen pen(QColor(200, 30, 30));
        pen.setWidth(2);
        m_cursor->setPen(pen);
        m_chart->addSeries(m_cursor);
        m_cursor->attachAxis(m_x);
        m_cursor->attachAxis(m_y);
    }
    m_cursorSeconds = seconds;
    updateCursor();
}

void LivePlot::updateCursor()
{
    if (m_cursor)
        m_cursor->replace(QList<QPointF>{{m_cursorSeconds, m_minY}, {m_cursorSeconds, m_maxY}});
}

QPoint LivePlot::positionOfSeconds(double seconds) const
{
    const QPointF inChart = m_chart->mapToPosition(QPointF(seconds, (m_minY + m_maxY) / 2));
    return m_view->mapFromScene(m_chart->mapToScene(inChart));
}

QWidget *LivePlot::plotViewport() const
{
    return m_view->viewport();
}

QPoint LivePlot::trimMarkerPosition(int marker) const
{
    if (!m_review || !m_trimStart || m_trimFirst < 0)
        return QPoint(-1, -1);
    const double x = (marker == 0 ? m_trimFirst : m_trimLast) / m_rate;
    const QPointF inChart = m_chart->mapToPosition(QPointF(x, (m_minY + m_maxY) / 2), m_trimStart);
    return m_view->mapFromScene(m_chart->mapToScene(inChart));
}

int LivePlot::markerNear(const QPoint &pos) const
{
    int best = -1;
    int bestDistance = markerGrabPixels + 1;
    for (int marker : {1, 0}) { // the start wins when both are under the cursor
        const QPoint at = trimMarkerPosition(marker);
        if (at.x() < 0)
            continue;
        const int distance = std::abs(at.x() - pos.x());
        if (distance <= bestDistance) {
            best = marker;
            bestDistance = distance;
        }
    }
    if (best >= 0) {
        const QRectF area = m_view->mapFromScene(m_chart->mapToScene(m_chart->plotArea())).boundingRect();
        if (pos.y() < area.top() - markerGrabPixels || pos.y() > area.bottom() + markerGrabPixels)
            return -1;
    }
    return best;
}

int LivePlot::frameAt(const QPoint &pos) const
{
    const QPointF inChart = m_chart->mapFromScene(m_view->mapToScene(pos));
    const double seconds = m_chart->mapToValue(inChart, m_trimStart).x();
    const int last = std::max(0, int(m_window.size()) - 1);
    return std::clamp(int(std::lround(seconds * m_rate)), 0, last);
}

bool LivePlot::eventFilter(QObject *watched, QEvent *event)
{
    if (watched != m_view->viewport())
        return QWidget::eventFilter(watched, event);
    switch (event->type()) {
    case QEvent::MouseButtonPress: {
        auto *mouse = static_cast<QMouseEvent *>(event);
        if (mouse->button() != Qt::LeftButton)
            break;
        m_dragging = markerNear(mouse->position().toPoint());
        if (m_dragging >= 0)
            return true;
        if (m_cursor) {
            m_placingCursor = true;
            emit cursorPlaced(frameAt(mouse->position().toPoint()) / m_rate);
            return true;
        }
        break;
    }
    case QEvent::MouseMove: {
        auto *mouse = static_cast<QMouseEvent *>(event);
        const QPoint pos = mouse->position().toPoint();
        if (m_placingCursor) {
            emit cursorPlaced(frameAt(pos) / m_rate);
            return true;
        }
        if (m_dragging < 0) {
            m_view->viewport()->setCursor(markerNear(pos) >= 0 ? Qt::SizeHorCursor : Qt::ArrowCursor);
            break;
        }
        const int frame = frameAt(pos);
        // A marker stops at the other one: the range never becomes empty or inverted.
        if (m_dragging == 0)
            m_trimFirst = std::min(frame, m_trimLast);
        else
            m_trimLast = std::max(frame, m_trimFirst);
        updateTrimMarkers();
        emit trimDragged(m_trimFirst, m_trimLast);
        return true;
    }
    case QEvent::MouseButtonRelease:
        m_placingCursor = false;
        if (m_dragging >= 0 && static_cast<QMouseEvent *>(event)->button() == Qt::LeftButton) {
            m_dragging = -1;
            return true;
        }
        break;
    case QEvent::Leave:
        if (m_dragging < 0)
            m_view->viewport()->unsetCursor();
        break;
    default: break;
    }
    return QWidget::eventFilter(watched, event);
}

int LivePlot::visibleChannelCount() const
{
    int n = 0;
    for (const QLineSeries *s : m_series)
        n += s->isVisible() ? 1 : 0;
    return n;
}

void LivePlot::onItemChanged(QListWidgetItem *item)
{
    const int row = m_channelList->row(item);
    if (row >= 0 && row < int(m_series.size()))
        m_series[row]->setVisible(item->checkState() == Qt::Checked);
    m_dirty = true;
}

void LivePlot::redraw()
{
    m_dirty = false;
    ++m_redraws;
    const std::size_t n = m_window.size();
    const quint64 firstFrame = m_totalFrames - n;
    double lo = std::numeric_limits<double>::infinity();
    double hi = -lo;
    // At most two points (the minimum and the maximum) per pixel column: more
    // cannot be seen, and the chart's cost grows with the points it is given.
    const double plotWidth = m_chart->plotArea().width();
    const std::size_t columns = std::size_t(std::max(64.0, plotWidth > 0 ? plotWidth : 1000.0));
    const bool decimate = n > 2 * columns;
    QList<QPointF> points;
    points.reserve(qsizetype(decimate ? 2 * columns + 2 : n));
    const auto value = [this](std::size_t frame, std::size_t c) {
        const std::vector<double> &row = m_window[frame];
        return c < row.size() ? row[c] : 0.0;
    };
    for (std::size_t c = 0; c < m_series.size(); ++c) {
        if (!m_series[c]->isVisible())
            continue; // hidden channels keep their old points; setVisible(true) marks the plot dirty
        points.clear();
        if (!decimate) {
            for (std::size_t i = 0; i < n; ++i)
                points.append(QPointF((firstFrame + i) / m_rate, value(i, c)));
        } else {
            for (std::size_t col = 0; col < columns; ++col) {
                const std::size_t begin = col * n / columns, end = (col + 1) * n / columns;
                std::size_t iMin = begin, iMax = begin;
                for (std::size_t i = begin + 1; i < end; ++i) {
                    const double v = value(i, c);
                    if (v < value(iMin, c))
                        iMin = i;
                    if (v > value(iMax, c))
                        iMax = i;
                }
                const std::size_t first = std::min(iMin, iMax), second = std::max(iMin, iMax);
                points.append(QPointF((firstFrame + first) / m_rate, value(first, c)));
                if (second != first)
                    points.append(QPointF((firstFrame + second) / m_rate, value(second, c)));
            }
        }
        for (const QPointF &p : std::as_const(points))
            if (std::isfinite(p.y())) {
                lo = std::min(lo, p.y());
                hi = std::max(hi, p.y());
            }
        m_series[c]->replace(points);
    }
    if (!(hi >= lo)) {
        lo = 0.0;
        hi = 1.0;
    } else if (hi - lo < 1e-9) {
        lo -= 0.5;
        hi += 0.5;
    }
    const double pad = 0.05 * (hi - lo);
    m_minY = lo - pad;
    m_maxY = hi + pad;
    setNiceTicks(m_y, m_maxY - m_minY);
    m_y->setRange(m_minY, m_maxY);
    const double end = m_review ? std::max<double>(1.0, double(n)) / m_rate
                                : std::max(m_windowSeconds, m_totalFrames / m_rate);
    const double start = m_review ? 0.0 : end - m_windowSeconds;
    setNiceTicks(m_x, end - start);
    m_x->setRange(start, end);
    if (m_review) {
        updateTrimMarkers(); // they span the new y range
        updateCursor();
    }
}

} // namespace motiondex
