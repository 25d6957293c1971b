#pragma once
// The M-USB Search as a strategy (paper §2–3): plan at the start and after every found queried
// resident, from the robot's current region, with all of the day's detections in L_lkr; execute the
// plan's actions step by step, keeping its timing. That is `musb`, literal. `musb-memory` is this
// project's improvement, named apart: in simulation the literal model re-checks rooms it has just
// seen empty (it has no negative information), so the variant remembers where the robot looked.

#include "planning/planner.h"
#include "simulation/strategy.h"

#include <memory>
#include <optional>
#include <vector>

namespace musb {

class BackwardInduction;
class SimWorld;
class TransitionSystem;

/// How the plans are executed; the defaults are the literal M-USB Search.
struct MusbOptions final
{
    std::string name = "musb";
    /// Start each of the plan's sequences no earlier than its planned time (the plan's timing);
    /// off: start it as soon as the last one is done.
    bool keepTiming = true;
    /// Plan again after every search that found nobody: L_lkr gets nothing from it, but the
    /// new plan starts from where the robot is and when.
    bool replanAfterSearch = false;
    /// > 0: remember where the robot looked without finding anyone still wanted, and scale the
    /// reward of those regions by 1 − c·exp(−(t − t_look)/memory) (c: the share of the region
    /// seen — 1 for a search, the sensing disc over the area when passing rep(R)); the plan is
    /// then solved again on that reward. The literal model has no such negative information.
    Seconds memory = 0;
};

/// Executes M-USB plans (SPEC §6 "Replanning").
class MusbStrategy final : public Strategy
{
public:
    MusbStrategy(const SimWorld &world, Planner &planner, const StrategyContext &context,
                 MusbOptions options = {});
    ~MusbStrategy() override;

    std::string name() const override { return m_options.name; }
    RobotCommand next(const RobotView &view) override;
    bool found(const RobotView &view, int resident) override;
    int plans() const override { return static_cast<int>(m_planTimes.size()); }
    double planMilliseconds() const override { return m_planMs; }
    std::vector<double> planDurationsMs() const override { return m_planDurations; }

    /// When each plan was made (its t0).
    const std::vector<Seconds> &planTimes() const { return m_planTimes; }
    /// The plan being executed, if any.
    const Plan *plan() const { return m_plan ? &*m_plan : nullptr; }

private:
    bool replan(const RobotView &view);
    void arrived(const RobotView &view);
    void look(RegionIndex r, Seconds t, Real coverage);
    Real memoryFactor(RegionIndex r, Seconds t) const;
    void solveWithMemory();

    const SimWorld &m_world;
    Planner &m_planner;
    MusbOptions m_options;
    Seconds m_deadline = 0;
    std::optional<Plan> m_plan;
    size_t m_cursor = 0;             ///< the next action of the plan to execute
    RegionIndex m_expected = -1;     ///< where the plan has the robot when m_cursor starts
    bool m_replan = true;
    bool m_driving = false;          ///< the last command was a drive
    std::vector<Seconds> m_planTimes;
    double m_planMs = 0;
    std::vector<double> m_planDurations;
    // Memory mode only.
    std::unique_ptr<TransitionSystem> m_system;
    std::unique_ptr<BackwardInduction> m_induction;
    std::vector<Seconds> m_lookTime;  ///< per region: when the robot last looked
    std::vector<Real> m_lookCoverage; ///< per region: how much of it it saw then
    RegionIndex m_lastRegion = -1;
};

} // namespace musb
