// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include "motion_figure.h"

#include <QPointF>
#include <QString>
#include <QWidget>

namespace motiondex {

// One figure (motion_figure.h) drawn in 3-D with QPainter: an orthographic
// view that turns with the mouse (drag) and fits the whole take, so the figure
// stays in view as it moves. It shows the frame at the time it is given; the
// player (MotionPlayer) gives several views one clock.
class MotionView : public QWidget
{
    Q_OBJECT

public:
    explicit MotionView(QWidget *parent = nullptr);

    void setFigure(MotionFigure figure, const QString &title);
    const MotionFigure &figure() const { return m_figure; }
    const QString &title() const { return m_title; }
    // Seconds from the take's start; past its end the last frame stays.
    void setTime(double seconds);
    Eigen::Index frame() const { return m_frame; }
    double duration() const;              // seconds
    void setMessage(const QString &text); // instead of a figure: loading, or why not

    QSize sizeHint() const override { return {420, 420}; }

protected:
    void paintEvent(QPaintEvent *event) override;
    void mousePressEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;

private:
    QPointF project(const Eigen::Vector3d &point) const;

    MotionFigure m_figure;
    QString m_title;
    QString m_message;
    Eigen::Index m_frame = 0;
    Eigen::Vector3d m_centre = Eigen::Vector3d::Zero();
    double m_radius = 1.0;
    double m_yaw = 0.6;   // radians about the vertical
    double m_pitch = 0.3; // radians, looking down
    QPointF m_dragFrom;
};

} // namespace motiondex
