#include "planning/plannerregistry.h"

#include <array>
#include <stdexcept>

namespace musb::planners {

namespace {

constexpr std::array<PlannerInfo, 6> kPlanners{{
    {PlannerId::Musb, "musb", "the paper's M-USB, literal", true, {}, false},
    {PlannerId::MusbMemory, "musb-memory", "the paper's, with a memory of where the robot looked", false,
     "it exists as the simulated robot's strategy only (the paper's planner replanned after every search)", false},
    {PlannerId::MusbBelief, "musb-belief", "this project's planner, the default", true, {}, true},
    {PlannerId::WeightedWalk, "wiw", "the Weighted Informed Walk", false, "a walk is no plan: it exists only in simulation",
     false},
    {PlannerId::RandomWalk, "random", "the Random Walk", false, "a walk is no plan: it exists only in simulation", false},
    {PlannerId::Oracle, "oracle", "sees where residents truly are: the limit", false,
     "the oracle sees where residents truly are and exists only in simulation", false},
}};

std::string join(bool robotOnly, bool withSummary)
{
    std::string text;
    for (const PlannerInfo &p : kPlanners) {
        if (robotOnly && !p.plansForRobot)
            continue;
        text += text.empty() ? "" : ", ";
        text += p.name;
        if (withSummary)
            text += std::string(" (") + std::string(p.summary) + ")";
    }
    return text;
}

} // namespace

std::span<const PlannerInfo> all()
{
    return kPlanners;
}

const PlannerInfo *find(std::string_view name)
{
    for (const PlannerInfo &p : kPlanners)
        if (p.name == name)
            return &p;
    return nullptr;
}

const PlannerInfo &info(PlannerId id)
{
    for (const PlannerInfo &p : kPlanners)
        if (p.id == id)
            return p;
    throw std::invalid_argument("no planner with this id");
}

const PlannerInfo &defaultPlanner()
{
    return info(PlannerId::MusbBelief);
}

std::vector<std::string> names(bool robotOnly)
{
    std::vector<std::string> out;
    for (const PlannerInfo &p : kPlanners)
        if (!robotOnly || p.plansForRobot)
            out.emplace_back(p.name);
    return out;
}

std::string namesText(bool robotOnly)
{
    return join(robotOnly, false);
}

std::string describe(bool robotOnly)
{
    return join(robotOnly, true);
}

} // namespace musb::planners
