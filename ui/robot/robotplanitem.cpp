#include "robotplanitem.h"

#include <QPainterPath>
#include <QPen>

namespace musb::ui {

RobotPlanItem::RobotPlanItem(QGraphicsItem *parent)
    : QGraphicsPathItem(parent)
{
    setPen(linePen());
    setBrush(Qt::NoBrush);
    setAcceptedMouseButtons(Qt::NoButton);
    setZValue(490); // over the preview's path, under the robot
    setVisible(false);
}

QPen RobotPlanItem::linePen()
{
    QPen pen(QColor(0x7b, 0x2f, 0xbf), 3, Qt::DashLine, Qt::RoundCap, Qt::RoundJoin);
    pen.setCosmetic(true); // the same width at any zoom
    return pen;
}

void RobotPlanItem::setPlanPath(const QPolygonF &path)
{
    m_path = path;
    QPainterPath p;
    p.addPolygon(path);
    setPath(p);
    setVisible(path.size() >= 2);
    ++m_plans;
}

} // namespace musb::ui
