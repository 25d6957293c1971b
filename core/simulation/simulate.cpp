#include "simulation/simulate.h"

#include "planning/beliefplanner.h"
#include "model/error.h"
#include "model/floor.h"
#include "planning/planner.h"
#include "simulation/simrandom.h"
#include "simulation/simworld.h"
#include "simulation/strategy.h"

#include <algorithm>
#include <memory>

namespace musb {

SimQuery simulationQuery(const Precomputation &pre, const Query &query)
{
    const Home &home = pre.home();
    SimQuery q;
    Issues issues;
    for (const std::string &id : query.find) {
        const int r = home.residentIndex(id);
        if (r < 0 || pre.isAbsent(r))
            issues.push_back(Issue::error(id, r < 0 ? "unknown resident" : "absent on this date"));
        else if (std::find(q.residents.begin(), q.residents.end(), r) != q.residents.end())
            issues.push_back(Issue::error(id, "named twice"));
        q.residents.push_back(r);
    }
    if (q.residents.empty())
        issues.push_back(Issue::error("query", "choose at least one resident to find"));
    q.start = query.start;
    q.deadline = query.deadline;
    if (q.deadline <= q.start)
        issues.push_back(Issue::error("query", "the deadline is not after the start"));
    q.from = pre.floor().indexOf(query.from.empty() ? home.robotStartRegion : query.from);
    if (q.from < 0)
        issues.push_back(Issue::error("query", "the robot has no start region"));
    q.seen = query.seen;
    if (!issues.empty())
        throw InputError(issues);
    return q;
}

StrategyContext strategyContext(const SimWorld &world, Planner &planner, const SimQuery &q, std::uint64_t seed,
                                BeliefPlanner *belief)
{
    StrategyContext context;
    context.world = &world;
    context.planner = &planner;
    context.belief = belief;
    context.queried = q.residents;
    context.start = q.start;
    context.deadline = q.deadline;
    context.seed = seed;
    return context;
}

SimulationResult simulate(const SimWorld &world, Planner &planner, const SimQuery &q, const std::string &strategy,
                          std::uint64_t seed, const SimulationOptions &options, BeliefPlanner *belief)
{
    const PlannerInfo *info = planners::find(strategy);
    if (!info)
        throw InputError("strategy", "unknown strategy \"" + strategy + "\"");
    std::unique_ptr<BeliefPlanner> own;
    if (!belief && info->usesBeliefPlanner) {
        own = std::make_unique<BeliefPlanner>(world.precomputation());
        belief = own.get();
    }
    // The strategy's own stream; the simulator's derive from seed too.
    const StrategyContext context = strategyContext(world, planner, q, mixSeed(seed, 2), belief);
    const std::unique_ptr<Strategy> s = makeStrategy(info->id, context);
    Simulator simulator(world, q, options, seed);
    return simulator.run(*s);
}

SimulationResult simulate(const Precomputation &pre, const Query &query, const std::string &strategy,
                          std::uint64_t seed, const SimulationOptions &options)
{
    const SimQuery q = simulationQuery(pre, query);
    const SimWorld world(pre);
    Planner planner(pre);
    return simulate(world, planner, q, strategy, seed, options);
}

} // namespace musb
