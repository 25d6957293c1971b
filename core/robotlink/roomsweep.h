#pragma once
// In-room sweep waypoints for a plain nav2 robot (SPEC §11): a boustrophedon of lanes at
// sensing-range spacing clipped to the region's polygon, joined by paths inside it.

#include "planner/floor.h"
#include "planner/types.h"

#include <vector>

namespace musb::robot {

/// Covers one region the way a lawnmower covers a lawn, never leaving the polygon.
class RoomSweep final
{
public:
    /// spacing: distance between lanes (the sensing range); margin: kept from the walls.
    RoomSweep(const Floor &floor, Real spacing, Real margin = 0.3);

    /// The sweep of region r: lane end points (and the in-room path vertices between them), in
    /// driving order, starting at the lane end nearest to `from`. Never empty: rep(r) at least.
    std::vector<Point> sweep(RegionIndex r, const Point &from) const;

    /// The lanes' intervals: per lane (bottom to top), the [x0, x1] pieces of the line inside r.
    std::vector<std::vector<Point>> lanes(RegionIndex r) const;

private:
    const Floor &m_floor;
    Real m_spacing;
    Real m_margin;
};

} // namespace musb::robot
