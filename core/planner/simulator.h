#pragma once
// The simulator of the paper's experiments (§3, SPEC §7): residents living their day and a robot
// executing a Strategy, in fixed ticks, seeded and reproducible.

#include "pathfollower.h"
#include "residentagent.h"
#include "simrandom.h"
#include "strategy.h"
#include "types.h"

#include <cstdint>
#include <memory>
#include <vector>

namespace musb {

class SimWorld;

/// The knobs of a simulation; defaults follow SPEC §2 and §7.
struct SimulationOptions final
{
    Seconds tick = 1;
    Seconds warmup = 3600;     ///< residents live this long before t0, so that t0 finds them mid-day
    Seconds interaction = 60;  ///< the stop with each found resident
    ResidentBehaviour residents;
    Seconds traceInterval = 0; ///< a TraceFrame every this many seconds; 0: none
    bool recordPath = false;   ///< keep the robot's whole path (every vertex and tick)

    /// The defaults with p_miss = 1 − p_a of the home.
    static SimulationOptions forHome(const Home &home);
};

/// Whom to find, when and from where (resident and region indices).
struct SimQuery final
{
    std::vector<int> residents; ///< in the query's order
    Seconds start = 0;
    Seconds deadline = 0;
    RegionIndex from = -1;
    std::vector<Detection> seen; ///< detections of the day known before t0 (the strategies see them)
};

struct SimFound final
{
    int resident = -1;
    RegionIndex region = -1;
    Seconds time = 0;
    Point position; ///< the resident's
    Point robot;    ///< the robot's
};

/// One sighting of a resident (continuous, in one region) by the robot's sensor.
struct SimDetection final
{
    int resident = -1;
    RegionIndex region = -1;
    Seconds first = 0;
    Seconds last = 0;
    bool available = true; ///< at the first sighting
    bool queried = false;
};

/// One action the robot performed (drives one by one).
struct SimAction final
{
    enum class Kind { Rest, Search, Drive, Interact };
    Kind kind = Kind::Rest;
    Seconds start = 0;
    Seconds end = 0;
    RegionIndex region = -1; ///< where it started
    RegionIndex to = -1;     ///< drives only
    bool completed = true;   ///< false if cut short (found someone, barred region, deadline)
};

/// The robot entering a region.
struct SimVisit final
{
    RegionIndex region = -1;
    Seconds time = 0;
};

/// Everybody's position at one time.
struct TraceFrame final
{
    Seconds time = 0;
    Point robot;
    RegionIndex robotRegion = -1;
    std::vector<Point> residents;            ///< every resident of the home, by index
    std::vector<RegionIndex> residentRegions;
};

/// The outcome and record of one run.
struct SimulationResult final
{
    SimQuery query;
    Seconds end = 0; ///< the deadline, or when the last queried resident was found
    std::vector<SimFound> found;
    std::vector<SimDetection> detections;
    std::vector<SimAction> actions;
    std::vector<SimVisit> visits;
    std::vector<TraceFrame> trace;
    std::vector<Point> robotPath;
    int plans = 0;
    double planMs = 0;

    /// Share of the queried residents found by the deadline.
    double successRate() const;
    /// Time from t0 until found, per found resident, in minutes.
    std::vector<double> searchTimesMinutes() const;
    /// Their mean; NaN if nobody was found.
    double meanSearchTimeMinutes() const;
    /// Regions entered, counting each entry (the start region is not entered).
    int visitedRegions() const { return static_cast<int>(visits.size()); }
};

/// One run: build, run() once.
class Simulator final
{
public:
    Simulator(const SimWorld &world, SimQuery query, const SimulationOptions &options,
              std::uint64_t seed);
    ~Simulator();

    SimulationResult run(Strategy &strategy);

private:
    enum class Activity { Idle, Rest, Search, Drive };

    void warmUp();
    void updateResidents(Seconds t, Seconds dt);
    void detect(Seconds t);
    void sight(const ResidentAgent &agent, Seconds t);
    void find(const ResidentAgent &agent, Seconds t);
    void advanceRobot(Seconds t, Seconds budget);
    Seconds stepActivity(Seconds now, Seconds budget);
    Seconds stepSearch(Seconds now, Seconds budget);
    Seconds stepDrive(Seconds now, Seconds budget);
    bool startCommand(const RobotCommand &command, Seconds now);
    void startDrive(RegionIndex to, Seconds now);
    void finishActivity(Seconds now, bool completed);
    void newSearchLeg();
    void record(Seconds t);
    RobotView view(Seconds t) const;

    const SimWorld &m_world;
    SimQuery m_query;
    SimulationOptions m_options;
    SimRandom m_random; ///< the robot's local search
    std::vector<ResidentAgent> m_residents;
    std::vector<int> m_queriedRank;  ///< per resident: position in the query, or −1
    std::vector<bool> m_found;       ///< per resident
    std::vector<int> m_sighting;     ///< per resident: index of the running sighting, or −1
    std::vector<Detection> m_seen;   ///< the detections as the planner reads them
    Strategy *m_strategy = nullptr;
    SimulationResult m_result;

    // The robot.
    Point m_position;
    RegionIndex m_region = -1;
    Activity m_activity = Activity::Idle;
    Seconds m_activityEnd = 0;
    PathFollower m_follower;
    std::vector<RegionIndex> m_hops; ///< the rest of a GoTo, after the drive under way
    size_t m_action = 0;             ///< index in m_result.actions of the activity under way
    Seconds m_interactUntil = 0;
    bool m_resume = true;
    Seconds m_nextFrame = 0;
};

} // namespace musb
