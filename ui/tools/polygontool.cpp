#include "polygontool.h"
#include "localeformat.h"

#include "canvas/floorgeometry.h"
#include "canvas/tooloverlay.h"

#include <QKeyEvent>
#include <QRegularExpression>

#include <cmath>
#include <numbers>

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
    if (typeKey(event))
        return true;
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

/// Keys that type a corner, and Enter, Backspace and Esc while something is typed.
bool PolygonTool::typeKey(QKeyEvent *event)
{
    static const QString typing = QStringLiteral("0123456789.,;-+<@ ");
    const QString text = event->text();
    const bool noCommand = !(event->modifiers() & (Qt::ControlModifier | Qt::AltModifier | Qt::MetaModifier));
    if (noCommand && text.size() == 1 && typing.contains(text) && !(m_typed.isEmpty() && text == u" ")) {
        m_typed += text;
        redraw();
        return true;
    }
    if (m_typed.isEmpty())
        return false;
    switch (event->key()) {
    case Qt::Key_Return:
    case Qt::Key_Enter:
        placeTyped();
        return true;
    case Qt::Key_Backspace:
        m_typed.chop(1);
        redraw();
        return true;
    case Qt::Key_Escape:
        m_typed.clear(); // Esc drops the typing first, the polygon only with a second Esc
        redraw();
        return true;
    default:
        return false;
    }
}

void PolygonTool::placeTyped()
{
    const std::optional<QPointF> p = parseCorner(m_typed, m_points.isEmpty() ? std::nullopt : std::optional(m_points.back()));
    if (!p) {
        emit statusMessage(m_points.isEmpty() && m_typed.trimmed().startsWith(u'@')
                               ? tr("The first corner needs x, y: there is no corner yet to measure from.")
                               : tr("Type x, y (metres), @dx, dy from the last corner, or length<angle (degrees)."));
        return;
    }
    m_typed.clear();
    if (m_points.size() >= 3 && distance(*p, m_points.front()) < 1e-9) {
        finish();
        return;
    }
    if (m_points.isEmpty() || distance(*p, m_points.back()) >= 1e-9)
        m_points << *p;
    m_cursor = *p;
    redraw();
}

std::optional<QPointF> PolygonTool::parseCorner(const QString &text, std::optional<QPointF> last)
{
    QString t = text.trimmed();
    const bool relative = t.startsWith(u'@');
    if (relative)
        t = t.mid(1).trimmed();
    auto number = [](QString s, bool *ok) {
        const double v = s.trimmed().toDouble(ok);
        *ok = *ok && std::isfinite(v);
        return v;
    };
    bool ok1 = false, ok2 = false;
    if (t.contains(u'<')) {
        const QStringList parts = t.split(u'<');
        if (parts.size() != 2 || !last)
            return std::nullopt;
        QString length = parts[0], angle = parts[1];
        length.replace(u',', u'.');
        angle.replace(u',', u'.');
        const double l = number(length, &ok1), a = number(angle, &ok2) * std::numbers::pi / 180;
        if (!ok1 || !ok2)
            return std::nullopt;
        return *last + QPointF(l * std::cos(a), l * std::sin(a));
    }
    QStringList parts;
    static const QRegularExpression spaces(QStringLiteral("\\s+"));
    if (t.contains(u';'))
        parts = t.replace(u',', u'.').split(u';');
    else if (t.count(u',') == 1)
        parts = t.split(u',');
    else
        parts = t.split(spaces, Qt::SkipEmptyParts); // "1,5 2,5": decimal commas, space between
    if (parts.size() != 2)
        return std::nullopt;
    const double x = number(parts[0].replace(u',', u'.'), &ok1), y = number(parts[1].replace(u',', u'.'), &ok2);
    if (!ok1 || !ok2)
        return std::nullopt;
    if (!relative)
        return QPointF(x, y);
    if (!last)
        return std::nullopt;
    return *last + QPointF(x, y);
}

void PolygonTool::abort()
{
    m_points.clear();
    m_typed.clear();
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
        if (m_points.size() >= 1 && m_typed.isEmpty())
            o->addLabel(m_cursor, tr("%1 m").arg(localeformat::number(distance(m_points.back(), m_cursor), 2)));
    }
    if (!m_typed.isEmpty())
        o->addLabel(m_cursor, tr("Next corner: %1").arg(m_typed));
    showSnapMarker(true);
    o->commit();
    if (!m_typed.isEmpty())
        emit statusMessage(tr("Next corner: %1 — Enter places it (x, y; @dx, dy; or length<angle), Esc clears it.").arg(m_typed));
    else
        emit statusMessage(m_points.isEmpty() ? tr("Click the first corner of the room, or type x, y and press Enter.")
                                              : tr("%n corner(s). Click the first corner or press Enter to close, "
                                                   "Backspace removes the last, Esc cancels; or type the next corner.",
                                                   nullptr, static_cast<int>(m_points.size())));
}

} // namespace musb::ui
