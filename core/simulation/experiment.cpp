#include "simulation/experiment.h"

#include "planning/beliefplanner.h"
#include "model/error.h"
#include "model/floor.h"
#include "planning/planner.h"
#include "planning/queryorder.h"
#include "simulation/simulate.h"
#include "simulation/simworld.h"
#include "simulation/threadpool.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <mutex>
#include <numeric>
#include <sstream>

namespace musb {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Sum final
{
    double searchTime = 0;
    int persons = 0;
    double visited = 0;
    double censored = 0;
    double success = 0;
    double successSquares = 0;
    int runs = 0;

    void add(const ExperimentRun &run)
    {
        for (double m : run.searchTimesMin)
            searchTime += m;
        persons += static_cast<int>(run.searchTimesMin.size());
        visited += run.visitedRegions;
        censored += run.censoredTimeMin;
        success += run.successRate;
        successSquares += run.successRate * run.successRate;
        ++runs;
    }
    double meanSearchTime() const { return persons ? searchTime / persons : kNaN; }
};

/// Sums each stretch of consecutive runs that sameGroup(first, run) holds for and calls
/// done(first, sum) for it, in the runs' order.
template <class SameGroup, class Done>
void forEachGroup(const std::vector<ExperimentRun> &runs, SameGroup sameGroup, Done done)
{
    for (size_t i = 0; i < runs.size();) {
        Sum sum;
        size_t j = i;
        for (; j < runs.size() && sameGroup(runs[i], runs[j]); ++j)
            sum.add(runs[j]);
        done(runs[i], sum);
        i = j;
    }
}

std::string formatNumber(double value, int decimals)
{
    if (!std::isfinite(value))
        return {};
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
    return buffer;
}

constexpr PaperTable2Row kPaperTable2[] = {{"musb", {10.3, 12.1, 16.5}, {48, 55, 68}},
                                          {"wiw", {15.5, 18.1, 23.2}, {176, 194, 202}},
                                          {"random", {14.6, 15.9, 24.0}, {119, 137, 214}}};

} // namespace

std::span<const PaperTable2Row> paperTable2()
{
    return kPaperTable2;
}

const PaperTable2Row *paperTable2Row(const std::string &strategy)
{
    for (const PaperTable2Row &row : kPaperTable2)
        if (strategy == row.strategy)
            return &row;
    return nullptr;
}

Experiment::Experiment(const Precomputation &pre, ExperimentOptions options)
    : m_pre(pre)
    , m_options(std::move(options))
    , m_world(std::make_unique<SimWorld>(pre))
{
    Issues issues;
    for (const std::string &s : m_options.strategies)
        if (!planners::find(s))
            issues.push_back(Issue::error(s, "unknown strategy \"" + s + "\""));
    int present = 0;
    for (int r = 0; r < m_world->residentCount(); ++r)
        present += m_world->resident(r).absent ? 0 : 1;
    for (int n : m_options.ns)
        if (n < 1 || n > present)
            issues.push_back(Issue::error("n", "cannot query " + std::to_string(n) + " residents: the home has "
                                                   + std::to_string(present) + " present"));
    for (int d : m_options.deadlinesMin)
        if (d <= 0 || m_options.at + d * 60.0 > kDaySeconds)
            issues.push_back(Issue::error("deadline", "a deadline of " + std::to_string(d)
                                                          + " minutes does not fit into the day"));
    if (m_options.runs < 1)
        issues.push_back(Issue::error("runs", "at least one run is needed"));
    if (m_options.from < 0)
        m_options.from = pre.floor().indexOf(pre.home().robotStartRegion);
    if (m_options.from < 0)
        issues.push_back(Issue::error("from", "the robot has no start region"));
    if (!issues.empty())
        throw InputError(issues);
}

Experiment::~Experiment() = default;

std::uint64_t Experiment::runSeed(int n, int deadlineMin, int run) const
{
    std::uint64_t s = mixSeed(m_options.seed, static_cast<std::uint64_t>(n));
    s = mixSeed(s, static_cast<std::uint64_t>(deadlineMin));
    return mixSeed(s, static_cast<std::uint64_t>(run));
}

