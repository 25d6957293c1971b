#include "floorgeometry.h"

#include <boost/geometry/algorithms/area.hpp>
#include <boost/geometry/algorithms/correct.hpp>

#include <algorithm>
#include <cmath>

namespace musb::ui {

musb::Polygon normalisedPolygon(const QPolygonF &vertices)
{
    musb::Region r = withRing(musb::Region{}, vertices);
    boost::geometry::correct(r.polygon);
    return r.polygon;
}

double polygonArea(const musb::Region &region)
{
    return std::abs(boost::geometry::area(region.polygon));
}

namespace {

/// The part of edge e that edge f covers, when both lie on one line (within kDoorTolerance).
std::optional<QLineF> overlap(const QLineF &e, const QLineF &f)
{
    const double len = e.length();
    if (len < 1e-9)
        return std::nullopt;
    const QPointF u = (e.p2() - e.p1()) / len;
    auto along = [&](QPointF p) { return QPointF::dotProduct(p - e.p1(), u); };
    auto off = [&](QPointF p) { return std::abs(u.x() * (p.y() - e.p1().y()) - u.y() * (p.x() - e.p1().x())); };
    if (off(f.p1()) > musb::kDoorTolerance || off(f.p2()) > musb::kDoorTolerance)
        return std::nullopt;
    const double lo = std::max(0.0, std::min(along(f.p1()), along(f.p2())));
    const double hi = std::min(len, std::max(along(f.p1()), along(f.p2())));
    if (hi - lo < 1e-6)
        return std::nullopt;
    return QLineF(e.p1() + lo * u, e.p1() + hi * u);
}

QLineF edge(const musb::Region &r, size_t i)
{
    const auto &ring = r.polygon.outer();
    return QLineF(ring[i].x(), ring[i].y(), ring[i + 1].x(), ring[i + 1].y());
}

bool near(const QRectF &box, QPointF p, double tol)
{
    return box.adjusted(-tol, -tol, tol, tol).contains(p);
}

QRectF boxOf(const musb::Region &r)
{
    return openRing(r).boundingRect();
}

/// Among b's edges, the wall shared with edge e of a that passes nearest to p.
std::optional<QLineF> sharedWith(const QLineF &e, const musb::Region &b, QPointF p, double tol, double *best)
{
    std::optional<QLineF> found;
    for (size_t j = 0; j + 1 < b.polygon.outer().size(); ++j)
        if (const auto o = overlap(e, edge(b, j))) {
            const double d = distance(project(p, *o), p);
            if (d < *best && d <= tol) {
                *best = d;
                found = o;
            }
        }
    return found;
}

} // namespace

std::optional<SharedWall> sharedWallNear(const musb::Home &home, int level, QPointF p, double tolerance)
{
    std::optional<SharedWall> best;
    double bestDistance = tolerance;
    std::vector<QRectF> boxes;
    for (const musb::Region &r : home.regions)
        boxes.push_back(boxOf(r));
    for (size_t a = 0; a < home.regions.size(); ++a) {
        if (!near(boxes[a], p, tolerance) || !shownLevel(home, home.regions[a].level, level))
            continue;
        const musb::Region &ra = home.regions[a];
        for (size_t i = 0; i + 1 < ra.polygon.outer().size(); ++i) {
            const QLineF e = edge(ra, i);
            if (distance(project(p, e), p) > bestDistance)
                continue;
            for (size_t b = a + 1; b < home.regions.size(); ++b) {
                if (!near(boxes[b], p, tolerance) || home.levelIndex(home.regions[b].level) != home.levelIndex(ra.level))
                    continue; // a doorway joins two rooms of one level
                double d = bestDistance;
                if (const auto o = sharedWith(e, home.regions[b], p, tolerance, &d)) {
                    bestDistance = d;
                    best = SharedWall{static_cast<int>(a), static_cast<int>(b), *o};
                }
            }
        }
    }
    return best;
}

std::optional<SharedWall> sharedWallOf(const musb::Home &home, int a, int b, QPointF p, double tolerance)
{
    if (a < 0 || b < 0)
        return std::nullopt;
    const musb::Region &ra = home.regions.at(static_cast<size_t>(a));
    std::optional<SharedWall> best;
    double bestDistance = tolerance;
    for (size_t i = 0; i + 1 < ra.polygon.outer().size(); ++i) {
        double d = bestDistance;
        if (const auto o = sharedWith(edge(ra, i), home.regions.at(static_cast<size_t>(b)), p, tolerance, &d)) {
            bestDistance = d;
            best = SharedWall{a, b, *o};
        }
    }
    return best;
}

} // namespace musb::ui
