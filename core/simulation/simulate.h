#pragma once
// One simulated run of a query (SPEC §7) as `musb simulate`, the studio's simulation panel and the
// experiment all make it: the query checked once, the strategy built from the run's seed, the
// simulator run.

#include "model/home.h"
#include "simulation/simulator.h"
#include "simulation/strategy.h"

#include <cstdint>
#include <string>

namespace musb {

class BeliefPlanner;
class Planner;
class Precomputation;
class SimWorld;

/// The query in the simulator's terms (resident and region indices), checked: every resident
/// known, present on the date and named once, at least one of them; the deadline after the start;
/// a start region (the query's, else the home's robot.start_region). Throws InputError naming
/// every fault.
SimQuery simulationQuery(const Precomputation &pre, const Query &query);

/// The context a strategy is made in for a run of q: the world, the planners, q's residents and
/// window, and seed (the strategy's own random stream).
StrategyContext strategyContext(const SimWorld &world, Planner &planner, const SimQuery &q, std::uint64_t seed,
                                BeliefPlanner *belief = nullptr);

/// One run of q with the strategy called `strategy`: the same seed, the same run. The planners
/// serve planning strategies (one each per thread; without belief, musb-belief makes its own).
/// Throws InputError for an unknown strategy.
SimulationResult simulate(const SimWorld &world, Planner &planner, const SimQuery &q, const std::string &strategy,
                          std::uint64_t seed, const SimulationOptions &options, BeliefPlanner *belief = nullptr);

/// The same for a query of the day, checked by simulationQuery(), over its own world and planner.
SimulationResult simulate(const Precomputation &pre, const Query &query, const std::string &strategy,
                          std::uint64_t seed, const SimulationOptions &options);

} // namespace musb
