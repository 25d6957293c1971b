#include "rectangletool.h"
#include "localeformat.h"

#include "canvas/floorgeometry.h"
#include "canvas/tooloverlay.h"

namespace musb::ui {

RectangleTool::RectangleTool(EditorContext context, QObject *parent)
    : AbstractTool(context, tr("Draw rectangular room"), QIcon(QStringLiteral(":/icons/tool-rectangle.svg")),
                   QKeySequence(Qt::Key_R), parent)
{}

void RectangleTool::mousePressed(const ToolEvent &event)
{
    if (event.button != Qt::LeftButton)
        return;
    const QPointF p = snapped(event);
    if (m_state == State::WaitingForSecondCorner) {
        finish(p);
        return;
    }
    m_state = State::Dragging;
    m_first = m_cursor = p;
    redraw();
}

void RectangleTool::mouseMoved(const ToolEvent &event)
{
    m_cursor = snapped(event);
    redraw();
}

void RectangleTool::mouseReleased(const ToolEvent &event)
{
    if (m_state != State::Dragging)
        return;
    const QPointF p = snapped(event);
    if (distance(p, m_first) < event.pixels(3))
        m_state = State::WaitingForSecondCorner; // a click: the next click is the other corner
    else
        finish(p);
}

void RectangleTool::abort()
{
    m_state = State::Idle;
    redraw();
}

void RectangleTool::finish(QPointF corner)
{
    m_state = State::Idle;
    const QRectF r = QRectF(m_first, corner).normalized();
    addRoom(QPolygonF({r.bottomLeft(), r.bottomRight(), r.topRight(), r.topLeft()}));
    redraw();
}

void RectangleTool::redraw()
{
    ToolOverlay *o = m_ctx.overlay;
    o->clear();
    if (m_state != State::Idle) {
        const QRectF r = QRectF(m_first, m_cursor).normalized();
        o->addLine(QPolygonF(r), QColor(30, 100, 255), true, false, 2);
        o->addLabel(m_cursor, tr("%1 × %2 m").arg(localeformat::number(r.width(), 2), localeformat::number(r.height(), 2)));
    }
    showSnapMarker(true);
    o->commit();
}

} // namespace musb::ui