std::vector<int> drawResidents(const Precomputation &pre, int n, std::uint64_t runSeed, Seconds start,
                               Seconds deadline)
{
    SimRandom random(mixSeed(runSeed, 7));
    std::vector<int> pool;
    for (int r = 0; r < static_cast<int>(pre.home().residents.size()); ++r)
        if (!pre.isAbsent(r))
            pool.push_back(r);
    if (n < 0 || n > static_cast<int>(pool.size()))
        throw InputError("n", "cannot draw " + std::to_string(n) + " residents: " + std::to_string(pool.size())
                                  + " are present on this date");
    for (int i = 0; i < n; ++i) // a partial Fisher–Yates shuffle: the first n are the draw
        std::swap(pool[static_cast<size_t>(i)],
                  pool[static_cast<size_t>(i + random.below(static_cast<int>(pool.size()) - i))]);
    pool.resize(static_cast<size_t>(n));
    return earliestAvailableFirst(pre, pool, start, deadline);
}

SimQuery Experiment::query(int n, int deadlineMin, int run) const
{
    SimQuery q;
    q.start = m_options.at;
    q.deadline = m_options.at + deadlineMin * 60.0;
    q.from = m_options.from;
    q.residents = drawResidents(m_pre, n, runSeed(n, deadlineMin, run), q.start, q.deadline);
    return q;
}

ExperimentResult Experiment::run()
{
    const auto started = std::chrono::steady_clock::now();
    struct Job final
    {
        size_t strategy;
        int n;
        int deadlineMin;
        int run;
    };
    std::vector<Job> jobs;
    for (size_t s = 0; s < m_options.strategies.size(); ++s)
        for (int n : m_options.ns)
            for (int d : m_options.deadlinesMin)
                for (int r = 0; r < m_options.runs; ++r)
                    jobs.push_back({s, n, d, r});

    ExperimentResult result;
    result.options = m_options;
    result.options.progress = nullptr;
    result.options.cancelled = nullptr;
    result.runs.resize(jobs.size());
    std::vector<char> finished(jobs.size(), 0);
    std::atomic<bool> stopped{false};
    const int threads = effectiveThreads(m_options.threads, static_cast<int>(jobs.size()));
    std::vector<std::unique_ptr<Planner>> planners(static_cast<size_t>(threads));
    std::vector<std::unique_ptr<BeliefPlanner>> beliefs(static_cast<size_t>(threads));
    std::mutex progressMutex;
    int done = 0;

    parallelFor(static_cast<int>(jobs.size()), threads, [&](int worker, int item) {
        if (stopped.load() || (m_options.cancelled && m_options.cancelled())) {
            stopped.store(true);
            return; // cancelled: the items not started are skipped, one check each
        }
        const Job &job = jobs[static_cast<size_t>(item)];
        std::unique_ptr<Planner> &planner = planners[static_cast<size_t>(worker)];
        if (!planner)
            planner = std::make_unique<Planner>(m_pre);
        std::unique_ptr<BeliefPlanner> &belief = beliefs[static_cast<size_t>(worker)];
        if (!belief && planners::find(m_options.strategies[job.strategy])->usesBeliefPlanner)
            belief = std::make_unique<BeliefPlanner>(m_pre);
        const std::uint64_t seed = runSeed(job.n, job.deadlineMin, job.run);
        const SimQuery q = query(job.n, job.deadlineMin, job.run);

        const SimulationResult sim = simulate(*m_world, *planner, q, m_options.strategies[job.strategy], seed,
                                              m_options.simulation, belief.get());

        ExperimentRun &out = result.runs[static_cast<size_t>(item)];
        out.strategy = m_options.strategies[job.strategy];
        out.n = job.n;
        out.deadlineMin = job.deadlineMin;
        out.run = job.run;
        out.seed = seed;
        out.queried = q.residents;
        out.found = static_cast<int>(sim.found.size());
        out.successRate = sim.successRate();
        out.searchTimesMin = sim.searchTimesMinutes();
        out.meanSearchTimeMin = sim.meanSearchTimeMinutes();
        out.visitedRegions = sim.visitedRegions();
        out.censoredTimeMin = sim.censoredTimeMinutes();
        out.plans = sim.plans;
        out.planMs = sim.planMs;
        out.planDurationsMs = sim.planDurationsMs;
        finished[static_cast<size_t>(item)] = 1;
        if (m_options.progress) {
            const std::lock_guard<std::mutex> lock(progressMutex);
            m_options.progress(++done, static_cast<int>(jobs.size()));
        }
    });

    if (stopped.load()) {
        result.cancelled = true;
        size_t kept = 0; // keep the finished runs, in the grid's order
        for (size_t i = 0; i < result.runs.size(); ++i)
            if (finished[i])
                result.runs[kept++] = std::move(result.runs[i]);
        result.runs.resize(kept);
    }
    result.cells = summarise(result.runs);
    result.table2 = table2(result.runs);
    result.timing = timing(m_options.strategies, result.runs);
    result.precomputeMs = m_pre.milliseconds();
    double planMs = 0;
    for (const ExperimentRun &r : result.runs) {
        result.plans += r.plans;
        planMs += r.planMs;
    }
    result.meanPlanMs = result.plans ? planMs / result.plans : 0;
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    return result;
}

