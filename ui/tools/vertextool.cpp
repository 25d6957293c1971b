#include "vertextool.h"
#include "localeformat.h"

#include "canvas/floorview.h"

#include "canvas/floorgeometry.h"
#include "canvas/floorscene.h"
#include "canvas/shownlevel.h"
#include "canvas/tooloverlay.h"
#include "editing/editordocument.h"
#include "editing/featureedit.h"

#include <QKeyEvent>

namespace musb::ui {

namespace {
constexpr double kSame = doc::kSameVertex;

QPointF vertexOf(const musb::Home &home, const VertexTool::VertexRef &v)
{
    const auto &p = home.regions.at(static_cast<size_t>(v.first)).polygon.outer().at(static_cast<size_t>(v.second));
    return QPointF(p.x(), p.y());
}
} // namespace

VertexTool::VertexTool(EditorContext context, QObject *parent)
    : AbstractTool(context, tr("Edit vertices"), QIcon(QStringLiteral(":/icons/tool-vertices.svg")),
                   QKeySequence(Qt::Key_E), parent)
    , m_verbs(context.document)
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
    // The handles follow the geometry (an undo moves the vertex back): no stale handle stays.
    if (m_ctx.view && m_ctx.view->tool() == this)
        redraw();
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
        if (!shownLevel(home, home.regions[r].level, m_ctx.scene->currentLevel()))
            continue;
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
    m_move = m_verbs.beginMove(m_selected, detaches(event.modifiers));
    redraw();
}

void VertexTool::pushDrag(QPointF delta)
{
    m_verbs.moveBy(m_move, delta, m_mergeKey);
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
        pushDrag(snapped(moved, m_move.startPoints()) - m_grab);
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
            for (int v = 0; v < ring.size() && shownLevel(home, home.regions[r].level, m_ctx.scene->currentLevel()); ++v)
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
    const std::optional<VertexRef> inserted = m_verbs.insertVertexNear(p, tolerance, m_ctx.scene->currentLevel());
    if (!inserted)
        return;
    m_selected = {*inserted};
    redraw();
}

void VertexTool::deleteSelected(bool detach)
{
    if (m_selected.empty())
        return;
    const doc::VertexRemoval removal = m_verbs.removeVertices(m_selected, detach);
    if (!removal.removed) {
        emit statusMessage(tr("%1 would keep fewer than three corners: delete the room instead.")
                               .arg(QString::fromStdString(removal.tooFewCorners)));
        return;
    }
    m_selected.clear();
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
        o->addLabel(now, tr("%1, %2").arg(localeformat::number(now.x(), 2), localeformat::number(now.y(), 2)));
    }
    showSnapMarker(m_state == State::Dragging);
    o->commit();
}

} // namespace musb::ui
