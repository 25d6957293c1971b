#pragma once
// The paper's comparison (§3, SPEC §7): every strategy on a grid of N × deadline × runs, in
// parallel, with results that do not depend on the number of threads.

#include "simulation/simulator.h"
#include "model/types.h"

#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace musb {

class Precomputation;

struct ExperimentOptions final
{
    std::vector<std::string> strategies{"musb", "wiw", "random"};
    std::vector<int> ns{5, 10, 15};
    std::vector<int> deadlinesMin{10, 20, 30, 45, 60, 90, 120};
    int runs = 20;
    Seconds at = 13 * 3600 + 30 * 60;
    RegionIndex from = -1;   ///< −1: the home's robot.start_region
    std::uint64_t seed = 1;
    int threads = 0;         ///< 0: all cores
    SimulationOptions simulation;
    /// Called after each run with (runs done, runs in all), from the worker threads, serialised.
    std::function<void(int, int)> progress;
    /// Asked before each run, from the worker threads: once it returns true the runs not yet
    /// started are skipped and run() returns the ones done, with ExperimentResult::cancelled set.
    std::function<bool()> cancelled;
};

/// One run of one strategy (one CSV row).
struct ExperimentRun final
{
    std::string strategy;
    int n = 0;
    int deadlineMin = 0;
    int run = 0;
    std::uint64_t seed = 0;
    std::vector<int> queried;
    int found = 0;
    double successRate = 0;
    double meanSearchTimeMin = 0; ///< NaN if nobody was found
    int visitedRegions = 0;
    std::vector<double> searchTimesMin;
    double censoredTimeMin = 0;   ///< SimulationResult::censoredTimeMinutes()
    int plans = 0;
    double planMs = 0;
    std::vector<double> planDurationsMs;
};

/// The runs of one strategy, N and deadline together (a point of Fig. 5).
struct ExperimentCell final
{
    std::string strategy;
    int n = 0;
    int deadlineMin = 0;
    int runs = 0;
    double successRate = 0;   ///< mean over the runs
    double successRateSe = 0; ///< its standard error
    double meanSearchTimeMin = 0; ///< over the found persons of all runs; NaN if none
    double visitedRegions = 0;    ///< mean per run
    double censoredTimeMin = 0;   ///< mean per run (SPEC §13)
};

/// A row of Table 2: one strategy and N over all deadlines' runs.
struct Table2Row final
{
    std::string strategy;
    int n = 0;
    double meanSearchTimeMin = 0;
    double visitedRegions = 0;
    double successRate = 0;
    double censoredTimeMin = 0;
};

/// How long one strategy's (re)plans took over the whole experiment (SPEC §13).
struct StrategyTiming final
{
    std::string strategy;
    int plans = 0;
    double meanMs = 0;
    double p95Ms = 0; ///< nearest-rank 95th percentile
};

/// A row of the paper's Table 2 (SPEC §7), shown beside ours: mean search time per found person
/// (min) and visited regions per run, for N = 5, 10, 15.
struct PaperTable2Row final
{
    const char *strategy;
    double timeMin[3];
    int regions[3];

    /// The column of N in the paper's table, or −1 for an N it does not have.
    static int column(int n) { return n == 5 ? 0 : n == 10 ? 1 : n == 15 ? 2 : -1; }
};

/// The paper's Table 2: musb, wiw, random, in its order.
std::span<const PaperTable2Row> paperTable2();
/// The paper's row for strategy, or null where the paper has none.
const PaperTable2Row *paperTable2Row(const std::string &strategy);

struct ExperimentResult final
{
    ExperimentOptions options;
    std::vector<ExperimentRun> runs; ///< strategy-major, then N, deadline, run
    std::vector<ExperimentCell> cells;
    std::vector<Table2Row> table2;
    std::vector<StrategyTiming> timing; ///< in the order of options.strategies
    double precomputeMs = 0;
    double meanPlanMs = 0;
    int plans = 0;
    double seconds = 0;
    /// Stopped by ExperimentOptions::cancelled: runs, cells and table2 hold the runs finished.
    bool cancelled = false;

    /// One row per run: strategy, n, deadline_min, run, seed, found, success_rate,
    /// mean_search_time_min, visited_regions, censored_time_min.
    std::string csv() const;
};

/// The residents one run looks for, in the order it looks for them (SPEC §7): n of those present,
/// drawn with the run's seed (ExperimentRun::seed, the CSV's `seed`), ordered earliest available
/// first over [start, deadline). So `musb simulate --draw N --seed S` repeats a run of the CSV.
/// Throws InputError if fewer than n are present.
std::vector<int> drawResidents(const Precomputation &pre, int n, std::uint64_t runSeed, Seconds start,
                               Seconds deadline);

/// Runs the comparison over one shared Precomputation (each worker has its own Planner).
class Experiment final
{
public:
    /// Throws InputError for an unknown strategy or an impossible grid.
    Experiment(const Precomputation &pre, ExperimentOptions options);
    ~Experiment();

    ExperimentResult run();

    /// The seed of one (N, deadline, run), from the experiment's seed only.
    std::uint64_t runSeed(int n, int deadlineMin, int run) const;
    /// The query of one (N, deadline, run): N residents drawn at random, earliest available first.
    SimQuery query(int n, int deadlineMin, int run) const;
    /// The simulated world every run shares.
    const SimWorld &world() const { return *m_world; }

private:
    static std::vector<ExperimentCell> summarise(const std::vector<ExperimentRun> &runs);
    static std::vector<Table2Row> table2(const std::vector<ExperimentRun> &runs);
    static std::vector<StrategyTiming> timing(const std::vector<std::string> &strategies,
                                              const std::vector<ExperimentRun> &runs);

    const Precomputation &m_pre;
    ExperimentOptions m_options;
    std::unique_ptr<SimWorld> m_world;
};

} // namespace musb
