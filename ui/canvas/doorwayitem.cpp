#include "doorwayitem.h"

#include "model/home.h"

#include <QPainter>

namespace musb::ui {

DoorwayItem::DoorwayItem()
{
    setZValue(10);
    setAcceptedMouseButtons(Qt::NoButton);
}

void DoorwayItem::sync(const musb::Doorway &doorway)
{
    prepareGeometryChange();
    m_line = QLineF(doorway.a.x(), doorway.a.y(), doorway.b.x(), doorway.b.y());
    m_id = QString::fromStdString(doorway.id);
    m_closed = doorway.closed;
    update();
}

void DoorwayItem::setSelectedState(bool selected)
{
    m_selected = selected;
    update();
}

void DoorwayItem::setProblem(Problem problem)
{
    m_problem = problem;
    update();
}

QRectF DoorwayItem::boundingRect() const
{
    return QRectF(m_line.p1(), m_line.p2()).normalized().adjusted(-0.4, -0.4, 0.4, 0.4);
}

void DoorwayItem::paint(QPainter *painter, const QStyleOptionGraphicsItem *, QWidget *)
{
    auto stroke = [&](const QColor &color, double width, Qt::PenStyle style = Qt::SolidLine) {
        QPen pen(color, width, style, Qt::FlatCap);
        pen.setCosmetic(true);
        painter->setPen(pen);
        painter->drawLine(m_line);
    };
    if (m_selected)
        stroke(QColor(30, 100, 255), 11);
    if (m_problem != Problem::None)
        stroke(m_problem == Problem::Error ? QColor(220, 20, 20) : QColor(245, 140, 0), 9, Qt::DotLine);
    stroke(Qt::white, 6);
    stroke(m_closed ? QColor(200, 30, 30) : QColor(30, 150, 60), 4, m_closed ? Qt::DashLine : Qt::SolidLine);
    if (m_closed) {
        // Bars across the ends say "no passage" at every zoom.
        const QTransform toDevice = painter->worldTransform();
        const QLineF device = toDevice.map(m_line);
        const QLineF normal = device.normalVector().unitVector();
        const QPointF n = (normal.p2() - normal.p1()) * 7;
        painter->save();
        painter->resetTransform();
        painter->setPen(QPen(QColor(200, 30, 30), 3));
        painter->drawLine(device.p1() - n, device.p1() + n);
        painter->drawLine(device.p2() - n, device.p2() + n);
        painter->restore();
    }
}

} // namespace musb::ui
