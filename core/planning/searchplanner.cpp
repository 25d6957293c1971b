#include "planning/searchplanner.h"

#include "planning/beliefplanner.h"

#include <stdexcept>

namespace musb {

SearchPlanner::SearchPlanner(const Precomputation &pre, PlannerId kind)
    : m_kind(kind)
{
    if (kind == PlannerId::MusbBelief)
        m_belief = std::make_unique<BeliefPlanner>(pre);
    else if (kind == PlannerId::Musb)
        m_literal = std::make_unique<Planner>(pre);
    else
        throw std::invalid_argument(std::string(planners::info(kind).name) + " plans for no robot: "
                                    + std::string(planners::info(kind).simulationOnly));
}

SearchPlanner::~SearchPlanner() = default;

Plan SearchPlanner::plan(const Query &query, const LookMemory *looks)
{
    Plan result;
    plan(query, result, looks);
    return result;
}

void SearchPlanner::plan(const Query &query, Plan &result, const LookMemory *looks)
{
    if (m_belief)
        m_belief->plan(query, result, looks);
    else
        m_literal->plan(query, result);
}

LookMemory SearchPlanner::noLooks() const
{
    return m_belief ? m_belief->noLooks() : LookMemory();
}

void SearchPlanner::recordPlan(const Plan &plan, Seconds until, LookMemory &looks) const
{
    if (m_belief)
        m_belief->recordPlan(plan, until, looks);
}

} // namespace musb
