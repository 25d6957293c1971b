#include "connectoritem.h"

#include "shownlevel.h"

#include "model/home.h"

#include <QApplication>
#include <QFontMetricsF>
#include <QPainter>

namespace musb::ui {

namespace {

constexpr qreal kMark = 11; // the symbol's half size, pixels

} // namespace

ConnectorItem::ConnectorItem()
{
    setFlag(ItemIgnoresTransformations);
    setAcceptedMouseButtons(Qt::NoButton);
    setZValue(15); // above doorways (10), below the path (20)
}

void ConnectorItem::sync(const musb::Home &home, const musb::Connector &c, int stop)
{
    prepareGeometryChange();
    const musb::ConnectorStop &s = c.stops.at(static_cast<size_t>(stop));
    m_id = QString::fromStdString(c.id);
    m_stop = stop;
    m_level = levelOf(home, s.level);
    m_lift = c.isLift();
    m_barred = c.isLift() && !c.robotAllowed;
    QStringList to;
    for (const musb::ConnectorStop &other : c.stops)
        if (levelOf(home, other.level) != m_level)
            to << QString::fromStdString(home.levelName(levelOf(home, other.level)));
    const QString name = QString::fromStdString(c.name.empty() ? c.id : c.name);
    m_label = to.isEmpty() ? name : QStringLiteral("%1 → %2").arg(name, to.join(QStringLiteral(", ")));
    setPos(s.door.x(), s.door.y());
    const QFontMetricsF fm(QApplication::font());
    m_bounds = QRectF(-kMark - 2, -kMark - 2, kMark * 2 + 8 + fm.horizontalAdvance(m_label) + 8, kMark * 2 + 4)
                   .united(QRectF(-kMark - 2, -fm.height() / 2 - 3, 1, fm.height() + 6));
    update();
}

QRectF ConnectorItem::boundingRect() const
{
    return m_bounds;
}

void ConnectorItem::paint(QPainter *painter, const QStyleOptionGraphicsItem *, QWidget *)
{
    painter->setRenderHint(QPainter::Antialiasing);
    // The scene's y axis points up (metres); with transformations ignored the item still gets the
    // view's flip, so the symbol is drawn symmetric and the text unflipped below.
    const bool flipped = painter->worldTransform().m22() < 0;
    painter->save();
    if (flipped)
        painter->scale(1, -1);
    const QRectF box(-kMark, -kMark, 2 * kMark, 2 * kMark);
    painter->setPen(QPen(QColor(40, 60, 110), 1.5));
    painter->setBrush(m_barred ? QColor(200, 200, 200) : QColor(220, 232, 255));
    painter->drawRoundedRect(box, 3, 3);
    painter->setPen(QPen(QColor(40, 60, 110), 1.8));
    if (m_lift) { // ▲ over ▼
        painter->setBrush(QColor(40, 60, 110));
        painter->drawPolygon(QPolygonF{{-5, -1.5}, {5, -1.5}, {0, -8}});
        painter->drawPolygon(QPolygonF{{-5, 1.5}, {5, 1.5}, {0, 8}});
    } else { // three steps
        painter->drawPolyline(QPolygonF{{-7, 7}, {-7, 3}, {-2.5, 3}, {-2.5, -1.5}, {2, -1.5}, {2, -6}, {7, -6}});
    }
    const QFontMetricsF fm(painter->font());
    const QRectF text(kMark + 6, -fm.height() / 2 - 2, fm.horizontalAdvance(m_label) + 6, fm.height() + 4);
    painter->setPen(Qt::NoPen);
    painter->setBrush(QColor(255, 255, 255, 220));
    painter->drawRoundedRect(text, 3, 3);
    painter->setPen(QColor(30, 40, 80));
    painter->drawText(text, Qt::AlignCenter, m_label);
    painter->restore();
}

} // namespace musb::ui
