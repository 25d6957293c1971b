#include "polygontool.h"

#include "canvas/floorgeometry.h"
#include "canvas/tooloverlay.h"

#include <QKeyEvent>

namespace musb::ui {

PolygonTool::PolygonTool(EditorContext context, QObject *parent)
    : AbstractTool(context, tr("Draw room polygon"), QIcon(QStringLiteral(":/icons/tool-polygon.svg")),
                   QKeySequence(Qt::Key_P), parent)
{}

void PolygonTool::mousePressed(const ToolEvent &event)
{
    if (event.button == Qt::RightButton) {
        finish();
        return;
    }
    if (event.button != Qt::LeftButton)
        return;
    const QPointF p = snapped(event);
    if (m_points.size() >= 3 && distance(event.map, m_points.front()) <= event.pixels(10)) {
        finish();
        return;
    }
    if (!m_points.isEmpty() && distance(p, m_points.back()) < 1e-9)
        return; // a double click's second press, or a click on the last corner
    m_points << p;
    m_cursor = p;
    redraw();
}

void PolygonTool::mouseMoved(const ToolEvent &event)
{
    m_cursor = snapped(event);
    m_overFirst = m_points.size() >= 3 && distance(event.map, m_points.front()) <= event.pixels(10);
    redraw();
}

void PolygonTool::mouseReleased(const ToolEvent &)
{}

void PolygonTool::mouseDoubleClicked(const ToolEvent &event)
{
    mousePressed(event);
}

bool PolygonTool::keyPressed(QKeyEvent *event)
{
    switch (event->key()) {
    case Qt::Key_Return:
    case Qt::Key_Enter:
        finish();
        return true;
    case Qt::Key_Backspace:
        if (!m_points.isEmpty())
            m_points.removeLast();
        redraw();
        return true;
    default:
        return AbstractTool::keyPressed(event);
    }
}

void PolygonTool::abort()
{
    m_points.clear();
    redraw();
}

void PolygonTool::finish()
{
    if (m_points.size() < 3) {
        emit statusMessage(tr("A room needs at least three corners."));
        return;
    }
    if (addRoom(m_points))
        m_points.clear();
    redraw();
}

void PolygonTool::redraw()
{
    ToolOverlay *o = m_ctx.overlay;
    o->clear();
    if (!m_points.isEmpty()) {
        QPolygonF preview = m_points;
        preview << m_cursor;
        o->addLine(preview, QColor(30, 100, 255), m_points.size() >= 2, false, 2);
        for (int i = 0; i < m_points.size(); ++i)
            o->addHandle(m_points[i], i == 0 && m_overFirst ? ToolOverlay::HandleStyle::Hover
                                                            : ToolOverlay::HandleStyle::Normal);
        if (m_points.size() >= 1)
            o->addLabel(m_cursor, tr("%1 m").arg(distance(m_points.back(), m_cursor), 0, 'f', 2));
    }
    showSnapMarker(true);
    o->commit();
    emit statusMessage(m_points.isEmpty() ? tr("Click the first corner of the room.")
                                          : tr("%n corner(s). Click the first corner or press Enter to close, "
                                               "Backspace removes the last, Esc cancels.", nullptr,
                                               static_cast<int>(m_points.size())));
}

} // namespace musb::ui
