#include "abstracttool.h"

#include "canvas/floorgeometry.h"
#include "canvas/floorview.h"
#include "canvas/snapper.h"
#include "canvas/floorscene.h"
#include "canvas/shownlevel.h"
#include "canvas/tooloverlay.h"
#include "editing/additem.h"
#include "editing/editordocument.h"

#include <QKeyEvent>
#include <QMouseEvent>

namespace musb::ui {

ToolEvent ToolEvent::from(const FloorView &view, const QMouseEvent &event)
{
    ToolEvent e;
    e.view = event.position().toPoint();
    e.map = view.mapToScene(e.view);
    e.button = event.button();
    e.modifiers = event.modifiers();
    e.pixelsPerMetre = view.pixelsPerMetre();
    return e;
}

AbstractTool::AbstractTool(EditorContext context, const QString &name, const QIcon &icon,
                           const QKeySequence &shortcut, QObject *parent)
    : QObject(parent)
    , m_ctx(context)
    , m_name(name)
    , m_icon(icon)
    , m_shortcut(shortcut)
{}

void AbstractTool::activate()
{
    m_ctx.overlay->clear();
    m_ctx.overlay->commit();
}

void AbstractTool::deactivate()
{
    abort();
    m_ctx.overlay->clear();
    m_ctx.overlay->commit();
}

void AbstractTool::mouseDoubleClicked(const ToolEvent &event)
{
    mousePressed(event);
}

bool AbstractTool::keyPressed(QKeyEvent *event)
{
    if (event->key() == Qt::Key_Escape) {
        abort();
        return true;
    }
    return false;
}

void AbstractTool::cursorLeft()
{
    showSnapMarker(false);
    m_ctx.overlay->commit();
}

QPointF AbstractTool::snapped(const ToolEvent &event, const std::vector<QPointF> &ignore)
{
    const SnapResult r = m_ctx.snapper->snap(m_ctx.document->home(), event.map, event.pixelsPerMetre,
                                             event.modifiers, ignore);
    m_lastSnap = r.point;
    m_lastSnapVisible = r.kind == SnapResult::Kind::Vertex || r.kind == SnapResult::Kind::Edge;
    return r.point;
}

void AbstractTool::showSnapMarker(bool visible)
{
    m_ctx.overlay->setSnapMarker(m_lastSnap, visible && m_lastSnapVisible);
}

bool AbstractTool::addRoom(const QPolygonF &vertices)
{
    musb::Region region;
    region.polygon = normalisedPolygon(vertices);
    if (vertices.size() < 3 || polygonArea(region) < 1e-6) {
        emit statusMessage(tr("A room needs at least three corners and some area."));
        return false;
    }
    doc::EditorDocument *document = m_ctx.document;
    region.id = document->uniqueFeatureId(QStringLiteral("room-")).toStdString();
    region.name = document->newRoomName(tr("Room %1"), QString::fromStdString(region.id).mid(5).toInt()).toStdString();
    region.classId = m_ctx.settings->newRoomClass.toStdString();
    region.level = m_ctx.scene->currentLevelId();
    if (region.classId.empty() && !document->home().classes.empty())
        region.classId = document->home().classes.front().id;
    document->undoStack()->push(new doc::AddRegion(document, std::move(region)));
    return true;
}

} // namespace musb::ui
