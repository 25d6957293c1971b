#pragma once
// The simulated robot's routes: shortest sequences of drives (SPEC §3 drive paths) that never enter
// a region while it is barred to the robot.

#include "planning/pathfollower.h"
#include "model/types.h"

#include <vector>

namespace musb {

class Floor;
struct DrivePath;
struct Home;

/// Plans the robot's drives over the doorway graph (closed doorways excluded).
class RobotNavigator final
{
public:
    RobotNavigator(const Floor &floor, const Home &home);

    /// Regions from `from` to `to` (both included) along the shortest drive sequence that starts
    /// at time t at robot speed and enters each region at a time it is allowed; empty if none.
    std::vector<RegionIndex> route(RegionIndex from, RegionIndex to, Seconds t) const;
    /// Per region, whether route(from, r, t) exists.
    std::vector<bool> reachable(RegionIndex from, Seconds t) const;

    /// The shortest drive k→l the robot may start at t (a ride only on a lift in service then),
    /// or nullptr.
    const DrivePath *hop(RegionIndex k, RegionIndex l, Seconds t) const;

    /// The drive from position p in k: to the door midpoint inside k (the DrivePath's own first
    /// leg when p is rep(k)), then the DrivePath's second leg to rep(l). A ride waits `wait`
    /// seconds at the lift's door (negative: its mean), then rides (SPEC §14).
    Route drive(const DrivePath &drive, const Point &p, Seconds wait = -1) const;
    /// The same for the shortest drive k→l; l must be a robot neighbour.
    Route drive(RegionIndex k, RegionIndex l, const Point &p) const;

private:
    /// Dijkstra from `from` at time t; fills the distance and predecessor of every region.
    void search(RegionIndex from, Seconds t, std::vector<Real> &dist, std::vector<RegionIndex> &prev) const;

    const Floor &m_floor;
    Real m_speed;
    /// Per region and drive (Floor::drives order): index in DrivePath::path of the door midpoint.
    std::vector<std::vector<size_t>> m_doorVertex;
};

} // namespace musb
