#pragma once
// The robot's high-level search strategy (paper §3): M-USB, Weighted Informed Walk, Random Walk,
// all behind one interface that sees only what the robot may know.

#include "model/home.h"
#include "model/types.h"
#include "planning/plannerregistry.h"
#include "planning/plannerregistry.h"

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <string_view>
#include <vector>

namespace musb {

class BeliefPlanner;
class Planner;
class SimWorld;

/// What the robot knows when it decides: where and when it is, whom it still has to find, whom it
/// has seen where.
struct RobotView final
{
    Seconds time = 0;
    Seconds deadline = 0;
    RegionIndex region = -1;
    Point position;
    /// The queried residents (indices into Home::residents) not found yet, in the query's order.
    std::vector<int> remaining;
    /// Every detection of the day so far (one per sighting; its time is the latest tick seen).
    const std::vector<Detection> *detections = nullptr;
};

/// The next high-level action.
struct RobotCommand final
{
    enum class Kind {
        Rest,   ///< stand still for `duration`
        Search, ///< a local search (random walk) of the current region, A · 1 s/m² long
        Sweep,  ///< a search of the current region by a sweep of lanes (RoomSweep), as nav2 does it
        Drive,  ///< one drive to the neighbouring region `target`
        Enter,  ///< one drive to the neighbouring region `target`, ending as it crosses its door
        GoTo,   ///< the shortest sequence of drives to `target`
        Approach, ///< go to `point` (in the current region: straight there)
    };
    Kind kind = Kind::Rest;
    RegionIndex target = -1;
    Seconds duration = 0;
    Point point{0, 0};

    static RobotCommand rest(Seconds duration) { return {Kind::Rest, -1, duration}; }
    static RobotCommand search() { return {Kind::Search, -1, 0}; }
    static RobotCommand sweep() { return {Kind::Sweep, -1, 0}; }
    static RobotCommand drive(RegionIndex to) { return {Kind::Drive, to, 0}; }
    static RobotCommand enter(RegionIndex to) { return {Kind::Enter, to, 0}; }
    static RobotCommand goTo(RegionIndex to) { return {Kind::GoTo, to, 0}; }
    /// Only the oracle uses it: nothing else knows a point worth walking to.
    static RobotCommand approach(const Point &p) { return {Kind::Approach, -1, 0, p}; }
};

/// A search strategy; one instance per run.
class Strategy
{
public:
    virtual ~Strategy() = default;
    virtual std::string name() const = 0;
    /// The next command, asked whenever the robot is idle.
    virtual RobotCommand next(const RobotView &view) = 0;
    /// A queried resident was found (the robot now stops for the interaction). Returns whether the
    /// interrupted command is to be resumed afterwards (else the robot is idle after the stop).
    virtual bool found(const RobotView &view, int resident) { return true; }
    /// Plans made and their total wall time, for strategies that plan.
    virtual int plans() const { return 0; }
    virtual double planMilliseconds() const { return 0; }
    /// The CPU time of each plan, in the order made (for the 95th percentile, SPEC §13).
    virtual std::vector<double> planDurationsMs() const { return {}; }
};

/// What a strategy is built from.
struct StrategyContext final
{
    const SimWorld *world = nullptr;
    Planner *planner = nullptr;      ///< for planning strategies; one per thread
    BeliefPlanner *belief = nullptr; ///< for musb-belief; one per thread
    std::vector<int> queried;        ///< in the query's order
    Seconds start = 0;
    Seconds deadline = 0;
    std::uint64_t seed = 0;
};

/// The simulated robot's strategy for the planner registry's entry `id` (core/planning/plannerregistry.h);
/// null where the context lacks the planner it needs.
std::unique_ptr<Strategy> makeStrategy(PlannerId id, const StrategyContext &context);
/// The same by name; null for a name the registry does not know.
std::unique_ptr<Strategy> makeStrategy(std::string_view name, const StrategyContext &context);

} // namespace musb
