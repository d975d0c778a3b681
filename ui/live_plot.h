// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include <Eigen/Core>

#include <QList>
#include <QWidget>

#include <deque>
#include <vector>

class QChart;
class QColor;
class QChartView;
class QLineSeries;
class QListWidget;
class QListWidgetItem;
class QTimer;
class QValueAxis;

namespace motiondex {

// Every channel of a stream over a scrolling window, or one whole take with
// trim markers. Frames are only stored when they arrive; a coalescing timer
// redraws at most 25 times a second with QLineSeries::replace() of the whole
// window (at most two points per pixel column), because appending point by
// point repaints per sample.
//
// In review mode the two dashed trim markers can be dragged with the mouse:
// press within a few pixels of one and move; trimDragged() reports the new range.
class LivePlot : public QWidget
{
    Q_OBJECT

public:
    explicit LivePlot(QWidget *parent = nullptr);

    void setChannels(const QStringList &names, double rate);
    void setWindowSeconds(double seconds);
    void appendFrame(const double *values, int count);
    void clear();
    // Review mode: the whole take, with the trim range [first, last] marked.
    void showTake(const Eigen::MatrixXd &frames, double rate);
    void setTrim(int firstFrame, int lastFrame);
    // Review mode: a solid line at the moment a player shows; pressing or
    // dragging in the plot (away from a trim marker) asks for that moment.
    void setCursorSeconds(double seconds);
    double cursorSeconds() const { return m_cursorSeconds; }
    // Where the plot shows `seconds`, in viewport coordinates, halfway up (for tests).
    QPoint positionOfSeconds(double seconds) const;
    void setTitle(const QString &title);
    // Names the chart and its channel list for screen readers and What's This ("live", "recorded take").
    void describe(const QString &what, const QString &whatsThis);
    // The colours behind the channel lines (every stop of a gradient; the
    // contrast of the channel colours is measured against each).
    QList<QColor> plotBackgrounds() const;
    QColor listBackground() const;

    int visibleChannelCount() const;
    quint64 redrawCount() const { return m_redraws; }
    int trimFirst() const { return m_trimFirst; }
    int trimLast() const { return m_trimLast; }
    // Where a trim marker (0: start, 1: end) is drawn, in the chart view's
    // viewport coordinates, halfway up the plot; (-1, -1) when there is none.
    QPoint trimMarkerPosition(int marker) const;
    QWidget *plotViewport() const;

    static constexpr int markerGrabPixels = 6;

signals:
    // The user dragged a trim marker; the range is [firstFrame, lastFrame].
    void trimDragged(int firstFrame, int lastFrame);
    // The user pressed or dragged in a plot with a cursor.
    void cursorPlaced(double seconds);

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    void redraw();
    void onItemChanged(QListWidgetItem *item);
    void updateTrimMarkers();
    void updateCursor();
    int markerNear(const QPoint &viewportPos) const; // -1, 0 or 1
    int frameAt(const QPoint &viewportPos) const;

    QChart *m_chart = nullptr;
    QChartView *m_view = nullptr;
    QValueAxis *m_x = nullptr;
    QValueAxis *m_y = nullptr;
    QListWidget *m_channelList = nullptr;
    QTimer *m_timer = nullptr;
    std::vector<QLineSeries *> m_series;
    QLineSeries *m_trimStart = nullptr;
    QLineSeries *m_trimEnd = nullptr;
    std::deque<std::vector<double>> m_window;
    quint64 m_totalFrames = 0;
    double m_rate = 100.0;
    double m_windowSeconds = 5.0;
    bool m_dirty = false;
    bool m_review = false;
    quint64 m_redraws = 0;
    double m_minY = 0.0;
    double m_maxY = 1.0;
    int m_trimFirst = -1;
    int m_trimLast = -1;
    int m_dragging = -1; // the marker being dragged
    QLineSeries *m_cursor = nullptr;
    double m_cursorSeconds = -1.0;
    bool m_placingCursor = false; // the mouse is down in a plot with a cursor
};

} // namespace motiondex
