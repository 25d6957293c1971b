#include "robotposeitem.h"

#include <QGuiApplication>
#include <QPainter>
#include <QPainterPath>
#include <QScreen>

#include <cmath>
#include <numbers>

namespace musb::ui {

namespace {

/// One frame of the primary screen (16 ms at 60 Hz; offscreen reports no rate).
int frameMs()
{
    const QScreen *screen = QGuiApplication::primaryScreen();
    const double hz = screen ? screen->refreshRate() : 60.0;
    return hz >= 10 && hz <= 1000 ? int(std::lround(1000.0 / hz)) : 16;
}

} // namespace

RobotPoseItem::RobotPoseItem(double radius, QGraphicsItem *parent)
    : QGraphicsObject(parent)
    , m_radius(radius)
{
    setAcceptedMouseButtons(Qt::NoButton);
    setZValue(500); // above rooms and doorways, below the tools' overlay
    setVisible(false); // until the first pose
    m_frame.setSingleShot(true);
    m_frame.setInterval(frameMs());
    connect(&m_frame, &QTimer::timeout, this, &RobotPoseItem::applyPending);
}

void RobotPoseItem::setPose(double x, double y, double yaw)
{
    m_pendingPos = QPointF(x, y);
    m_pendingYaw = yaw;
    // A flood costs one assignment per pose; the item moves once per frame.
    if (!m_frame.isActive())
        m_frame.start();
}

void RobotPoseItem::applyPending()
{
    setPos(m_pendingPos);
    m_shownYaw = m_pendingYaw;
    // The scene's y axis is the map's (the view flips it), so a rotation by yaw turns +x to heading.
    setRotation(m_pendingYaw * 180.0 / std::numbers::pi);
    setVisible(true);
    ++m_moves;
}

void RobotPoseItem::setLive(bool live)
{
    if (live == m_live)
        return;
    m_live = live;
    update();
}

QRectF RobotPoseItem::boundingRect() const
{
    const double r = m_radius * 1.6;
    return {-r, -r, 2 * r, 2 * r};
}

void RobotPoseItem::paint(QPainter *painter, const QStyleOptionGraphicsItem *, QWidget *)
{
    const QColor body = m_live ? QColor(0x1f, 0x6f, 0xd1) : QColor(0x80, 0x80, 0x80);
    painter->setRenderHint(QPainter::Antialiasing);
    // A halo keeps the robot visible over any room colour.
    painter->setPen(Qt::NoPen);
    painter->setBrush(QColor(255, 255, 255, 170));
    painter->drawEllipse(QPointF(0, 0), m_radius * 1.25, m_radius * 1.25);
    QPen outline(body.darker(140), 0);
    outline.setCosmetic(true);
    outline.setWidthF(2);
    painter->setPen(outline);
    painter->setBrush(m_live ? body : QColor(255, 255, 255, 0));
    painter->drawEllipse(QPointF(0, 0), m_radius, m_radius);
    // The heading: a wedge from the centre out past the rim along +x.
    QPainterPath wedge;
    wedge.moveTo(m_radius * 1.55, 0);
    wedge.lineTo(m_radius * 0.2, m_radius * 0.55);
    wedge.lineTo(m_radius * 0.45, 0);
    wedge.lineTo(m_radius * 0.2, -m_radius * 0.55);
    wedge.closeSubpath();
    painter->setBrush(m_live ? QColor(0xff, 0xb0, 0x00) : body);
    painter->drawPath(wedge);
}

} // namespace musb::ui
