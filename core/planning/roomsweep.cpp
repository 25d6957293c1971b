#include "planning/roomsweep.h"

#include "model/geometry.h"

#include <boost/geometry/algorithms/correct.hpp>
#include <boost/geometry/algorithms/covered_by.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace musb {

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

RoomSweep::RoomSweep(const Floor &floor, Real range, Real margin)
    : m_floor(floor)
    , m_range(range > 0.1 ? range : 0.1)
    , m_margin(margin)
    , m_runs(static_cast<size_t>(floor.regionCount()))
{
}

std::vector<std::vector<Point>> RoomSweep::lanes(RegionIndex r, bool vertical) const
{
    // Vertical lanes are horizontal ones of the mirrored ring (x and y swapped).
    const auto swapped = [vertical](const Point &p) { return vertical ? Point(p.y(), p.x()) : p; };
    Ring ring;
    for (const Point &p : m_floor.polygon(r).outer())
        ring.push_back(swapped(p));
    const Box box = boundingBox(std::vector<Point>(ring.begin(), ring.end()));
    const Real bottom = box.min_corner().y();
    const Real height = box.max_corner().y() - bottom;
    const int count = std::max(1, int(std::ceil(height / (2 * kReach * m_range) - 1e-9)));
    const Real spacing = height / count;

    // The pieces of each lane inside the room, kept from the walls by the margin.
    struct Piece
    {
        Real y, x0, x1;         ///< the line inside the room, margin applied
        Real from, to;          ///< what the sweep drives of it (shrunk below)
    };
    std::vector<std::vector<Piece>> pieces(static_cast<size_t>(count));
    for (int k = 0; k < count; ++k) {
        const Real y = bottom + (k + 0.5) * spacing;
        const std::vector<Real> xs = crossings(ring, y);
        for (size_t i = 0; i + 1 < xs.size(); i += 2) {
            if (xs[i + 1] - xs[i] < 1e-6)
                continue;
            const Real inset = std::min(m_margin, (xs[i + 1] - xs[i]) / 4);
            const Real x0 = xs[i] + inset;
            const Real x1 = xs[i + 1] - inset;
            pieces[static_cast<size_t>(k)].push_back({y, x0, x1, std::numeric_limits<Real>::infinity(),
                                                      -std::numeric_limits<Real>::infinity()});
        }
    }

    // Each piece needs to reach only as far as the points nearest to it need: a point at height dy
    // from it is in range of the piece's [from, to] if its x lies within w = √(R² − dy²) of it.
    // Sampled on a grid; a piece nobody needs shrinks to its middle.
    const Real reach = kCoverage * m_range;
    const Real step = kSampleSpacing;
    Polygon mirrored;
    mirrored.outer() = ring;
    boost::geometry::correct(mirrored);
    // The samples: a grid inside the room, and its outline (walls and corners are where the
    // furthest points are).
    std::vector<Point> samples;
    for (Real y = bottom + step / 2; y < box.max_corner().y(); y += step)
        for (Real x = box.min_corner().x() + step / 2; x < box.max_corner().x(); x += step)
            if (boost::geometry::covered_by(Point(x, y), mirrored))
                samples.emplace_back(x, y);
    for (size_t i = 0; i + 1 < ring.size(); ++i) {
        const Real edge = distance(ring[i], ring[i + 1]);
        const int n = std::max(1, int(std::ceil(edge / step)));
        for (int j = 0; j < n; ++j)
            samples.push_back(lerp(ring[i], ring[i + 1], Real(j) / n));
    }
    for (const Point &p : samples) {
        Piece *nearest = nullptr;
        Real best = std::numeric_limits<Real>::infinity();
        for (std::vector<Piece> &lane : pieces)
            for (Piece &piece : lane) {
                const Real d = distanceToSegment(p, Point(piece.x0, piece.y), Point(piece.x1, piece.y));
                if (d < best) {
                    best = d;
                    nearest = &piece;
                }
            }
        if (!nearest)
            continue;
        const Real dy = std::abs(p.y() - nearest->y);
        const Real w = dy < reach ? std::sqrt(reach * reach - dy * dy) : 0;
        nearest->from = std::min(nearest->from, p.x() + w);
        nearest->to = std::max(nearest->to, p.x() - w);
    }

    std::vector<std::vector<Point>> result;
    for (const std::vector<Piece> &lane : pieces) {
        std::vector<Point> ends;
        for (const Piece &piece : lane) {
            // [from, to] must hold every owned point's reach; if they all overlap, one stop does.
            const Real middle = std::isfinite(piece.from) ? (piece.from + piece.to) / 2 : (piece.x0 + piece.x1) / 2;
            Real from = std::clamp(piece.from, piece.x0, piece.x1);
            Real to = std::clamp(piece.to, piece.x0, piece.x1);
            if (from > to)
                from = to = std::clamp(middle, piece.x0, piece.x1);
            ends.push_back(swapped(Point(from, piece.y)));
            ends.push_back(swapped(Point(to, piece.y)));
        }
        if (!ends.empty())
            result.push_back(std::move(ends));
    }
    return result;
}

std::vector<Point> RoomSweep::joined(RegionIndex r, const std::vector<Point> &order) const
{
    // Joined by shortest paths inside the region: from one lane's end to the next lane's start the
    // straight line may cross a wall in a non-convex room.
    std::vector<Point> points;
    appendPoint(points, order.front());
    for (size_t i = 1; i < order.size(); ++i) {
        for (const Point &p : m_floor.pathInside(r, order[i - 1], order[i]))
            appendPoint(points, p);
        appendPoint(points, order[i]);
    }
    return points;
}

const RoomSweep::Runs &RoomSweep::runs(RegionIndex r) const
{
    const std::lock_guard lock(m_mutex);
    std::unique_ptr<const Runs> &slot = m_runs[static_cast<size_t>(r)];
    if (!slot) {
        // Eight ways to run the boustrophedon: lanes along x or y, first lane at either side,
        // run from either end.
        auto runs = std::make_unique<Runs>();
        for (const bool vertical : {false, true}) {
            const std::vector<std::vector<Point>> laneList = lanes(r, vertical);
            for (int variant = 0; variant < 4 && !laneList.empty(); ++variant) {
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
                runs->points.push_back(joined(r, order));
                runs->lengths.push_back(length(runs->points.back()));
            }
        }
        slot = std::move(runs);
    }
    return *slot;
}

std::vector<Point> RoomSweep::sweep(RegionIndex r, const Point &from) const
{
    // Of the room's eight runs, the one with the shortest drive from `from`, the approach included.
    const Runs &all = runs(r);
    size_t best = all.points.size();
    Real bestLength = std::numeric_limits<Real>::infinity();
    for (size_t i = 0; i < all.points.size(); ++i) {
        const Real metres = musb::length(m_floor.pathInside(r, from, all.points[i].front())) + all.lengths[i];
        if (metres < bestLength - 1e-9) {
            bestLength = metres;
            best = i;
        }
    }
    if (best == all.points.size())
        return {m_floor.rep(r)};
    return all.points[best];
}

std::vector<Point> RoomSweep::route(RegionIndex r, const Point &from) const
{
    std::vector<Point> points{from};
    for (const Point &p : sweep(r, from)) {
        for (const Point &q : m_floor.pathInside(r, points.back(), p))
            appendPoint(points, q);
        appendPoint(points, p);
    }
    return points;
}

Real RoomSweep::length(const std::vector<Point> &points)
{
    Real metres = 0;
    for (size_t i = 1; i < points.size(); ++i)
        metres += distanceBetween(points[i - 1], points[i]);
    return metres;
}

} // namespace musb
