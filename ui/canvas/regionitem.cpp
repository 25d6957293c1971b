#include "regionitem.h"

#include "assignchanged.h"

#include "model/home.h"

#include <QFontMetrics>

#include <algorithm>
#include <QPainter>

namespace musb::ui {

RegionItem::RegionItem()
{
    setAcceptedMouseButtons(Qt::NoButton);
}

QPolygonF RegionItem::outline(const musb::Region &region)
{
    QPolygonF polygon;
    const auto &ring = region.polygon.outer();
    for (size_t i = 0; i + 1 < ring.size(); ++i)
        polygon << QPointF(ring[i].x(), ring[i].y());
    return polygon;
}

QString RegionItem::labelOf(const musb::Region &region)
{
    return QString::fromStdString(region.name.empty() ? region.id : region.name);
}

void RegionItem::sync(const musb::Region &region, const QColor &fill, const QString &subtitle)
{
    prepareGeometryChange();
    m_polygon = outline(region);
    m_bounds = m_polygon.boundingRect();
    m_fill = fill;
    m_id = QString::fromStdString(region.id);
    m_label = labelOf(region);
    m_subtitle = subtitle;
    m_barred = !region.robotAllowed;
    m_quiet = !region.robotQuiet.empty();
    update();
}

QRectF RegionItem::labelRect(const QRectF &device, const QFontMetricsF &fm, const QString &label,
                             const QString &subtitle, bool *twoLines)
{
    const qreal labelWidth = fm.horizontalAdvance(label);
    if (device.width() < labelWidth + 4 || device.height() < fm.height() + 2)
        return {};
    const qreal subtitleWidth = subtitle.isEmpty() ? 0 : fm.horizontalAdvance(subtitle);
    const bool two = !subtitle.isEmpty() && device.height() > 2 * fm.height() + 4 && device.width() > subtitleWidth + 4;
    if (twoLines)
        *twoLines = two;
    const qreal width = two ? std::max(labelWidth, subtitleWidth) : labelWidth;
    const qreal height = two ? 2 * fm.height() : fm.height();
    return {device.center() - QPointF(width / 2, height / 2), QSizeF(width, height)};
}

void RegionItem::setSelectedState(bool selected)
{
    if (!assignChanged(m_selected, selected))
        return;
    setZValue(selected ? 1 : 0);
    update();
}

void RegionItem::setProblem(Problem problem)
{
    if (assignChanged(m_problem, problem))
        update();
}

void RegionItem::setOverlayFill(const QColor &fill)
{
    if (assignChanged(m_overlay, fill))
        update();
}

bool RegionItem::contains(const QPointF &point) const
{
    return m_bounds.contains(point) && m_polygon.containsPoint(point, Qt::OddEvenFill);
}

QRectF RegionItem::boundingRect() const
{
    // Cosmetic outlines reach a few pixels outside the polygon.
    return m_bounds.adjusted(-0.25, -0.25, 0.25, 0.25);
}

QPainterPath RegionItem::shape() const
{
    QPainterPath path;
    path.addPolygon(m_polygon);
    path.closeSubpath();
    return path;
}

void RegionItem::setGhost(bool ghost)
{
    if (m_ghost == ghost)
        return;
    m_ghost = ghost;
    setZValue(ghost ? -20 : 0);
    update();
}

void RegionItem::paint(QPainter *painter, const QStyleOptionGraphicsItem *, QWidget *)
{
    if (m_ghost) {
        QPen pen(QColor(90, 110, 160, 150), 1.5, Qt::DashLine);
        pen.setCosmetic(true);
        painter->setPen(pen);
        painter->setBrush(QColor(120, 140, 190, 28));
        painter->drawPolygon(m_polygon);
        return;
    }
    painter->setBrush(fill());
    QPen pen(QColor(60, 60, 60), 1);
    pen.setCosmetic(true);
    painter->setPen(pen);
    painter->drawPolygon(m_polygon);
    if (m_barred || m_quiet) {
        QBrush hatch(QColor(90, 90, 90, m_barred ? 200 : 120),
                     m_barred ? Qt::DiagCrossPattern : Qt::BDiagPattern);
        hatch.setTransform(QTransform::fromScale(1 / painter->worldTransform().m11(),
                                                 1 / painter->worldTransform().m22()));
        painter->setBrush(hatch);
        painter->setPen(Qt::NoPen);
        painter->drawPolygon(m_polygon);
    }
    if (m_problem != Problem::None || m_selected) {
        QPen outline(m_problem == Problem::Error ? QColor(220, 20, 20) : QColor(245, 140, 0),
                     m_problem == Problem::Error ? 3 : 2.5, Qt::DashLine);
        if (m_selected)
            outline = QPen(QColor(30, 100, 255), 3);
        outline.setCosmetic(true);
        painter->setPen(outline);
        painter->setBrush(Qt::NoBrush);
        painter->drawPolygon(m_polygon);
    }

    // Labels in screen pixels, only where they fit inside the room.
    const QTransform toDevice = painter->worldTransform();
    const QRectF device = toDevice.mapRect(m_bounds);
    const QFontMetricsF fm(painter->font());
    bool two = false;
    const QRectF block = labelRect(device, fm, m_label, m_subtitle, &two);
    if (block.isNull())
        return;
    painter->save();
    painter->resetTransform();
    painter->setPen(QColor(20, 20, 20));
    const QRectF text(device.left(), block.top(), device.width(), fm.height());
    painter->drawText(text, Qt::AlignCenter, m_label);
    if (two) {
        QFont small = painter->font();
        small.setItalic(true);
        painter->setFont(small);
        painter->setPen(QColor(70, 70, 70));
        painter->drawText(text.translated(0, fm.height()), Qt::AlignCenter, m_subtitle);
    }
    painter->restore();
}

} // namespace musb::ui
