#include "model/wallindex.h"

#include "model/geometry.h"

#include <algorithm>
#include <optional>

namespace musb {

namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;

namespace {

Box boxOf(const Point &a, const Point &b, Real margin = 0)
{
    return Box(Point(std::min(a.x(), b.x()) - margin, std::min(a.y(), b.y()) - margin),
               Point(std::max(a.x(), b.x()) + margin, std::max(a.y(), b.y()) + margin));
}

using Interval = std::pair<Real, Real>;

/// The part [t0, t1] of edge p–q that the opening covers, if it lies along the edge.
std::optional<Interval> openingOn(const Point &p, const Point &q, const Segment &door)
{
    constexpr Real tolerance = kDoorTolerance + 1e-6;
    if (std::abs(signedDistanceToLine(door.first, p, q)) > tolerance
        || std::abs(signedDistanceToLine(door.second, p, q)) > tolerance)
        return std::nullopt;
    const Real ta = projectionParameter(door.first, p, q);
    const Real tb = projectionParameter(door.second, p, q);
    const Real lo = std::max(Real(0), std::min(ta, tb));
    const Real hi = std::min(Real(1), std::max(ta, tb));
    if ((hi - lo) * distance(p, q) <= kGeometryEpsilon)
        return std::nullopt;
    return Interval{lo, hi};
}

/// Appends the pieces of p–q left after removing the intervals.
void appendWalls(const Point &p, const Point &q, std::vector<Interval> cuts, std::vector<Segment> &walls)
{
    std::sort(cuts.begin(), cuts.end());
    Real from = 0;
    const auto piece = [&](Real t0, Real t1) {
        if ((t1 - t0) * distance(p, q) > kGeometryEpsilon)
            walls.emplace_back(lerp(p, q, t0), lerp(p, q, t1));
    };
    for (const Interval &cut : cuts) {
        piece(from, cut.first);
        from = std::max(from, cut.second);
    }
    piece(from, 1);
}

} // namespace

WallIndex::WallIndex(const std::vector<Polygon> &polygons, const std::vector<Segment> &openings)
{
    std::vector<Entry> doorBoxes;
    for (size_t i = 0; i < openings.size(); ++i)
        doorBoxes.emplace_back(boxOf(openings[i].first, openings[i].second, kDoorTolerance + 1e-6),
                               static_cast<int>(i));
    const bgi::rtree<Entry, bgi::rstar<16>> doors(doorBoxes);
    for (const Polygon &polygon : polygons) {
        const std::vector<Point> v = openVertices(polygon.outer());
        for (size_t i = 0; i < v.size(); ++i) {
            const Point &p = v[i];
            const Point &q = v[(i + 1) % v.size()];
            std::vector<Interval> cuts;
            for (auto it = doors.qbegin(bgi::intersects(boxOf(p, q))); it != doors.qend(); ++it)
                if (const auto cut = openingOn(p, q, openings[static_cast<size_t>(it->second)]))
                    cuts.push_back(*cut);
            appendWalls(p, q, std::move(cuts), m_walls);
        }
    }
    std::vector<Entry> entries;
    entries.reserve(m_walls.size());
    for (size_t i = 0; i < m_walls.size(); ++i)
        entries.emplace_back(boxOf(m_walls[i].first, m_walls[i].second), static_cast<int>(i));
    m_tree = decltype(m_tree)(entries);
}

bool WallIndex::clear(const Point &a, const Point &b, std::vector<Real> &touches) const
{
    const Real len = distance(a, b);
    for (auto it = m_tree.qbegin(bgi::intersects(boxOf(a, b, kGeometryEpsilon))); it != m_tree.qend(); ++it) {
        const Segment &wall = m_walls[static_cast<size_t>(it->second)];
        if (crossesProperly(a, b, wall.first, wall.second))
            return false;
        for (const Point &end : {wall.first, wall.second})
            if (len > 0 && distanceToSegment(end, a, b) <= kGeometryEpsilon) {
                const Real t = projectionParameter(end, a, b);
                if (t > 0 && t < 1)
                    touches.push_back(t);
            }
    }
    return true;
}

} // namespace musb
