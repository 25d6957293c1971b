#include "tooloverlay.h"

#include <QFontMetrics>
#include <QPainter>

namespace musb::ui {

ToolOverlay::ToolOverlay()
{
    setZValue(1000);
    setAcceptedMouseButtons(Qt::NoButton);
}

void ToolOverlay::clear()
{
    m_lines.clear();
    m_handles.clear();
    m_labels.clear();
    m_snapVisible = false;
}

void ToolOverlay::addLine(const QPolygonF &points, const QColor &color, bool closed, bool dashed,
                          double width)
{
    m_lines.push_back({points, color, closed, dashed, width});
}

void ToolOverlay::addHandle(QPointF point, HandleStyle style)
{
    m_handles.push_back({point, style});
}

void ToolOverlay::addLabel(QPointF point, const QString &text)
{
    m_labels.push_back({point, text});
}

void ToolOverlay::setSnapMarker(QPointF point, bool visible)
{
    m_snap = point;
    m_snapVisible = visible;
}

void ToolOverlay::commit()
{
    QRectF bounds;
    auto grow = [&](QPointF p) { bounds = bounds.united(QRectF(p, QSizeF(1e-9, 1e-9))); };
    for (const Line &l : m_lines)
        for (QPointF p : l.points)
            grow(p);
    for (const Handle &h : m_handles)
        grow(h.point);
    for (const Label &l : m_labels)
        grow(l.point);
    if (m_snapVisible)
        grow(m_snap);
    prepareGeometryChange();
    m_bounds = bounds;
    update();
}

void ToolOverlay::setPixelSize(double metres)
{
    prepareGeometryChange();
    m_pixel = metres;
}

QRectF ToolOverlay::boundingRect() const
{
    if (m_bounds.isNull())
        return {};
    // Handles and labels extend up to ~120 px beyond their anchor.
    const double m = 120 * m_pixel;
    return m_bounds.adjusted(-m, -m, m, m);
}

void ToolOverlay::paint(QPainter *painter, const QStyleOptionGraphicsItem *, QWidget *)
{
    const QTransform toDevice = painter->worldTransform();
    painter->save();
    painter->resetTransform();
    painter->setRenderHint(QPainter::Antialiasing);
    for (const Line &l : m_lines) {
        QPen pen(l.color, l.width);
        if (l.dashed)
            pen.setStyle(Qt::DashLine);
        painter->setPen(pen);
        painter->setBrush(Qt::NoBrush);
        const QPolygonF device = toDevice.map(l.points);
        if (l.closed)
            painter->drawPolygon(device);
        else
            painter->drawPolyline(device);
    }
    for (const Handle &h : m_handles) {
        const QPointF c = toDevice.map(h.point);
        const double r = h.style == HandleStyle::Normal ? 3.5 : 5;
        painter->setPen(QPen(QColor(20, 20, 20), 1));
        painter->setBrush(h.style == HandleStyle::Selected ? QColor(230, 60, 30)
                          : h.style == HandleStyle::Hover  ? QColor(255, 200, 0)
                                                           : QColor(255, 255, 255));
        painter->drawRect(QRectF(c.x() - r, c.y() - r, 2 * r, 2 * r));
    }
    if (m_snapVisible) {
        const QPointF c = toDevice.map(m_snap);
        painter->setPen(QPen(QColor(220, 0, 180), 2));
        painter->setBrush(Qt::NoBrush);
        painter->drawEllipse(c, 7, 7);
        painter->drawLine(c - QPointF(10, 0), c + QPointF(10, 0));
        painter->drawLine(c - QPointF(0, 10), c + QPointF(0, 10));
    }
    const QFontMetrics fm(painter->font());
    for (const Label &l : m_labels) {
        const QPointF c = toDevice.map(l.point) + QPointF(10, -10);
        const QRectF box = QRectF(fm.boundingRect(l.text)).translated(c).adjusted(-4, -2, 4, 2);
        painter->setPen(Qt::NoPen);
        painter->setBrush(QColor(255, 255, 255, 230));
        painter->drawRoundedRect(box, 3, 3);
        painter->setPen(Qt::black);
        painter->drawText(c, l.text);
    }
    painter->restore();
}

} // namespace musb::ui
