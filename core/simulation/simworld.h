#pragma once
// The read-only part of a simulation, shared by every run and thread: the floor's doorways as the
// residents use them, the residents' days, their spare-time preferences, the robot's navigator.

#include "planning/pathfollower.h"
#include "planning/robotnavigator.h"
#include "planning/roomsweep.h"
#include "model/types.h"

#include <vector>

namespace musb {

class Floor;
struct ConnectorEdge;
class Precomputation;
class SimRandom;
struct Home;

/// One schedule item of the simulated day, with its region resolved.
struct SimAppointment final
{
    Seconds start = 0;
    Seconds end = 0;
    RegionIndex region = -1;
    bool available = true;
};

/// A simulated resident's fixed facts for the day.
struct SimResidentProfile final
{
    RegionIndex room = -1;
    Real speed = 0.15;
    bool absent = false;
    std::vector<SimAppointment> appointments; ///< the items of the date, by start
    /// Spare-time destination weights per region, L_env's classes (Eq. 7–9): own room, the other
    /// private rooms, every other class at its spare_time_weight, each split over its regions.
    std::vector<Real> spareWeights;
};

/// Shared simulation data built once per Precomputation; afterwards read-only and thread-safe.
class SimWorld final
{
public:
    explicit SimWorld(const Precomputation &pre);

    const Precomputation &precomputation() const { return m_pre; }
    const Home &home() const;
    const Floor &floor() const;
    const RobotNavigator &navigator() const { return m_navigator; }
    /// The rooms' sweeps at the robot's sensing range (each room's lanes computed once, for every run).
    const RoomSweep &sweeps() const { return m_sweeps; }
    const SimResidentProfile &resident(int r) const { return m_residents[static_cast<size_t>(r)]; }
    int residentCount() const { return static_cast<int>(m_residents.size()); }

    /// The largest distance from rep(r) to a vertex of r: how far a walk may start from rep(r).
    Real radius(RegionIndex r) const { return m_radius[static_cast<size_t>(r)]; }
    /// A uniform random point strictly inside region r (rejection sampling in its bounding box).
    Point randomPointIn(RegionIndex r, SimRandom &random) const;
    /// d(R1, R2) as that resident walks, lifts and stairs included (SPEC §14).
    const Matrix &distances(int resident) const;
    /// A resident's walk from p in region `from` to q in region `to`, starting at t: through
    /// doorway midpoints (closed doorways included) and the fastest lifts or stairs she may take
    /// along the shortest region sequence, each leg inside its region. A lift's wait is drawn
    /// from random (an exponential with the lift's mean).
    Route walk(int resident, RegionIndex from, const Point &p, RegionIndex to, const Point &q, Seconds t,
               SimRandom &random) const;

private:
    /// A doorway as the residents use it.
    struct Door final
    {
        RegionIndex other = -1;
        Point mid;
    };
    /// The next region towards `to`, and the lift or stairs to it if that is the way.
    struct Hop final
    {
        RegionIndex next = -1;
        const ConnectorEdge *connector = nullptr;
    };
    Hop nextHop(int resident, RegionIndex from, RegionIndex to, Seconds t) const;
    const Point &doorTowards(RegionIndex from, RegionIndex next, const Point &p) const;
    std::vector<Real> spareWeights(int resident) const;

    const Precomputation &m_pre;
    RobotNavigator m_navigator;
    RoomSweep m_sweeps;
    std::vector<SimResidentProfile> m_residents;
    std::vector<std::vector<Door>> m_doors; ///< per region
    std::vector<Box> m_boxes;
    std::vector<Real> m_radius;
};

} // namespace musb
