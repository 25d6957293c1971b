#include "simulationrun.h"

#include "model/error.h"
#include "simulation/simulate.h"

#include <QCoreApplication>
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
        throw InputError("query", QCoreApplication::translate("musb::ui::SimulationRun", "there is no home to simulate yet").toStdString());
    SimulationOptions options = SimulationOptions::forHome(snapshot->pre->home());
    options.traceInterval = kTraceInterval;
    auto run = std::make_shared<SimulationRun>();
    run->snapshot = snapshot;
    run->strategy = strategy;
    run->seed = seed;
    run->result = simulate(*snapshot->pre, snapshot->query, strategy, seed, options); // as `musb simulate`
    return run;
}

} // namespace musb::ui
