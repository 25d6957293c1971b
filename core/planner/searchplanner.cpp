#include "searchplanner.h"

#include "beliefplanner.h"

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

Plan SearchPlanner::plan(const Query &query)
{
    Plan result;
    plan(query, result);
    return result;
}

void SearchPlanner::plan(const Query &query, Plan &result)
{
    if (m_belief)
        m_belief->plan(query, result);
    else
        m_literal->plan(query, result);
}

} // namespace musb
