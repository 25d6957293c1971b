#include "simulationrun.h"

#include "planner/error.h"
#include "planner/simrandom.h"
#include "planner/simworld.h"

#include <algorithm>

namespace musb::ui {

const TraceFrame *SimulationRun::frameAt(Seconds t) const
{
    const std::vector<TraceFrame> &trace = result.trace;
    if (trace.empty())
        return nullptr;
    auto after = std::upper_bound(trace.begin(), trace.end(), t,
                                  [](Seconds v, const TraceFrame &f) { return v < f.time; });
    return after == trace.begin() ? &trace.front() : &*(after - 1);
}

std::shared_ptr<const SimulationRun> simulateQuery(const SnapshotPtr &snapshot, const std::string &strategy,
                                                   std::uint64_t seed)
{
    if (!snapshot || !snapshot->pre)
        throw InputError("query", "there is no home to simulate yet");
    const Precomputation &pre = *snapshot->pre;
    const Home &home = pre.home();
    const Query &query = snapshot->query;
    SimQuery q;
    Issues issues;
    for (const std::string &id : query.find) {
        const int r = home.residentIndex(id);
        if (r < 0 || pre.isAbsent(r))
            issues.push_back(Issue::error(id, r < 0 ? "unknown resident" : "absent on this date"));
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

    const SimWorld world(pre);
    Planner planner(pre);
    StrategyContext context;
    context.world = &world;
    context.planner = &planner;
    context.queried = q.residents;
    context.start = q.start;
    context.deadline = q.deadline;
    context.seed = mixSeed(seed, 2); // as `musb simulate`: the same seed, the same run
    const std::unique_ptr<Strategy> s = makeStrategy(strategy, context);
    if (!s)
        throw InputError("strategy", "unknown strategy \"" + strategy + "\"");
    SimulationOptions options = SimulationOptions::forHome(home);
    options.traceInterval = kTraceInterval;
    Simulator simulator(world, q, options, seed);

    auto run = std::make_shared<SimulationRun>();
    run->snapshot = snapshot;
    run->strategy = strategy;
    run->seed = seed;
    run->result = simulator.run(*s);
    return run;
}

} // namespace musb::ui
