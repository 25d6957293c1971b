#include "planning/searchplanner.h"

#include "planning/beliefplanner.h"

namespace musb {

std::optional<PlannerKind> plannerKind(const std::string &name)
{
    if (name == "musb")
        return PlannerKind::Musb;
    if (name == "musb-belief")
        return PlannerKind::Belief;
    return std::nullopt;
}

std::string plannerName(PlannerKind kind)
{
    return kind == PlannerKind::Belief ? "musb-belief" : "musb";
}

SearchPlanner::SearchPlanner(const Precomputation &pre, PlannerKind kind)
    : m_kind(kind)
{
    if (kind == PlannerKind::Belief)
        m_belief = std::make_unique<BeliefPlanner>(pre);
    else
        m_literal = std::make_unique<Planner>(pre);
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
