#pragma once
// One simulated run of the previewed query (SPEC §7, as `musb simulate` runs it), kept with the
// snapshot it was made from so that the home and floor outlive the playback.

#include "simulation/simulator.h"
#include "preview/previewsnapshot.h"

#include <memory>
#include <string>

namespace musb::ui {

/// The record of one run and what it ran on.
struct SimulationRun final
{
    SnapshotPtr snapshot;
    std::string strategy;
    std::uint64_t seed = 0;
    SimulationResult result;

    const Home &home() const { return snapshot->pre->home(); }
    const Floor &floor() const { return snapshot->pre->floor(); }
    /// The frame shown at time t: the last one at or before t (the first before the start).
    const TraceFrame *frameAt(Seconds t) const;
};

/// Seconds between the trace's frames: the simulator's tick, so playback shows every move.
constexpr Seconds kTraceInterval = 1;

/// Runs the snapshot's query with strategy and seed (the seeds as `musb simulate --seed`).
/// Throws InputError for a query the simulator cannot run (no residents, unknown region, …).
std::shared_ptr<const SimulationRun> simulateQuery(const SnapshotPtr &snapshot, const std::string &strategy,
                                                   std::uint64_t seed);

} // namespace musb::ui
