#include "editing/floorverbs.h"

#include "editing/editordocument.h"
#include "editing/featureedit.h"
#include "editing/floorrings.h"

#include <QCoreApplication>

#include <algorithm>
#include <cmath>
#include <limits>

namespace musb::doc {

namespace {

constexpr double kOnWall = 1e-4; ///< metres: a doorway end this close to an edge lies in that wall

// The texts come marked QT_TRANSLATE_(N_)NOOP with this context, so that lupdate finds them.
QString verbText(const char *source, int n = -1)
{
    return QCoreApplication::translate("musb::doc::FloorVerbs", source, nullptr, n);
}

bool coincide(QPointF a, QPointF b)
{
    return std::abs(a.x() - b.x()) < kSameVertex && std::abs(a.y() - b.y()) < kSameVertex;
}

QPointF toQPoint(const musb::Point &p)
{
    return QPointF(p.x(), p.y());
}

QLineF edgeOf(const QPolygonF &ring, int i)
{
    return QLineF(ring[i], ring[(i + 1) % static_cast<int>(ring.size())]);
}

/// The nearest point of the ring's boundary to p.
QPointF nearestOnRing(const QPolygonF &ring, QPointF p)
{
    QPointF best = p;
    double bestDistance = std::numeric_limits<double>::infinity();
    for (int i = 0; i < ring.size(); ++i) {
        const QPointF q = project(p, edgeOf(ring, i));
        if (distance(q, p) < bestDistance) {
            bestDistance = distance(q, p);
            best = q;
        }
    }
    return best;
}

/// Of a doorway's two rooms, the one among `touched` (its walls are the ones that changed).
const std::string &ownerOf(const musb::Doorway &door, const musb::Home &home, const std::map<int, QPolygonF> &touched)
{
    return touched.count(home.regionIndex(door.between[0])) ? door.between[0] : door.between[1];
}

/// The level index of region r (an unknown level: the first): corners and walls are shared
/// within one level only, since the levels' plans overlap (SPEC §14).
int levelOfRegion(const musb::Home &home, size_t r)
{
    return std::max(0, home.levelIndex(home.regions[r].level));
}

} // namespace

FloorVerbs::FloorVerbs(EditorDocument *document)
    : m_doc(document)
{}

QPointF FloorVerbs::vertexAt(const VertexRef &v) const
{
    return toQPoint(m_doc->home().regions.at(static_cast<size_t>(v.first)).polygon.outer().at(static_cast<size_t>(v.second)));
}

VertexSet FloorVerbs::withShared(const VertexSet &vertices) const
{
    VertexSet out = vertices;
    const musb::Home &home = m_doc->home();
    std::vector<std::pair<QPointF, int>> points; // with its level
    for (const VertexRef &v : vertices)
        points.emplace_back(vertexAt(v), levelOfRegion(home, static_cast<size_t>(v.first)));
    for (size_t r = 0; r < home.regions.size(); ++r) {
        const QPolygonF ring = openRing(home.regions[r]);
        const int level = levelOfRegion(home, r);
        for (int v = 0; v < ring.size(); ++v)
            for (const auto &[p, pointLevel] : points)
                if (pointLevel == level && coincide(ring[v], p))
                    out.insert({static_cast<int>(r), v});
    }
    return out;
}

VertexMove FloorVerbs::beginMove(const VertexSet &vertices, bool detach) const
{
    const musb::Home &home = m_doc->home();
    VertexMove move;
    move.m_vertices = detach ? vertices : withShared(vertices);
    std::set<std::string> ids;
    for (const VertexRef &v : move.m_vertices) {
        move.m_points.push_back(vertexAt(v));
        move.m_regions.emplace(v.first, home.regions[static_cast<size_t>(v.first)]);
        ids.insert(home.regions[static_cast<size_t>(v.first)].id);
    }
    for (size_t d = 0; d < home.doorways.size(); ++d)
        if (ids.count(home.doorways[d].between[0]) || ids.count(home.doorways[d].between[1]))
            move.m_doorways.emplace(static_cast<int>(d), home.doorways[d]);
    return move;
}

void FloorVerbs::moveBy(const VertexMove &move, QPointF delta, int mergeKey) const
{
    if (move.isEmpty())
        return;
    const musb::Home &home = m_doc->home();
    std::map<int, QPolygonF> rings;
    for (const auto &[r, region] : move.m_regions)
        rings[r] = openRing(region);
    for (const VertexRef &v : move.m_vertices)
        rings[v.first][v.second] += delta;
    std::vector<FeatureEdit::RegionAfter> regions;
    for (const auto &[r, ring] : rings)
        regions.emplace_back(r, withRing(move.m_regions.at(r), ring));

    // Doorway ends follow: on a moved vertex they move with it; on an edge that changed they
    // keep their place along it, so that a doorway stays in its wall.
    auto follow = [&](const musb::Point &end, const std::string &regionId) -> QPointF {
        const QPointF p = toQPoint(end);
        for (QPointF q : move.m_points)
            if (distance(p, q) < kSameVertex)
                return p + delta;
        const int r = home.regionIndex(regionId);
        if (!move.m_regions.count(r))
            return p;
        const QPolygonF before = openRing(move.m_regions.at(r));
        const QPolygonF &after = rings.at(r);
        for (int i = 0; i < before.size(); ++i) {
            double t = 0;
            if (distance(project(p, edgeOf(before, i), &t), p) < kOnWall) {
                const QLineF moved = edgeOf(after, i);
                return moved.p1() + t * (moved.p2() - moved.p1());
            }
        }
        return p;
    };
    std::vector<FeatureEdit::DoorwayAfter> doors;
    for (const auto &[d, start] : move.m_doorways) {
        musb::Doorway door = start;
        const std::string &owner = ownerOf(door, home, rings);
        const QPointF a = follow(door.a, owner), b = follow(door.b, owner);
        door.a = musb::Point(a.x(), a.y());
        door.b = musb::Point(b.x(), b.y());
        doors.emplace_back(d, door);
    }
    const int n = static_cast<int>(move.m_vertices.size());
    const QString text = n == 1 ? verbText(QT_TRANSLATE_NOOP("musb::doc::FloorVerbs", "Move 1 vertex"))
                                : verbText(QT_TRANSLATE_N_NOOP("musb::doc::FloorVerbs", "Move %n vertices"), n);
    m_doc->undoStack()->push(new MoveVertices(m_doc, text, std::move(regions), std::move(doors), mergeKey));
}

bool FloorVerbs::moveVertex(VertexRef vertex, QPointF p, bool detach) const
{
    const musb::Home &home = m_doc->home();
    if (vertex.first < 0 || vertex.first >= static_cast<int>(home.regions.size()) || vertex.second < 0
        || vertex.second >= static_cast<int>(openRing(home.regions[static_cast<size_t>(vertex.first)]).size()))
        return false;
    const QPointF from = vertexAt(vertex);
    if (from == p)
        return false;
    moveBy(beginMove({vertex}, detach), p - from);
    return true;
}

std::optional<VertexRef> FloorVerbs::insertVertexNear(QPointF p, double tolerance, int level) const
{
    const musb::Home &home = m_doc->home();
    int bestRegion = -1, bestEdge = -1;
    QPointF at;
    double best = tolerance;
    for (size_t r = 0; r < home.regions.size(); ++r) {
        if (level >= 0 && levelOfRegion(home, r) != level)
            continue;
        const QPolygonF ring = openRing(home.regions[r]);
        for (int i = 0; i < ring.size(); ++i) {
            const QPointF q = project(p, edgeOf(ring, i));
            if (distance(q, p) < best) {
                best = distance(q, p);
                bestRegion = static_cast<int>(r);
                bestEdge = i;
                at = q;
            }
        }
    }
    if (bestRegion < 0)
        return std::nullopt;
    return insertVertex(bestRegion, bestEdge, at);
}

std::optional<VertexRef> FloorVerbs::insertVertex(int region, int edge, QPointF at) const
{
    const musb::Home &home = m_doc->home();
    if (region < 0 || region >= static_cast<int>(home.regions.size()))
        return std::nullopt;
    QPolygonF own = openRing(home.regions[static_cast<size_t>(region)]);
    if (edge < 0 || edge >= own.size())
        return std::nullopt;
    const QLineF e = edgeOf(own, edge);
    if (coincide(e.p1(), at) || coincide(e.p2(), at))
        return std::nullopt; // a vertex is there already
    own.insert(edge + 1, at);
    std::vector<FeatureEdit::RegionAfter> regions;
    regions.emplace_back(region, withRing(home.regions[static_cast<size_t>(region)], own));
    for (size_t r = 0; r < home.regions.size(); ++r) {
        if (static_cast<int>(r) == region || levelOfRegion(home, r) != levelOfRegion(home, static_cast<size_t>(region)))
            continue;
        QPolygonF ring = openRing(home.regions[r]);
        for (int i = 0; i < ring.size(); ++i) {
            double t = 0;
            if (distance(project(at, edgeOf(ring, i), &t), at) < kOnWall && t > kSameVertex && t < 1 - kSameVertex) {
                ring.insert(i + 1, at);
                regions.emplace_back(static_cast<int>(r), withRing(home.regions[r], ring));
                break;
            }
        }
    }
    m_doc->undoStack()->push(new ChangeRegion(m_doc, verbText(QT_TRANSLATE_NOOP("musb::doc::FloorVerbs", "Insert vertex")), std::move(regions), {}));
    return VertexRef{region, edge + 1};
}

VertexRemoval FloorVerbs::removeVertices(const VertexSet &vertices, bool detach) const
{
    VertexRemoval outcome;
    if (vertices.empty())
        return outcome;
    const musb::Home &home = m_doc->home();
    std::map<int, std::set<int>> doomed;
    for (const VertexRef &v : detach ? vertices : withShared(vertices))
        doomed[v.first].insert(v.second);
    std::map<int, QPolygonF> rings;
    for (const auto &[r, gone] : doomed) {
        const QPolygonF ring = openRing(home.regions.at(static_cast<size_t>(r)));
        if (ring.size() - static_cast<int>(gone.size()) < 3) {
            outcome.tooFewCorners = home.regions[static_cast<size_t>(r)].id;
            return outcome;
        }
        QPolygonF kept;
        for (int i = 0; i < ring.size(); ++i)
            if (!gone.count(i))
                kept << ring[i];
        rings[r] = kept;
    }
    std::vector<FeatureEdit::RegionAfter> regions;
    for (const auto &[r, ring] : rings)
        regions.emplace_back(r, withRing(home.regions[static_cast<size_t>(r)], ring));
    std::vector<FeatureEdit::DoorwayAfter> doors;
    for (size_t d = 0; d < home.doorways.size(); ++d) {
        const musb::Doorway &door = home.doorways[d];
        if (!rings.count(home.regionIndex(door.between[0])) && !rings.count(home.regionIndex(door.between[1])))
            continue;
        const QPolygonF &ring = rings.at(home.regionIndex(ownerOf(door, home, rings)));
        musb::Doorway after = door;
        for (musb::Point *end : {&after.a, &after.b}) {
            const QPointF p = toQPoint(*end), q = nearestOnRing(ring, p);
            if (distance(p, q) >= kOnWall)
                *end = musb::Point(q.x(), q.y());
        }
        if (!(after == door))
            doors.emplace_back(static_cast<int>(d), after);
    }
    const int n = static_cast<int>(vertices.size());
    const QString text = n == 1 ? verbText(QT_TRANSLATE_NOOP("musb::doc::FloorVerbs", "Delete 1 vertex"))
                                : verbText(QT_TRANSLATE_N_NOOP("musb::doc::FloorVerbs", "Delete %n vertices"), n);
    m_doc->undoStack()->push(new ChangeRegion(m_doc, text, std::move(regions), std::move(doors)));
    outcome.removed = true;
    return outcome;
}

} // namespace musb::doc
