#pragma once
// musb-belief as a strategy (SPEC §13): plan with the BeliefPlanner, drive the first macro-action's
// route hop by hop (every pass is negative information), search, and plan again after every
// search and every detection.

#include "planning/beliefplanner.h"
#include "simulation/strategy.h"

#include <vector>

namespace musb {

class SimWorld;

/// Executes belief plans one macro-action at a time.
class BeliefStrategy final : public Strategy
{
public:
    BeliefStrategy(const SimWorld &world, BeliefPlanner &planner, const StrategyContext &context);

    std::string name() const override { return std::string(planners::info(PlannerId::MusbBelief).name); }
    RobotCommand next(const RobotView &view) override;
    bool found(const RobotView &view, int resident) override;
    int plans() const override { return static_cast<int>(m_planDurations.size()); }
    double planMilliseconds() const override;
    std::vector<double> planDurationsMs() const override { return m_planDurations; }

    /// When each plan was made.
    const std::vector<Seconds> &planTimes() const { return m_planTimes; }
    /// A search begun: of which region, when, from where, and its sweep's length from there.
    struct Search
    {
        RegionIndex region = -1;
        Seconds start = 0;
        Point from;
        Seconds seconds = 0;
    };
    /// The searches begun, in order; the last is the one under way while searching.
    const std::vector<Search> &searches() const { return m_searches; }
    const LookMemory &looks() const { return m_looks; }

private:
    enum class Phase { Idle, Driving, Searching, Waiting, Holding };

    void settle(const RobotView &view);
    bool newSighting(const RobotView &view);
    void replan(const RobotView &view);
    /// The drive from → to along the route (ending at the door if to is the room to search).
    RobotCommand hop(RegionIndex from, RegionIndex to);

    const SimWorld &m_world;
    BeliefPlanner &m_planner;
    Seconds m_deadline = 0;
    LookMemory m_looks;
    Phase m_phase = Phase::Idle;
    bool m_replan = true;
    RegionIndex m_target = -1;         ///< the region to search next; −1: wait
    Seconds m_waitUntil = 0;
    Seconds m_searchAt = 0;            ///< a wait for an appointment's end: search m_target from then
    std::vector<RegionIndex> m_route;  ///< to m_target, from where the robot was when planned
    RegionIndex m_hopFrom = -1;
    RegionIndex m_hopTo = -1;
    Seconds m_cut = -1;                ///< when a find cut the search short
    size_t m_seenCount = 0;
    std::vector<Seconds> m_planTimes;
    std::vector<double> m_planDurations;
    std::vector<Search> m_searches;
};

} // namespace musb
