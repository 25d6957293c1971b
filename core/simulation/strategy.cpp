#include "simulation/strategy.h"

#include "simulation/beliefstrategy.h"
#include "simulation/musbstrategy.h"
#include "simulation/oraclestrategy.h"
#include "simulation/randomwalk.h"
#include "planning/planner.h"
#include "simulation/simrandom.h"
#include "simulation/weightedinformedwalk.h"

namespace musb {

std::vector<std::string> strategyNames()
{
    return {"musb", "musb-memory", "musb-belief", "wiw", "random", "oracle"};
}

std::string strategyNamesText()
{
    std::string text;
    for (const std::string &name : strategyNames())
        text += (text.empty() ? "" : ", ") + name;
    return text;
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
    if (name == "musb-belief")
        return context.belief ? std::make_unique<BeliefStrategy>(*context.world, *context.belief, context) : nullptr;
    if (name == "wiw")
        return std::make_unique<WeightedInformedWalk>(*context.world, context.seed);
    if (name == "random")
        return std::make_unique<RandomWalk>(*context.world, context.seed);
    if (name == "oracle")
        return std::make_unique<OracleStrategy>(*context.world);
    return nullptr;
}

} // namespace musb
