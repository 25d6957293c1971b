#include "roomsweep.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace musb::robot {

namespace {

Real distanceBetween(const Point &a, const Point &b)
{
    return std::hypot(a.x() - b.x(), a.y() - b.y());
}

// Where the horizontal line at y crosses the ring's edges. Each edge counts on the half-open span
// [min y, max y), so that a vertex on the line is counted once (or twice at a tip: in and out).
std::vector<Real> crossings(const Ring &ring, Real y)
{
    std::vector<Real> xs;
    for (size_t i = 0; i + 1 < ring.size(); ++i) {
        const Point &a = ring[i];
        const Point &b = ring[i + 1];
        const Real lo = std::min(a.y(), b.y());
        const Real hi = std::max(a.y(), b.y());
        if (y < lo || y >= hi)
            continue;
        xs.push_back(a.x() + (y - a.y()) / (b.y() - a.y()) * (b.x() - a.x()));
    }
    std::sort(xs.begin(), xs.end());
    return xs;
}

void appendPoint(std::vector<Point> &points, const Point &p)
{
    if (points.empty() || distanceBetween(points.back(), p) > 0.05)
        points.push_back(p);
}

} // namespace

RoomSweep::RoomSweep(const Floor &floor, Real spacing, Real margin)
    : m_floor(floor)
    , m_spacing(spacing > 0.1 ? spacing : 0.1)
    , m_margin(margin)
{
}

std::vector<std::vector<Point>> RoomSweep::lanes(RegionIndex r) const
{
    const Polygon &polygon = m_floor.polygon(r);
    Real bottom = std::numeric_limits<Real>::infinity();
    Real top = -bottom;
    for (const Point &p : polygon.outer()) {
        bottom = std::min(bottom, p.y());
        top = std::max(top, p.y());
    }
    const Real height = top - bottom;
    const int count = std::max(1, int(std::floor(height / m_spacing)));
    // Lanes centred in the room's height, spacing apart.
    const Real first = bottom + (height - (count - 1) * m_spacing) / 2;
    std::vector<std::vector<Point>> result;
    for (int k = 0; k < count; ++k) {
        const Real y = first + k * m_spacing;
        const std::vector<Real> xs = crossings(polygon.outer(), y);
        std::vector<Point> lane;
        for (size_t i = 0; i + 1 < xs.size(); i += 2) {
            const Real inset = std::min(m_margin, (xs[i + 1] - xs[i]) / 4);
            if (xs[i + 1] - xs[i] < 1e-6)
                continue;
            lane.emplace_back(xs[i] + inset, y);
            lane.emplace_back(xs[i + 1] - inset, y);
        }
        if (!lane.empty())
            result.push_back(std::move(lane));
    }
    return result;
}

std::vector<Point> RoomSweep::sweep(RegionIndex r, const Point &from) const
{
    const std::vector<std::vector<Point>> laneList = lanes(r);
    if (laneList.empty())
        return {m_floor.rep(r)};
    // Four ways to run the boustrophedon (up or down, first lane left or right): start at the
    // corner nearest to where the robot comes from.
    std::vector<Point> best;
    Real bestStart = std::numeric_limits<Real>::infinity();
    for (int variant = 0; variant < 4; ++variant) {
        const bool down = variant & 1;
        const bool firstLeft = variant & 2;
        std::vector<Point> order;
        for (size_t i = 0; i < laneList.size(); ++i) {
            const std::vector<Point> &lane = laneList[down ? laneList.size() - 1 - i : i];
            const bool leftToRight = (i % 2 == 0) == firstLeft;
            if (leftToRight)
                order.insert(order.end(), lane.begin(), lane.end());
            else
                order.insert(order.end(), lane.rbegin(), lane.rend());
        }
        const Real d = distanceBetween(from, order.front());
        if (d < bestStart) {
            bestStart = d;
            best = std::move(order);
        }
    }
    // Joined by shortest paths inside the region: from one lane's end to the next lane's start the
    // straight line may cross a wall in a non-convex room.
    std::vector<Point> points;
    appendPoint(points, best.front());
    for (size_t i = 1; i < best.size(); ++i) {
        for (const Point &p : m_floor.pathInside(r, best[i - 1], best[i]))
            appendPoint(points, p);
        appendPoint(points, best[i]);
    }
    return points;
}

} // namespace musb::robot
