#include "robotposeitem.h"

#include <QGuiApplication>
#include <QFontMetricsF>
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

/// The robot at a fixed size on screen (it ignores the view's zoom): a body with a heading
/// arrow, and its label beside it, kept upright.
class RobotMarker final : public QGraphicsItem
{
public:
    explicit RobotMarker(QGraphicsItem *parent)
        : QGraphicsItem(parent)
    {
        setFlag(ItemIgnoresTransformations);
        setAcceptedMouseButtons(Qt::NoButton);
    }

    void setState(double yaw, bool live, const QString &label)
    {
        m_yaw = yaw;
        m_live = live;
        if (label != m_label)
            prepareGeometryChange();
        m_label = label;
        update();
    }

    QRectF boundingRect() const override
    {
        const QFontMetricsF fm(labelFont());
        return QRectF(-kRadius * 1.8, -kRadius * 1.8, kRadius * 3.6, kRadius * 3.6)
            .united(labelRect(fm).adjusted(-3, -2, 3, 2));
    }

    void paint(QPainter *painter, const QStyleOptionGraphicsItem *, QWidget *) override
    {
        painter->setRenderHint(QPainter::Antialiasing);
        const QColor body = m_live ? QColor(0x1f, 0x6f, 0xd1) : QColor(0x80, 0x80, 0x80);
        painter->save();
        // Screen y points down while the map's points up: the heading turns the other way here.
        painter->rotate(-m_yaw * 180.0 / std::numbers::pi);
        painter->setPen(QPen(Qt::white, 2.5));
        painter->setBrush(body);
        painter->drawRoundedRect(QRectF(-kRadius, -kRadius * 0.8, kRadius * 2, kRadius * 1.6), 3, 3);
        QPainterPath arrow;
        arrow.moveTo(kRadius * 1.8, 0);
        arrow.lineTo(kRadius * 0.7, -kRadius * 0.65);
        arrow.lineTo(kRadius * 0.7, kRadius * 0.65);
        arrow.closeSubpath();
        painter->setPen(QPen(body.darker(160), 1));
        painter->setBrush(m_live ? QColor(0xff, 0xb0, 0x00) : QColor(0xd0, 0xd0, 0xd0));
        painter->drawPath(arrow);
        painter->restore();
        const QFontMetricsF fm(labelFont());
        const QRectF r = labelRect(fm);
        painter->setPen(Qt::NoPen);
        painter->setBrush(QColor(255, 255, 255, 215));
        painter->drawRoundedRect(r.adjusted(-3, -1, 3, 1), 3, 3);
        painter->setFont(labelFont());
        painter->setPen(body.darker(130));
        painter->drawText(r, Qt::AlignCenter, m_label);
    }

private:
    static constexpr double kRadius = 9; // pixels

    static QFont labelFont()
    {
        QFont f;
        f.setBold(true);
        f.setPointSizeF(9);
        return f;
    }
    QRectF labelRect(const QFontMetricsF &fm) const
    {
        const double w = fm.horizontalAdvance(m_label) + 2;
        return {kRadius * 2 + 2, -fm.height() / 2, w, fm.height()};
    }

    double m_yaw = 0;
    bool m_live = false;
    QString m_label;
};

RobotPoseItem::RobotPoseItem(double radius, QGraphicsItem *parent)
    : QGraphicsObject(parent)
    , m_radius(radius)
    , m_marker(new RobotMarker(this))
{
    m_marker->setState(0, false, label());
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
    m_marker->setState(m_shownYaw, m_live, label());
    m_hasPose = true;
    setVisible(m_onLevel);
    ++m_moves;
}

void RobotPoseItem::setOnShownLevel(bool on)
{
    m_onLevel = on;
    setVisible(m_hasPose && on);
}

void RobotPoseItem::setLive(bool live)
{
    if (live == m_live)
        return;
    m_live = live;
    m_marker->setState(m_shownYaw, m_live, label());
    update();
}

QString RobotPoseItem::label() const
{
    return m_live ? tr("Robot") : tr("Robot (last seen)");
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
