#pragma once
// The simulated home of `musb robot-sim`, advanced a little at a time as real time passes: the
// simulator's residents (SimResidents) living their day, and its robot (SimRobot) carrying out
// the orders it received — a plan's sequences or a nav2 goal's poses — and reporting whom it sees.
//
// musb::Simulator runs a whole query in one call, giving the robot a Strategy's commands; this
// class gives the same robot its received orders, tick by tick. The residents, the sensing rule
// and the robot's moves are the simulator's own (tests/robotlink/livesimulation checks that both
// give the same trace for the same orders and seed).

#include "receivedplan.h"

#include "simulation/simresidents.h"
#include "simulation/simrobot.h"
#include "simulation/simulator.h"
#include "model/types.h"

#include <cstdint>
#include <deque>
#include <optional>
#include <vector>

namespace musb {
class SimWorld;
}

namespace musb::robot {

/// A simulated home and robot whose clock the caller advances.
class LiveSimulation final : private SimRobot::Commander
{
public:
    /// A resident coming into view (a new sighting: first seen, or seen in another region), or a
    /// queried resident found in a running one.
    struct Sighting final
    {
        int resident = -1;
        RegionIndex region = -1;
        Seconds time = 0;
        bool available = true;
        bool found = false; ///< a queried, available resident found now (the robot stops for them)
    };

    LiveSimulation(const SimWorld &world, const SimulationOptions &options, std::uint64_t seed);
    ~LiveSimulation() override;

    /// Everyone as at time t: the residents lived the warm-up before it; the robot stands at
    /// rep(robotRegion) with no orders; nobody is found yet. The robot first looks around at the
    /// next advance(), with the orders it has then.
    void reset(Seconds t, RegionIndex robotRegion);
    Seconds time() const { return m_time; }
    /// Advances the clock by dt in ticks; what the robot saw is kept for takeSightings().
    void advance(Seconds dt);

    /// Replaces the robot's orders with the plan's sequences, each in its steps: a drive into a
    /// room to be searched next ends at its door, and a search is the room's sweep from there (as
    /// a nav2 robot carries out the plan's goal); its queried residents are looked for. A lift
    /// ride is going to the lift's door on the robot's level: the lift itself is robot-sim's.
    void follow(const ReceivedPlan &plan);
    /// Replaces the robot's orders with driving through these points (a nav2 goal's poses).
    void followPoses(const std::vector<Point> &poses);
    /// Replaces the robot's orders with these commands, carried out as Simulator::run carries out
    /// a strategy's (a search lasts A · search_seconds_per_m2); `queried` are looked for.
    void followCommands(const std::vector<RobotCommand> &commands, const std::vector<int> &queried);
    /// Drops the orders; the robot stands still.
    void stop();
    /// A lift's cabin takes the robot aboard (its orders dropped; it sees nobody), and sets it
    /// down at the lift's door in region on another level (SPEC §14).
    void board();
    void alight(RegionIndex region, const Point &door);
    bool aboard() const { return m_robot->aboard(); }
    /// Whether orders remain (or one is under way).
    bool busy() const { return !m_robot->idle() || !m_orders.empty(); }

    /// The step of the followed plan the robot is at.
    int planStep() const;
    int posesRemaining() const;
    Real distanceRemaining() const;

    const Point &position() const { return m_robot->position(); }
    Real yaw() const { return m_robot->yaw(); }
    RegionIndex region() const { return m_robot->region(); }
    /// Regions the robot entered since reset (drives), in order.
    const std::vector<SimVisit> &visits() const { return m_robot->visits(); }
    const SimResidents &residents() const { return *m_residents; }
    std::vector<Sighting> takeSightings();

private:
    /// One order: a command, or going to a point; a plan's orders keep to the plan's clock.
    struct Order final
    {
        RobotCommand command;
        Seconds searchFor = 0;   ///< a plan's search: its T^s steps at most; 0: as long as it takes
        RegionIndex region = -1; ///< where a plan's rest or search is done (the robot goes there first)
        Point point;
        bool isPoint = false;
        bool planned = false;    ///< done early, the robot waits until its steps are over
        int firstStep = 0;
        int steps = 1;
    };

    bool next(SimRobot &robot, Seconds now) override;
    void startOrder(SimRobot &robot, Seconds now);
    void tick();
    void detect();

    const SimWorld &m_world;
    SimulationOptions m_options;
    std::uint64_t m_seed;
    std::optional<SimResidents> m_residents;
    std::optional<SimRobot> m_robot;
    std::vector<Sighting> m_sightings;
    bool m_looked = false;             ///< whether the robot looked around at the start

    Seconds m_start = 0;
    long m_ticks = 0;                  ///< since m_start: the clock counts ticks, it does not sum them
    Seconds m_time = 0;
    Seconds m_carry = 0;               ///< sub-tick time not yet simulated

    std::deque<Order> m_orders;
    std::optional<Order> m_current;    ///< the order under way (or last done)
    Seconds m_orderStart = 0;
    bool m_detour = false;             ///< going to the region of m_current first
    bool m_waited = false;             ///< m_current has had its wait until its steps are over
    Seconds m_dt = 10;                 ///< the followed plan's Δt
    int m_step = 0;
};

} // namespace musb::robot
