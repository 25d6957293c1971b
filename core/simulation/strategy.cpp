#include "simulation/strategy.h"

#include "simulation/beliefstrategy.h"
#include "simulation/musbstrategy.h"
#include "simulation/oraclestrategy.h"
#include "simulation/randomwalk.h"
#include "planning/planner.h"
#include "simulation/simrandom.h"
#include "simulation/weightedinformedwalk.h"

namespace musb {

std::unique_ptr<Strategy> makeStrategy(PlannerId id, const StrategyContext &context)
{
    switch (id) {
    case PlannerId::Musb:
    case PlannerId::MusbMemory: {
        if (!context.planner)
            return nullptr;
        MusbOptions options;
        options.name = planners::info(id).name;
        if (id == PlannerId::MusbMemory) {
            // This project's improvement (see MusbOptions): negative information, replanning
            // after every search, and so no step timing to keep.
            options.memory = 600;
            options.replanAfterSearch = true;
            options.keepTiming = false;
        }
        return std::make_unique<MusbStrategy>(*context.world, *context.planner, context, options);
    }
    case PlannerId::MusbBelief:
        return context.belief ? std::make_unique<BeliefStrategy>(*context.world, *context.belief, context) : nullptr;
    case PlannerId::WeightedWalk:
        return std::make_unique<WeightedInformedWalk>(*context.world, context.seed);
    case PlannerId::RandomWalk:
        return std::make_unique<RandomWalk>(*context.world, context.seed);
    case PlannerId::Oracle:
        return std::make_unique<OracleStrategy>(*context.world);
    }
    return nullptr;
}

std::unique_ptr<Strategy> makeStrategy(std::string_view name, const StrategyContext &context)
{
    const PlannerInfo *p = planners::find(name);
    return p ? makeStrategy(p->id, context) : nullptr;
}

} // namespace musb
