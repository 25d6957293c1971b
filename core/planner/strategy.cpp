#include "strategy.h"

#include "musbstrategy.h"
#include "randomwalk.h"
#include "simrandom.h"
#include "weightedinformedwalk.h"

namespace musb {

std::vector<std::string> strategyNames()
{
    return {"musb", "musb-memory", "wiw", "random"};
}

std::unique_ptr<Strategy> makeStrategy(const std::string &name, const StrategyContext &context)
{
    if (name == "musb" || name == "musb-memory") {
        if (!context.planner)
            return nullptr;
        MusbOptions options;
        options.name = name;
        if (name == "musb-memory") {
            // This project's improvement (see MusbOptions): negative information, replanning
            // after every search, and so no step timing to keep.
            options.memory = 600;
            options.replanAfterSearch = true;
            options.keepTiming = false;
        }
        return std::make_unique<MusbStrategy>(*context.world, *context.planner, context, options);
    }
    if (name == "wiw")
        return std::make_unique<WeightedInformedWalk>(*context.world, context.seed);
    if (name == "random")
        return std::make_unique<RandomWalk>(*context.world, context.seed);
    return nullptr;
}

} // namespace musb