std::vector<ExperimentCell> Experiment::summarise(const std::vector<ExperimentRun> &runs)
{
    // runs are grouped by (strategy, n, deadline) already, in the grid's order.
    std::vector<ExperimentCell> cells;
    const auto sameCell = [](const ExperimentRun &a, const ExperimentRun &b) {
        return a.strategy == b.strategy && a.n == b.n && a.deadlineMin == b.deadlineMin;
    };
    forEachGroup(runs, sameCell, [&cells](const ExperimentRun &first, const Sum &sum) {
        ExperimentCell c;
        c.strategy = first.strategy;
        c.n = first.n;
        c.deadlineMin = first.deadlineMin;
        c.runs = sum.runs;
        c.successRate = sum.success / sum.runs;
        const double variance = sum.runs > 1
            ? std::max(0.0, (sum.successSquares - sum.success * sum.success / sum.runs) / (sum.runs - 1))
            : 0.0;
        c.successRateSe = std::sqrt(variance / sum.runs);
        c.meanSearchTimeMin = sum.meanSearchTime();
        c.visitedRegions = sum.visited / sum.runs;
        c.censoredTimeMin = sum.censored / sum.runs;
        cells.push_back(c);
    });
    return cells;
}

std::vector<Table2Row> Experiment::table2(const std::vector<ExperimentRun> &runs)
{
    std::vector<Table2Row> rows;
    const auto sameRow = [](const ExperimentRun &a, const ExperimentRun &b) {
        return a.strategy == b.strategy && a.n == b.n;
    };
    forEachGroup(runs, sameRow, [&rows](const ExperimentRun &first, const Sum &sum) {
        rows.push_back({first.strategy, first.n, sum.meanSearchTime(), sum.visited / sum.runs, sum.success / sum.runs,
                        sum.censored / sum.runs});
    });
    return rows;
}

std::vector<StrategyTiming> Experiment::timing(const std::vector<std::string> &strategies,
                                               const std::vector<ExperimentRun> &runs)
{
    std::vector<StrategyTiming> timings;
    for (const std::string &s : strategies) {
        std::vector<double> ms;
        for (const ExperimentRun &r : runs)
            if (r.strategy == s)
                ms.insert(ms.end(), r.planDurationsMs.begin(), r.planDurationsMs.end());
        StrategyTiming t;
        t.strategy = s;
        t.plans = static_cast<int>(ms.size());
        if (!ms.empty()) {
            t.meanMs = std::accumulate(ms.begin(), ms.end(), 0.0) / static_cast<double>(ms.size());
            const size_t rank = static_cast<size_t>(std::ceil(0.95 * static_cast<double>(ms.size()))) - 1;
            std::nth_element(ms.begin(), ms.begin() + static_cast<std::ptrdiff_t>(rank), ms.end());
            t.p95Ms = ms[rank];
        }
        timings.push_back(t);
    }
    return timings;
}

std::string ExperimentResult::csv() const
{
    std::ostringstream out;
    out << "strategy,n,deadline_min,run,seed,found,success_rate,mean_search_time_min,visited_regions,"
           "censored_time_min\n";
    for (const ExperimentRun &r : runs)
        out << r.strategy << ',' << r.n << ',' << r.deadlineMin << ',' << r.run << ',' << r.seed << ','
            << r.found << ',' << formatNumber(r.successRate, 4) << ','
            << formatNumber(r.meanSearchTimeMin, 3) << ',' << r.visitedRegions << ','
            << formatNumber(r.censoredTimeMin, 3) << '\n';
    return out.str();
}

} // namespace musb
