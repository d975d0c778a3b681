// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "motion_view.h"

#include <QMouseEvent>
#include <QPainter>

#include <algorithm>
#include <cmath>

namespace motiondex {

namespace {

constexpr double kFallbackRate = 30.0; // a take whose source gave no rate plays at this many frames per second

} // namespace

MotionView::MotionView(QWidget *parent)
    : QWidget(parent)
{
    setObjectName(QStringLiteral("motionView"));
    setMinimumSize(240, 240);
    setAttribute(Qt::WA_OpaquePaintEvent);
    setToolTip(tr("Drag to turn the view"));
}

void MotionView::setFigure(MotionFigure figure, const QString &title)
{
    m_figure = std::move(figure);
    m_title = title;
    m_message.clear();
    m_frame = 0;
    // Fit every frame: the view does not jump as the figure walks across it.
    Eigen::Vector3d low = Eigen::Vector3d::Constant(HUGE_VAL), high = Eigen::Vector3d::Constant(-HUGE_VAL);
    for (Eigen::Index r = 0; r < m_figure.frameCount(); ++r)
        for (int p = 0; p < m_figure.pointCount(); ++p) {
            const Eigen::Vector3d v = m_figure.point(r, p);
            if (v.allFinite()) {
                low = low.cwiseMin(v);
                high = high.cwiseMax(v);
            }
        }
    if ((high.array() >= low.array()).all()) {
        m_centre = 0.5 * (low + high);
        m_radius = std::max(0.5 * (high - low).norm(), 1e-6);
    }
    update();
}

void MotionView::setMessage(const QString &text)
{
    m_message = text;
    update();
}

double MotionView::duration() const
{
    const double rate = m_figure.frameRate > 0.0 ? m_figure.frameRate : kFallbackRate;
    return m_figure.frameCount() > 0 ? double(m_figure.frameCount() - 1) / rate : 0.0;
}

void MotionView::setTime(double seconds)
{
    if (m_figure.frameCount() == 0)
        return;
    const double rate = m_figure.frameRate > 0.0 ? m_figure.frameRate : kFallbackRate;
    const auto frame = std::clamp<Eigen::Index>(Eigen::Index(std::lround(std::max(0.0, seconds) * rate)), 0,
                                                m_figure.frameCount() - 1);
    if (frame != m_frame) {
        m_frame = frame;
        update();
    }
}

QPointF MotionView::project(const Eigen::Vector3d &point) const
{
    const Eigen::Vector3d v = point - m_centre;
    // Turn about the vertical (y), then tilt about the screen's horizontal.
    const double x = std::cos(m_yaw) * v.x() - std::sin(m_yaw) * v.z();
    const double z = std::sin(m_yaw) * v.x() + std::cos(m_yaw) * v.z();
    const double y = std::cos(m_pitch) * v.y() - std::sin(m_pitch) * z;
    const double scale = 0.45 * std::min(width(), height()) / m_radius;
    return {width() / 2.0 + scale * x, height() / 2.0 - scale * y};
}

void MotionView::paintEvent(QPaintEvent *)
{
    QPainter painter(this);
    painter.fillRect(rect(), palette().base());
    painter.setRenderHint(QPainter::Antialiasing);
    if (!m_message.isEmpty() || m_figure.frameCount() == 0) {
        painter.setPen(palette().text().color());
        painter.drawText(rect().adjusted(8, 8, -8, -8), Qt::AlignCenter | Qt::TextWordWrap, m_message);
        return;
    }
    // The floor's axes under the centre, for orientation.
    painter.setPen(QPen(palette().mid().color(), 1.0, Qt::DashLine));
    const Eigen::Vector3d floor(m_centre.x(), m_centre.y() - m_radius, m_centre.z());
    const Eigen::Vector3d across = m_radius * Eigen::Vector3d::UnitX(), along = m_radius * Eigen::Vector3d::UnitZ();
    painter.drawLine(project(floor - across), project(floor + across));
    painter.drawLine(project(floor - along), project(floor + along));

    painter.setPen(QPen(QColor(0x3b, 0x6e, 0xa8), 2.0));
    for (int p = 0; p < m_figure.pointCount(); ++p) {
        const int parent = m_figure.parents[std::size_t(p)];
        if (parent >= 0)
            painter.drawLine(project(m_figure.point(m_frame, parent)), project(m_figure.point(m_frame, p)));
    }
    painter.setPen(Qt::NoPen);
    painter.setBrush(QColor(0xb0, 0x5a, 0x1e));
    for (int p = 0; p < m_figure.pointCount(); ++p) {
        const Eigen::Vector3d v = m_figure.point(m_frame, p);
        if (v.allFinite())
            painter.drawEllipse(project(v), 2.5, 2.5);
    }
    painter.setPen(palette().text().color());
    painter.drawText(rect().adjusted(8, 6, -8, -6), Qt::AlignLeft | Qt::AlignTop,
                     tr("%1\nframe %2 of %3 · %n point(s)", nullptr, m_figure.pointCount())
                         .arg(m_title)
                         .arg(m_frame + 1)
                         .arg(m_figure.frameCount()));
}

void MotionView::mousePressEvent(QMouseEvent *event)
{
    m_dragFrom = event->position();
}

void MotionView::mouseMoveEvent(QMouseEvent *event)
{
    const QPointF delta = event->position() - m_dragFrom;
    m_dragFrom = event->position();
    m_yaw += delta.x() * 0.01;
    m_pitch = std::clamp(m_pitch + delta.y() * 0.01, -1.5, 1.5);
    update();
}

} // namespace motiondex
