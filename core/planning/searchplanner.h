#pragma once
// The planner a user plans with (SPEC §13): the paper's M-USB, literal (Planner, SPEC §6), or this
// project's belief planner (BeliefPlanner, the default of the studio, `plan` and `dispatch`),
// behind one facade that makes the same Plan.

#include "planning/beliefplanner.h"
#include "planning/planner.h"
#include "planning/plannerregistry.h"

#include <memory>
#include <string>

namespace musb {

class BeliefPlanner;

/// Plans queries with the chosen planner; reusable, not thread-safe per instance.
class SearchPlanner final
{
public:
    /// kind: one that plans for a robot (planners::info(kind).plansForRobot; std::invalid_argument
    /// for any other).
    explicit SearchPlanner(const Precomputation &pre, PlannerId kind = PlannerId::MusbBelief);
    ~SearchPlanner();
    SearchPlanner(const SearchPlanner &) = delete;
    SearchPlanner &operator=(const SearchPlanner &) = delete;

    /// As Planner::plan: throws InputError for a query that does not hold. looks: what the robot
    /// has seen of the floor since the search began (musb-belief's negative information; the
    /// literal planner has no such thing and ignores it).
    Plan plan(const Query &query, const LookMemory *looks = nullptr);
    void plan(const Query &query, Plan &result, const LookMemory *looks = nullptr);

    /// No looks yet, for this floor (empty for the literal planner).
    LookMemory noLooks() const;
    /// Adds to looks what the robot carried out of plan up to `until` (BeliefPlanner::recordPlan).
    void recordPlan(const Plan &plan, Seconds until, LookMemory &looks) const;

    PlannerId kind() const { return m_kind; }
    std::string name() const { return std::string(planners::info(m_kind).name); }

private:
    PlannerId m_kind;
    std::unique_ptr<Planner> m_literal;
    std::unique_ptr<BeliefPlanner> m_belief;
};

} // namespace musb
