#include "selecttool.h"

#include "canvas/floorgeometry.h"
#include "canvas/floorscene.h"
#include "canvas/shownlevel.h"
#include "canvas/regionitem.h"
#include "canvas/snapper.h"
#include "canvas/tooloverlay.h"
#include "editing/editordocument.h"
#include "editing/featureedit.h"
#include "editing/removefeatures.h"

#include <QKeyEvent>

#include <set>

namespace musb::ui {

SelectTool::SelectTool(EditorContext context, QObject *parent)
    : AbstractTool(context, tr("Select and move"), QIcon(QStringLiteral(":/icons/tool-select.svg")),
                   QKeySequence(Qt::Key_S), parent)
{}

void SelectTool::mousePressed(const ToolEvent &event)
{
    if (event.button != Qt::LeftButton)
        return;
    FloorScene *scene = m_ctx.scene;
    m_press = event.map;
    const int door = scene->doorwayNear(event.map, event.pixels(6));
    const int region = door >= 0 ? -1 : scene->regionAt(event.map);
    QSet<QString> regions = scene->selectedRegions();
    QSet<QString> doors = scene->selectedDoorways();
    const bool add = event.modifiers & Qt::ShiftModifier;
    const bool toggle = event.modifiers & Qt::ControlModifier;
    if (door < 0 && region < 0) {
        m_state = State::RubberBand;
        m_band = QRectF(event.map, event.map);
        return;
    }
    const QString id = QString::fromStdString(door >= 0 ? m_ctx.document->home().doorways[static_cast<size_t>(door)].id
                                                        : m_ctx.document->home().regions[static_cast<size_t>(region)].id);
    QSet<QString> &set = door >= 0 ? doors : regions;
    if (toggle) {
        if (set.contains(id))
            set.remove(id);
        else
            set.insert(id);
    } else if (!set.contains(id)) {
        if (!add) {
            regions.clear();
            doors.clear();
        }
        set.insert(id);
    }
    scene->setSelection(regions, doors);
    if (toggle || door >= 0 || !scene->selectedRegions().contains(id))
        return;
    // Ready to move the selection: snap the reference point, ignore the selection's own vertices.
    m_state = State::Pressed;
    m_movingPoints.clear();
    for (int r : scene->selectedRegionIndices())
        for (QPointF p : openRing(m_ctx.document->home().regions[static_cast<size_t>(r)]))
            m_movingPoints.push_back(p);
    // The selection's vertex nearest to the press is what snaps while moving.
    m_anchor = event.map;
    double best = 1e300;
    for (QPointF p : m_movingPoints)
        if (distance(p, event.map) < best) {
            best = distance(p, event.map);
            m_anchor = p;
        }
}

void SelectTool::mouseMoved(const ToolEvent &event)
{
    switch (m_state) {
    case State::Idle:
        return;
    case State::RubberBand:
        updateRubberBand(event.map);
        return;
    case State::Pressed:
        if (distance(event.map, m_press) < event.pixels(3))
            return;
        m_state = State::Moving;
        m_mergeKey = doc::FeatureEdit::newMergeKey();
        m_start = snapshotSelection();
        [[fallthrough]];
    case State::Moving: {
        // The grabbed point snaps: it is what the user sees under the cursor.
        ToolEvent moved = event;
        moved.map = m_anchor + (event.map - m_press);
        pushMove(m_start, snapped(moved, m_movingPoints) - m_anchor, m_mergeKey);
        m_ctx.overlay->clear();
        showSnapMarker(true);
        m_ctx.overlay->commit();
        return;
    }
    }
}

void SelectTool::mouseReleased(const ToolEvent &event)
{
    if (m_state == State::RubberBand)
        finishRubberBand(event.modifiers);
    m_state = State::Idle;
    m_mergeKey = -1;
    m_ctx.overlay->clear();
    m_ctx.overlay->commit();
}

void SelectTool::updateRubberBand(QPointF at)
{
    m_band = QRectF(m_press, at).normalized();
    m_ctx.overlay->clear();
    m_ctx.overlay->addLine(QPolygonF(m_band), QColor(30, 100, 255), true, true, 1);
    m_ctx.overlay->commit();
}

void SelectTool::finishRubberBand(Qt::KeyboardModifiers modifiers)
{
    FloorScene *scene = m_ctx.scene;
    QSet<QString> regions, doors;
    if (modifiers & (Qt::ShiftModifier | Qt::ControlModifier)) {
        regions = scene->selectedRegions();
        doors = scene->selectedDoorways();
    }
    const musb::Home &home = m_ctx.document->home();
    const QPolygonF band(m_band);
    for (size_t i = 0; i < home.regions.size(); ++i) {
        const QPolygonF ring = openRing(home.regions[i]);
        if (!shownLevel(home, home.regions[i].level, scene->currentLevel()) || !ring.boundingRect().intersects(m_band)
            || ring.intersected(band).isEmpty())
            continue;
        const QString id = QString::fromStdString(home.regions[i].id);
        if (modifiers & Qt::ControlModifier)
            regions.remove(id);
        else
            regions.insert(id);
    }
    scene->setSelection(regions, doors);
}

SelectTool::Snapshot SelectTool::snapshotSelection() const
{
    const musb::Home &home = m_ctx.document->home();
    Snapshot s;
    std::set<std::string> ids;
    for (int r : m_ctx.scene->selectedRegionIndices()) {
        s.regions.emplace_back(r, home.regions[static_cast<size_t>(r)]);
        ids.insert(home.regions[static_cast<size_t>(r)].id);
    }
    for (size_t d = 0; d < home.doorways.size(); ++d)
        if (ids.count(home.doorways[d].between[0]) && ids.count(home.doorways[d].between[1]))
            s.doorways.emplace_back(static_cast<int>(d), home.doorways[d]);
    return s;
}

void SelectTool::pushMove(const Snapshot &from, QPointF delta, int mergeKey)
{
    if (from.regions.empty())
        return;
    std::vector<doc::FeatureEdit::RegionAfter> regions;
    for (const auto &[index, region] : from.regions)
        regions.emplace_back(index, withRing(region, openRing(region).translated(delta)));
    std::vector<doc::FeatureEdit::DoorwayAfter> doors;
    for (const auto &[index, original] : from.doorways) {
        musb::Doorway door = original;
        door.a = musb::Point(door.a.x() + delta.x(), door.a.y() + delta.y());
        door.b = musb::Point(door.b.x() + delta.x(), door.b.y() + delta.y());
        doors.emplace_back(index, door);
    }
    const int n = static_cast<int>(regions.size());
    m_ctx.document->undoStack()->push(new doc::MoveRegions(m_ctx.document, n == 1 ? tr("Move 1 room") : tr("Move %n rooms", nullptr, n),
                                                           std::move(regions), std::move(doors), mergeKey));
}

void SelectTool::moveSelection(QPointF delta)
{
    if (!delta.isNull())
        pushMove(snapshotSelection(), delta, -1);
}

void SelectTool::deleteSelection()
{
    const std::vector<int> r = m_ctx.scene->selectedRegionIndices();
    const std::vector<int> d = m_ctx.scene->selectedDoorwayIndices();
    if (r.empty() && d.empty())
        return;
    m_ctx.document->undoStack()->push(new doc::RemoveFeatures(m_ctx.document, std::set<int>(r.begin(), r.end()),
                                                              std::set<int>(d.begin(), d.end())));
}

bool SelectTool::keyPressed(QKeyEvent *event)
{
    const bool big = event->modifiers() & Qt::ShiftModifier;
    const double grid = m_ctx.snapper->isEnabled() && m_ctx.snapper->gridEnabled() ? m_ctx.snapper->gridSize()
                                                                                  : m_ctx.settings->nudgeStep;
    const double step = big ? 10 * grid : grid;
    switch (event->key()) {
    case Qt::Key_Left: moveSelection(QPointF(-step, 0)); return true;
    case Qt::Key_Right: moveSelection(QPointF(step, 0)); return true;
    case Qt::Key_Up: moveSelection(QPointF(0, step)); return true;
    case Qt::Key_Down: moveSelection(QPointF(0, -step)); return true;
    case Qt::Key_Delete:
    case Qt::Key_Backspace: deleteSelection(); return true;
    default: return AbstractTool::keyPressed(event);
    }
}

void SelectTool::deactivate()
{
    if (m_state != State::Idle)
        abort();
    m_ctx.overlay->clear();
    m_ctx.overlay->commit();
}

void SelectTool::abort()
{
    if (m_state == State::Moving) {
        // Moving back with the same merge key makes the step obsolete: the stack drops it.
        pushMove(m_start, QPointF(), m_mergeKey);
    } else if (m_state == State::Idle) {
        m_ctx.scene->clearFeatureSelection();
    }
    m_state = State::Idle;
    m_mergeKey = -1;
    m_ctx.overlay->clear();
    m_ctx.overlay->commit();
}

} // namespace musb::ui
