#include "live_plot.h"

#include <QChart>
#include <QChartView>
#include <QHBoxLayout>
#include <QLineSeries>
#include <QListWidget>
#include <QTimer>
#include <QValueAxis>

#include <cmath>

namespace motiondex {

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
    m_timer->setInterval(33);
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
        series->attachAxis(m_x);
        series->attachAxis(m_y);
        m_series.push_back(series);
        auto *item = new QListWidgetItem(names.at(i), m_channelList);
        item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
        item->setCheckState(Qt::Checked);
        item->setForeground(series->color());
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
    const double a = firstFrame / m_rate;
    const double b = lastFrame / m_rate;
    m_trimStart->replace(QList<QPointF>{{a, m_minY}, {a, m_maxY}});
    m_trimEnd->replace(QList<QPointF>{{b, m_minY}, {b, m_maxY}});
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
    QList<QPointF> points;
    points.reserve(qsizetype(n));
    for (std::size_t c = 0; c < m_series.size(); ++c) {
        points.clear();
        const bool visible = m_series[c]->isVisible();
        for (std::size_t i = 0; i < n; ++i) {
            const double v = c < m_window[i].size() ? m_window[i][c] : 0.0;
            points.append(QPointF((firstFrame + i) / m_rate, v));
            if (visible && std::isfinite(v)) {
                lo = std::min(lo, v);
                hi = std::max(hi, v);
            }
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
    m_y->setRange(m_minY, m_maxY);
    const double end = m_review ? std::max<double>(1.0, double(n)) / m_rate : std::max(m_windowSeconds, m_totalFrames / m_rate);
    const double start = m_review ? 0.0 : end - m_windowSeconds;
    m_x->setRange(start, end);
}

} // namespace motiondex
