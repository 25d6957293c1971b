#pragma once
// In-room sweeps (SPEC §11, §13): a boustrophedon of lanes clipped to the region's polygon, close
// enough that every point of the room comes within sensing range, joined by paths inside it. How a
// plain nav2 robot searches a room it was sent to search, and so how musb-belief's simulated robot
// searches one.

#include "model/floor.h"
#include "model/types.h"

#include <memory>
#include <mutex>
#include <vector>

namespace musb {

/// Covers one region the way a lawnmower covers a lawn, never leaving the polygon. The lanes and
/// the eight ways to run them depend on the room only, so one instance computes them once per
/// room (on first use, thread-safe): keep it for as long as the floor (SimWorld and the belief
/// planner do) and only the approach from `from` is computed per sweep.
class RoomSweep final
{
public:
    /// The share of the sensing range that a lane covers to each side; the rest is left for the
    /// lane ends kept from the walls.
    static constexpr Real kReach = 0.85;
    /// The share of the sensing range a point may be from the sweep and count as covered.
    static constexpr Real kCoverage = 0.95;
    /// The grid on which the room's points are sampled to shorten the lanes (metres).
    static constexpr Real kSampleSpacing = 0.25;

    /// range: the robot's sensing range; margin: kept from the walls.
    RoomSweep(const Floor &floor, Real range, Real margin = 0.3);

    /// The sweep of region r: lane end points (and the in-room path vertices between them), in
    /// driving order, the lanes along the room's x or y axis and run in the order that makes the
    /// drive from `from` shortest. Never empty: rep(r) at least.
    std::vector<Point> sweep(RegionIndex r, const Point &from) const;
    /// The whole drive of a sweep of r from `from`: `from` itself, then the sweep, each leg inside r.
    std::vector<Point> route(RegionIndex r, const Point &from) const;
    /// The length of a polyline in metres.
    static Real length(const std::vector<Point> &points);

    /// The lanes' intervals: per lane (bottom to top, or left to right if `vertical`), the pieces
    /// of the line inside r as end point pairs. The lanes are ⌈extent / (2 · kReach · range)⌉,
    /// evenly spread; each piece runs only as far as it must for every point of the room nearest
    /// to it to come within kCoverage · range of it.
    std::vector<std::vector<Point>> lanes(RegionIndex r, bool vertical = false) const;

    RoomSweep(const RoomSweep &) = delete;
    RoomSweep &operator=(const RoomSweep &) = delete;

private:
    /// A room's boustrophedons, joined inside it, in the order sweep() tries them, and their lengths.
    struct Runs final
    {
        std::vector<std::vector<Point>> points;
        std::vector<Real> lengths;
    };
    const Runs &runs(RegionIndex r) const;
    std::vector<Point> joined(RegionIndex r, const std::vector<Point> &order) const;

    const Floor &m_floor;
    Real m_range;
    Real m_margin;
    mutable std::mutex m_mutex;                        ///< guards m_runs' filling
    mutable std::vector<std::unique_ptr<const Runs>> m_runs; ///< per region, filled once on first use
};

} // namespace musb
