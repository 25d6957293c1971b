#include "measuretool.h"
#include "localeformat.h"

#include "canvas/floorgeometry.h"
#include "canvas/tooloverlay.h"

namespace musb::ui {

MeasureTool::MeasureTool(EditorContext context, QObject *parent)
    : AbstractTool(context, tr("Measure distance"), QIcon(QStringLiteral(":/icons/tool-measure.svg")),
                   QKeySequence(Qt::Key_M), parent)
{}

double MeasureTool::length() const
{
    return m_state == State::Idle ? 0 : distance(m_from, m_to);
}

void MeasureTool::mousePressed(const ToolEvent &event)
{
    if (event.button != Qt::LeftButton)
        return;
    const QPointF p = snapped(event);
    if (m_state == State::Measuring) {
        m_to = p;
        m_state = State::Shown; // the second click of click–click
    } else {
        m_from = m_to = p;
        m_state = State::Measuring;
        m_dragged = false;
    }
    redraw();
}

void MeasureTool::mouseMoved(const ToolEvent &event)
{
    const QPointF p = snapped(event);
    if (m_state == State::Measuring) {
        m_dragged = m_dragged || distance(event.map, m_from) > event.pixels(3);
        m_to = p;
    }
    redraw();
}

void MeasureTool::mouseReleased(const ToolEvent &event)
{
    if (m_state == State::Measuring && m_dragged) {
        m_to = snapped(event);
        m_state = State::Shown;
    }
    redraw();
}

void MeasureTool::abort()
{
    m_state = State::Idle;
    redraw();
}

void MeasureTool::redraw()
{
    ToolOverlay *o = m_ctx.overlay;
    o->clear();
    if (m_state != State::Idle) {
        o->addLine(QPolygonF({m_from, m_to}), QColor(200, 0, 160), false, false, 2);
        o->addHandle(m_from);
        o->addHandle(m_to);
        const QString text = tr("%1 m").arg(localeformat::number(length(), 2));
        o->addLabel(m_to, text);
        emit statusMessage(tr("Distance: %1 (Δx %2 m, Δy %3 m)")
                               .arg(text)
                               .arg(localeformat::number(m_to.x() - m_from.x(), 2))
                               .arg(localeformat::number(m_to.y() - m_from.y(), 2)));
    }
    showSnapMarker(true);
    o->commit();
}

} // namespace musb::ui
