#include "doorwaytool.h"

#include "canvas/floorscene.h"
#include "canvas/shownlevel.h"
#include "canvas/tooloverlay.h"
#include "editing/additem.h"
#include "editing/editordocument.h"
#include "editing/featureedit.h"

namespace musb::ui {

DoorwayTool::DoorwayTool(EditorContext context, QObject *parent)
    : AbstractTool(context, tr("Doorway"), QIcon(QStringLiteral(":/icons/tool-doorway.svg")),
                   QKeySequence(Qt::Key_D), parent)
{}

std::optional<musb::Doorway> DoorwayTool::doorwayAt(QPointF p, double tolerance, bool wholeEdge) const
{
    const musb::Home &home = m_ctx.document->home();
    const auto wall = sharedWallNear(home, m_ctx.scene->currentLevel(), p, tolerance);
    if (!wall)
        return std::nullopt;
    const QLineF s = wall->segment;
    const double length = s.length();
    const double width = m_ctx.settings->doorWidth;
    QPointF a = s.p1(), b = s.p2();
    if (!wholeEdge && length > width) {
        double t = 0;
        project(p, s, &t);
        const double from = std::clamp(t * length - width / 2, 0.0, length - width);
        const QPointF u = (s.p2() - s.p1()) / length;
        a = s.p1() + from * u;
        b = a + width * u;
    }
    musb::Doorway door;
    door.between[0] = home.regions[static_cast<size_t>(wall->a)].id;
    door.between[1] = home.regions[static_cast<size_t>(wall->b)].id;
    door.a = musb::Point(a.x(), a.y());
    door.b = musb::Point(b.x(), b.y());
    door.level = m_ctx.scene->currentLevelId();
    const QString base = QStringLiteral("door-%1-%2").arg(QString::fromStdString(door.between[0]),
                                                           QString::fromStdString(door.between[1]));
    door.id = (m_ctx.document->doorwayIndex(base) < 0 && m_ctx.document->regionIndex(base) < 0
                   ? base
                   : m_ctx.document->uniqueFeatureId(base + QLatin1Char('-')))
                  .toStdString();
    return door;
}

std::optional<DoorwayTool::EndRef> DoorwayTool::endNear(QPointF p, double tolerance) const
{
    std::optional<EndRef> best;
    double bestDistance = tolerance;
    const auto &doors = m_ctx.document->home().doorways;
    for (size_t d = 0; d < doors.size(); ++d)
        for (int end = 0; end < 2 && shownLevel(m_ctx.document->home(), doors[d].level, m_ctx.scene->currentLevel()); ++end) {
            const musb::Point &q = end == 0 ? doors[d].a : doors[d].b;
            const double dist = distance(p, QPointF(q.x(), q.y()));
            if (dist < bestDistance) {
                bestDistance = dist;
                best = EndRef{static_cast<int>(d), end};
            }
        }
    return best;
}

void DoorwayTool::mousePressed(const ToolEvent &event)
{
    if (event.button != Qt::LeftButton)
        return;
    const musb::Home &home = m_ctx.document->home();
    if (const auto end = endNear(event.map, event.pixels(8))) {
        const musb::Doorway &door = home.doorways[static_cast<size_t>(end->doorway)];
        const QPointF q = end->end == 0 ? QPointF(door.a.x(), door.a.y()) : QPointF(door.b.x(), door.b.y());
        const auto wall = sharedWallOf(home, home.regionIndex(door.between[0]), home.regionIndex(door.between[1]),
                                       q, musb::kDoorTolerance + 1e-6);
        if (wall) {
            m_dragging = true;
            m_end = *end;
            m_wall = *wall;
            m_startDoor = door;
            m_mergeKey = doc::FeatureEdit::newMergeKey();
            return;
        }
    }
    const bool whole = event.modifiers & Qt::ShiftModifier;
    if (auto door = doorwayAt(event.map, event.pixels(8), whole)) {
        m_ctx.document->undoStack()->push(new doc::AddDoorway(m_ctx.document, std::move(*door)));
        emit statusMessage(tr("Doorway placed."));
    } else {
        emit statusMessage(tr("Doorways go on a wall two rooms share: hover one until it lights up."));
    }
    redraw(event.map, event.pixels(8), whole);
}

void DoorwayTool::dragEnd(QPointF p)
{
    musb::Doorway door = m_startDoor;
    const QPointF q = project(p, m_wall.segment);
    (m_end.end == 0 ? door.a : door.b) = musb::Point(q.x(), q.y());
    m_ctx.document->undoStack()->push(new doc::ChangeDoorway(m_ctx.document, tr("Drag doorway end"), {},
                                                             {{m_end.doorway, door}}, m_mergeKey));
}

void DoorwayTool::mouseMoved(const ToolEvent &event)
{
    if (m_dragging)
        dragEnd(snapped(event));
    redraw(event.map, event.pixels(8), event.modifiers & Qt::ShiftModifier);
}

void DoorwayTool::mouseReleased(const ToolEvent &event)
{
    m_dragging = false;
    m_mergeKey = -1;
    redraw(event.map, event.pixels(8), event.modifiers & Qt::ShiftModifier);
}

void DoorwayTool::abort()
{
    if (m_dragging)
        m_ctx.document->undoStack()->push(new doc::ChangeDoorway(m_ctx.document, tr("Drag doorway end"), {},
                                                                 {{m_end.doorway, m_startDoor}}, m_mergeKey));
    m_dragging = false;
    m_mergeKey = -1;
    m_ctx.overlay->clear();
    m_ctx.overlay->commit();
}

void DoorwayTool::redraw(QPointF cursor, double tolerance, bool wholeEdge)
{
    ToolOverlay *o = m_ctx.overlay;
    o->clear();
    if (m_dragging) {
        o->addLine(QPolygonF({m_wall.segment.p1(), m_wall.segment.p2()}), QColor(255, 150, 0), false, false, 5);
    } else if (const auto end = endNear(cursor, tolerance)) {
        const musb::Doorway &door = m_ctx.document->home().doorways[static_cast<size_t>(end->doorway)];
        const musb::Point &q = end->end == 0 ? door.a : door.b;
        o->addHandle(QPointF(q.x(), q.y()), ToolOverlay::HandleStyle::Hover);
    } else if (const auto wall = sharedWallNear(m_ctx.document->home(), m_ctx.scene->currentLevel(), cursor, tolerance)) {
        o->addLine(QPolygonF({wall->segment.p1(), wall->segment.p2()}), QColor(255, 150, 0), false, false, 5);
        if (const auto door = doorwayAt(cursor, tolerance, wholeEdge))
            o->addLine(QPolygonF({QPointF(door->a.x(), door->a.y()), QPointF(door->b.x(), door->b.y())}),
                       QColor(30, 150, 60), false, true, 4);
    }
    showSnapMarker(m_dragging);
    o->commit();
}

} // namespace musb::ui
