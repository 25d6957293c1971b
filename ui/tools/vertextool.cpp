#include "vertextool.h"

#include "canvas/floorgeometry.h"
#include "canvas/floorscene.h"
#include "canvas/tooloverlay.h"
#include "document/changeregion.h"
#include "document/editordocument.h"
#include "document/movevertices.h"

#include <QKeyEvent>

namespace musb::ui {

namespace {
constexpr double kSame = 1e-6; ///< metres: vertices this close are one shared vertex

QPointF vertexOf(const musb::Home &home, const VertexTool::VertexRef &v)
{
    const auto &p = home.regions.at(static_cast<size_t>(v.first)).polygon.outer().at(static_cast<size_t>(v.second));
    return QPointF(p.x(), p.y());
}
} // namespace

VertexTool::VertexTool(EditorContext context, QObject *parent)
    : AbstractTool(context, tr("Edit vertices"), QIcon(QStringLiteral(":/icons/tool-vertices.svg")),
                   QKeySequence(Qt::Key_E), parent)
{
    connect(m_ctx.document, &doc::EditorDocument::changed, this, &VertexTool::onDocumentChanged);
}

bool VertexTool::detaches(Qt::KeyboardModifiers modifiers)
{
    return (modifiers & Qt::ControlModifier) && (modifiers & Qt::ShiftModifier);
}

void VertexTool::onDocumentChanged(const doc::ChangeEvent &event)
{
    using Kind = doc::ChangeEvent::Kind;
    if (event.kind == Kind::Reset || event.kind == Kind::RegionInserted || event.kind == Kind::RegionRemoved) {
        m_selected.clear();
        m_hover.reset();
        m_hoverRegion = -1;
        if (m_state != State::Idle)
            m_state = State::Idle;
    } else if (event.kind == Kind::RegionChanged) {
        // A vertex removed by undo: drop selections past the ring's end.
        const int n = static_cast<int>(m_ctx.document->home().regions.at(static_cast<size_t>(event.index)).polygon.outer().size()) - 1;
        for (auto it = m_selected.begin(); it != m_selected.end();)
            it = it->first == event.index && it->second >= n ? m_selected.erase(it) : std::next(it);
    }
}

std::optional<VertexTool::VertexRef> VertexTool::vertexNear(QPointF p, double tolerance) const
{
    // Among coincident vertices, the one of the room the cursor is in: that is the one a
    // detaching drag pulls out of the shared corner.
    const int inside = m_ctx.scene->regionAt(p);
    std::optional<VertexRef> best;
    double bestDistance = tolerance;
    const musb::Home &home = m_ctx.document->home();
    for (size_t r = 0; r < home.regions.size(); ++r) {
        const auto &ring = home.regions[r].polygon.outer();
        for (size_t v = 0; v + 1 < ring.size(); ++v) {
            const double d = std::hypot(ring[v].x() - p.x(), ring[v].y() - p.y());
            const bool tie = best && std::abs(d - bestDistance) < kSame && static_cast<int>(r) == inside;
            if (d < bestDistance - kSame || (d < tolerance && (!best || tie))) {
                bestDistance = d;
                best = VertexRef{static_cast<int>(r), static_cast<int>(v)};
            }
        }
    }
    return best;
}

std::set<VertexTool::VertexRef> VertexTool::withShared(const std::set<VertexRef> &vertices, bool detach) const
{
    std::set<VertexRef> out = vertices;
    if (detach)
        return out;
    const musb::Home &home = m_ctx.document->home();
    std::vector<QPointF> points;
    for (const VertexRef &v : vertices)
        points.push_back(vertexOf(home, v));
    for (size_t r = 0; r < home.regions.size(); ++r) {
        const auto &ring = home.regions[r].polygon.outer();
        for (size_t v = 0; v + 1 < ring.size(); ++v)
            for (QPointF p : points)
                if (std::abs(ring[v].x() - p.x()) < kSame && std::abs(ring[v].y() - p.y()) < kSame)
                    out.insert({static_cast<int>(r), static_cast<int>(v)});
    }
    return out;
}

void VertexTool::mousePressed(const ToolEvent &event)
{
    if (event.button != Qt::LeftButton)
        return;
    m_press = event.map;
    const auto hit = vertexNear(event.map, event.pixels(8));
    if (!hit) {
        m_state = State::RubberBand;
        m_bandEnd = event.map;
        return;
    }
    if (!m_selected.count(*hit)) {
        if (!(event.modifiers & Qt::ShiftModifier) || detaches(event.modifiers))
            m_selected.clear();
        m_selected.insert(*hit);
    }
    m_grab = vertexOf(m_ctx.document->home(), *hit);
    m_state = State::Pressed;
    beginDrag(detaches(event.modifiers));
    redraw();
}

void VertexTool::beginDrag(bool detach)
{
    const musb::Home &home = m_ctx.document->home();
    m_moving = withShared(m_selected, detach);
    m_movingPoints.clear();
    m_startRegions.clear();
    m_startDoors.clear();
    std::set<std::string> ids;
    for (const VertexRef &v : m_moving) {
        m_movingPoints.push_back(vertexOf(home, v));
        m_startRegions.emplace(v.first, home.regions[static_cast<size_t>(v.first)]);
        ids.insert(home.regions[static_cast<size_t>(v.first)].id);
    }
    for (size_t d = 0; d < home.doorways.size(); ++d)
        if (ids.count(home.doorways[d].between[0]) || ids.count(home.doorways[d].between[1]))
            m_startDoors.emplace(static_cast<int>(d), home.doorways[d]);
}

void VertexTool::pushDrag(QPointF delta)
{
    const musb::Home &home = m_ctx.document->home();
    std::map<int, QPolygonF> rings;
    for (const auto &[r, region] : m_startRegions)
        rings[r] = openRing(region);
    for (const VertexRef &v : m_moving)
        rings[v.first][v.second] += delta;
    std::vector<doc::FeatureEdit::RegionAfter> regions;
    for (const auto &[r, ring] : rings)
        regions.emplace_back(r, withRing(m_startRegions.at(r), ring));

    // Doorway ends follow: on a moved vertex they move with it; on an edge that changed they
    // keep their place along it, so a doorway stays in its wall.
    auto follow = [&](const musb::Point &end, const std::string &regionId) -> QPointF {
        const QPointF p(end.x(), end.y());
        for (QPointF q : m_movingPoints)
            if (distance(p, q) < kSame)
                return p + delta;
        for (const auto &[r, region] : m_startRegions) {
            if (region.id != regionId)
                continue;
            const QPolygonF before = openRing(region);
            const QPolygonF &after = rings.at(r);
            for (int i = 0; i < before.size(); ++i) {
                const int j = (i + 1) % static_cast<int>(before.size());
                double t = 0;
                if (distance(project(p, QLineF(before[i], before[j]), &t), p) < 1e-4)
                    return after[i] + t * (after[j] - after[i]);
            }
        }
        return p;
    };
    std::vector<doc::FeatureEdit::DoorwayAfter> doors;
    for (const auto &[d, start] : m_startDoors) {
        musb::Doorway door = start;
        const std::string &owner = m_startRegions.count(home.regionIndex(door.between[0])) ? door.between[0] : door.between[1];
        const QPointF a = follow(door.a, owner), b = follow(door.b, owner);
        door.a = musb::Point(a.x(), a.y());
        door.b = musb::Point(b.x(), b.y());
        doors.emplace_back(d, door);
    }
    m_ctx.document->undoStack()->push(new doc::MoveVertices(m_ctx.document, tr("Move %n vertex(es)", nullptr,
                                                                               static_cast<int>(m_moving.size())),
                                                            std::move(regions), std::move(doors), m_mergeKey));
}

void VertexTool::mouseMoved(const ToolEvent &event)
{
    switch (m_state) {
    case State::Pressed:
        if (distance(event.map, m_press) < event.pixels(3))
            return;
        m_state = State::Dragging;
        m_mergeKey = doc::FeatureEdit::newMergeKey();
        [[fallthrough]];
    case State::Dragging: {
        ToolEvent moved = event;
        moved.map = m_grab + (event.map - m_press);
        pushDrag(snapped(moved, m_movingPoints) - m_grab);
        break;
    }
    case State::RubberBand:
        m_bandEnd = event.map;
        break;
    case State::Idle:
        m_hover = vertexNear(event.map, event.pixels(8));
        m_hoverRegion = m_hover ? m_hover->first : m_ctx.scene->regionAt(event.map);
        break;
    }
    redraw();
}

void VertexTool::mouseReleased(const ToolEvent &event)
{
    if (m_state == State::RubberBand) {
        if (!(event.modifiers & Qt::ShiftModifier))
            m_selected.clear();
        const QRectF band = QRectF(m_press, m_bandEnd).normalized();
        const musb::Home &home = m_ctx.document->home();
        for (size_t r = 0; r < home.regions.size(); ++r) {
            const QPolygonF ring = openRing(home.regions[r]);
            for (int v = 0; v < ring.size(); ++v)
                if (band.contains(ring[v]))
                    m_selected.insert({static_cast<int>(r), v});
        }
    }
    m_state = State::Idle;
    m_mergeKey = -1;
    redraw();
}

void VertexTool::mouseDoubleClicked(const ToolEvent &event)
{
    if (event.button != Qt::LeftButton)
        return;
    m_state = State::Idle; // the double click's first press began a rubber band
    if (vertexNear(event.map, event.pixels(8)))
        return;
    insertVertexAt(event.map, event.pixels(8));
}

void VertexTool::insertVertexAt(QPointF p, double tolerance)
{
    const musb::Home &home = m_ctx.document->home();
    // The nearest edge, then every region with an edge through the same point (a shared wall).
    int bestRegion = -1;
    QPointF at;
    double best = tolerance;
    for (size_t r = 0; r < home.regions.size(); ++r) {
        const QPolygonF ring = openRing(home.regions[r]);
        for (int i = 0; i < ring.size(); ++i) {
            const QPointF q = project(p, QLineF(ring[i], ring[(i + 1) % ring.size()]));
            if (distance(q, p) < best) {
                best = distance(q, p);
                bestRegion = static_cast<int>(r);
                at = q;
            }
        }
    }
    if (bestRegion < 0)
        return;
    std::vector<doc::FeatureEdit::RegionAfter> regions;
    int newIndex = -1;
    for (size_t r = 0; r < home.regions.size(); ++r) {
        QPolygonF ring = openRing(home.regions[r]);
        for (int i = 0; i < ring.size(); ++i) {
            const QLineF e(ring[i], ring[(i + 1) % ring.size()]);
            double t = 0;
            if (distance(project(at, e, &t), at) < 1e-4 && t > 1e-6 && t < 1 - 1e-6) {
                ring.insert(i + 1, at);
                if (static_cast<int>(r) == bestRegion)
                    newIndex = i + 1;
                regions.emplace_back(static_cast<int>(r), withRing(home.regions[r], ring));
                break;
            }
        }
    }
    if (regions.empty())
        return;
    m_ctx.document->undoStack()->push(new doc::ChangeRegion(m_ctx.document, tr("Insert vertex"), std::move(regions), {}));
    m_selected.clear();
    if (newIndex >= 0)
        m_selected.insert({bestRegion, newIndex});
    redraw();
}

void VertexTool::deleteSelected(bool detach)
{
    if (m_selected.empty())
        return;
    const musb::Home &home = m_ctx.document->home();
    std::map<int, std::set<int>> doomed;
    for (const VertexRef &v : withShared(m_selected, detach))
        doomed[v.first].insert(v.second);
    std::vector<doc::FeatureEdit::RegionAfter> regions;
    for (const auto &[r, vertices] : doomed) {
        const QPolygonF ring = openRing(home.regions[static_cast<size_t>(r)]);
        if (ring.size() - static_cast<int>(vertices.size()) < 3) {
            emit statusMessage(tr("%1 would keep fewer than three corners: delete the room instead.")
                                   .arg(QString::fromStdString(home.regions[static_cast<size_t>(r)].id)));
            return;
        }
        QPolygonF kept;
        for (int i = 0; i < ring.size(); ++i)
            if (!vertices.count(i))
                kept << ring[i];
        regions.emplace_back(r, withRing(home.regions[static_cast<size_t>(r)], kept));
    }
    m_selected.clear();
    m_ctx.document->undoStack()->push(new doc::ChangeRegion(m_ctx.document, tr("Delete vertices"), std::move(regions), {}));
    redraw();
}

bool VertexTool::keyPressed(QKeyEvent *event)
{
    if (event->key() == Qt::Key_Delete || event->key() == Qt::Key_Backspace) {
        deleteSelected(detaches(event->modifiers()));
        return true;
    }
    return AbstractTool::keyPressed(event);
}

void VertexTool::abort()
{
    if (m_state == State::Dragging)
        pushDrag(QPointF()); // back to the start with the same merge key: the step disappears
    else if (m_state == State::Idle)
        m_selected.clear();
    m_state = State::Idle;
    m_mergeKey = -1;
    redraw();
}

void VertexTool::redraw()
{
    ToolOverlay *o = m_ctx.overlay;
    o->clear();
    const musb::Home &home = m_ctx.document->home();
    std::set<int> shown;
    if (m_hoverRegion >= 0 && m_hoverRegion < static_cast<int>(home.regions.size()))
        shown.insert(m_hoverRegion);
    for (const VertexRef &v : m_selected)
        shown.insert(v.first);
    for (int r : shown) {
        const QPolygonF ring = openRing(home.regions[static_cast<size_t>(r)]);
        for (int v = 0; v < ring.size(); ++v) {
            const VertexRef ref{r, v};
            o->addHandle(ring[v], m_selected.count(ref) ? ToolOverlay::HandleStyle::Selected
                                  : m_hover == ref      ? ToolOverlay::HandleStyle::Hover
                                                        : ToolOverlay::HandleStyle::Normal);
        }
    }
    if (m_state == State::RubberBand)
        o->addLine(QPolygonF(QRectF(m_press, m_bandEnd).normalized()), QColor(30, 100, 255), true, true, 1);
    if (m_state == State::Dragging) {
        const QPointF now = m_grab + (m_lastSnap - m_grab);
        o->addLabel(now, tr("%1, %2").arg(now.x(), 0, 'f', 2).arg(now.y(), 0, 'f', 2));
    }
    showSnapMarker(m_state == State::Dragging);
    o->commit();
}

} // namespace musb::ui
