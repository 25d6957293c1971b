#pragma once
// The simulated home of `musb robot-sim`, advanced a little at a time as real time passes: the
// residents of the simulator (SimWorld, ResidentAgent) living their day, and a robot executing the
// orders it received — a plan's sequences or a nav2 goal's poses — and reporting whom it sees.
//
// musb::Simulator runs a whole query in one call, which a live robot cannot; this class reuses its
// parts (residents, navigator, path follower, the detection rule of SPEC §7) tick by tick.

#include "receivedplan.h"

#include "planner/pathfollower.h"
#include "planner/residentagent.h"
#include "planner/simulator.h"
#include "planner/types.h"

#include <cstdint>
#include <deque>
#include <vector>

namespace musb {
class SimWorld;
}

namespace musb::robot {

/// A simulated home and robot whose clock the caller advances.
class LiveSimulation final
{
public:
    /// A resident coming into view (a new sighting: first seen, seen in another region, or seen
    /// again after a minute out of view).
    struct Sighting final
    {
        int resident = -1;
        RegionIndex region = -1;
        Seconds time = 0;
        bool available = true;
        bool found = false; ///< a queried, available resident found now (the robot stops for them)
    };

    LiveSimulation(const SimWorld &world, const SimulationOptions &options, std::uint64_t seed);
    ~LiveSimulation();

    /// Everyone as at time t: the residents lived the warm-up before it; the robot stands at
    /// rep(robotRegion) with no orders; nobody is found yet.
    void reset(Seconds t, RegionIndex robotRegion);
    Seconds time() const { return m_time; }
    /// Advances the clock by dt in ticks; what the robot saw is kept for takeSightings().
    void advance(Seconds dt);

    /// Replaces the robot's orders with the plan's sequences; its queried residents are looked for.
    void follow(const ReceivedPlan &plan);
    /// Replaces the robot's orders with driving through these points (a nav2 goal's poses).
    void followPoses(const std::vector<Point> &poses);
    /// Drops the orders; the robot stands still.
    void stop();
    /// Whether orders remain (or one is under way).
    bool busy() const { return m_activity != Activity::Idle || !m_orders.empty(); }

    /// The step of the followed plan the robot is at.
    int planStep() const { return m_step; }
    int posesRemaining() const;
    Real distanceRemaining() const;

    const Point &position() const { return m_position; }
    Real yaw() const { return m_yaw; }
    RegionIndex region() const { return m_region; }
    /// Regions the robot entered since reset (drives), in order.
    const std::vector<SimVisit> &visits() const { return m_visits; }
    std::vector<Sighting> takeSightings();

private:
    enum class Activity { Idle, Rest, Search, Move };

    /// One order: a rest, a search, a drive k→l, or going to a point.
    struct Order final
    {
        Activity kind = Activity::Rest;
        RegionIndex region = -1;
        RegionIndex to = -1;   ///< drives
        Seconds duration = 0;  ///< rests and searches
        Point point;           ///< points
        int firstStep = 0;
        int steps = 1;
        bool isPoint = false;
    };

    void tick(Seconds dt);
    void detect();
    void advanceRobot(Seconds budget);
    bool startOrder(Seconds now);
    void startRoute(Route route);
    void goToRegion(RegionIndex target, Seconds now);
    Route routeToPoint(const Point &target, Seconds now) const;
    Seconds stepActivity(Seconds now, Seconds budget);
    Seconds stepMove(Seconds now, Seconds budget);
    void newSearchLeg();
    void finish(Seconds now);
    void moveTo(const Point &p);

    const SimWorld &m_world;
    SimulationOptions m_options;
    std::uint64_t m_seed;
    SimRandom m_random;
    std::vector<ResidentAgent> m_residents;
    std::vector<bool> m_queried;
    std::vector<bool> m_found;
    std::vector<RegionIndex> m_sighting; ///< per resident: region of the running sighting, or −1
    std::vector<Seconds> m_lastSeen;     ///< per resident: when last in view
    std::vector<Sighting> m_sightings;

    Seconds m_time = 0;
    Seconds m_carry = 0;               ///< sub-tick time not yet simulated
    Point m_position;
    Real m_yaw = 0;
    RegionIndex m_region = -1;
    std::vector<SimVisit> m_visits;

    std::deque<Order> m_orders;
    Activity m_activity = Activity::Idle;
    Order m_current;                   ///< the order under way
    Seconds m_orderStart = 0;
    Seconds m_activityEnd = 0;
    PathFollower m_follower;
    bool m_detour = false;             ///< driving to the region of m_current first
    Seconds m_interactUntil = 0;
    Seconds m_dt = 10;                 ///< the followed plan's Δt
    int m_step = 0;
};

} // namespace musb::robot
