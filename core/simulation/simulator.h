#pragma once
// The simulator of the paper's experiments (§3, SPEC §7): residents living their day and a robot
// executing a Strategy, in fixed ticks, seeded and reproducible.

#include "simulation/residentagent.h"
#include "simulation/simresidents.h"
#include "simulation/simrobot.h"
#include "simulation/strategy.h"
#include "model/types.h"

#include <cstdint>
#include <memory>
#include <optional>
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
    /// SPEC §15: staff who see residents in passing. This many sightings of true positions
    /// during the warm-up (a present resident each, at a uniform time), told to the strategies
    /// as the day's detections; drawn from a stream of their own. 0: none, §7 exactly.
    int staffSightings = 0;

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
    std::vector<double> planDurationsMs; ///< each plan's CPU time

    /// Share of the queried residents found by the deadline.
    double successRate() const;
    /// Time from t0 until found, per found resident, in minutes.
    std::vector<double> searchTimesMinutes() const;
    /// Their mean; NaN if nobody was found.
    double meanSearchTimeMinutes() const;
    /// Mean over the queried residents of the minutes from t0 until found, the deadline counting
    /// for those not found (SPEC §13); NaN for an empty query.
    double censoredTimeMinutes() const;
    /// Regions entered, counting each entry (the start region is not entered).
    int visitedRegions() const { return static_cast<int>(visits.size()); }
};

/// One run: build, run() once. The residents and the robot are SimResidents and a SimRobot; the
/// run gives the robot the strategy's commands.
class Simulator final : private SimRobot::Commander
{
public:
    Simulator(const SimWorld &world, SimQuery query, const SimulationOptions &options,
              std::uint64_t seed);
    ~Simulator() override;

    SimulationResult run(Strategy &strategy);

private:
    bool next(SimRobot &robot, Seconds now) override;
    void detect(Seconds t);
    void warmUpWithStaff();
    void record(Seconds t);
    RobotView view(Seconds t) const;

    const SimWorld &m_world;
    SimQuery m_query;
    SimulationOptions m_options;
    std::uint64_t m_seed;
    SimResidents m_residents;
    std::optional<SimRobot> m_robot;
    std::vector<int> m_sighting;   ///< per resident: index in m_result.detections of its latest sighting
    std::vector<Detection> m_seen; ///< the detections as the planner reads them
    Strategy *m_strategy = nullptr;
    SimulationResult m_result;
    Seconds m_nextFrame = 0;
};

} // namespace musb
