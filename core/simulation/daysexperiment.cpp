#include "simulation/daysexperiment.h"

#include "model/error.h"
#include "model/floor.h"
#include "model/issue.h"
#include "planning/planner.h"
#include "simulation/simrandom.h"
#include "simulation/simulate.h"
#include "simulation/simworld.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string_view>

namespace musb {

namespace {

double millisecondsSince(std::chrono::steady_clock::time_point start)
{
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

/// A day's evidence per resident: where she was seen, and the searches that missed her.
struct Evidence final
{
    std::vector<std::vector<LearnedBehaviour::Observation>> seen;
    std::vector<std::vector<LearnedBehaviour::Look>> missed;
    int sightings = 0;
    int missedLooks = 0;
};

void addRun(Evidence &e, const SimulationResult &run, const Floor &floor, const Home &home, Seconds slot)
{
    // A sighting counts in every slot it lasted through (first, every slot after, last).
    for (const SimDetection &d : run.detections) {
        auto &seen = e.seen[static_cast<size_t>(d.resident)];
        for (Seconds t = d.first; t < d.last; t += slot)
            seen.push_back({t, d.region});
        seen.push_back({d.last, d.region});
        ++e.sightings;
    }
    for (const Detection &d : run.query.seen) { // the staff's, before the search
        const int r = home.residentIndex(d.resident);
        const RegionIndex region = floor.indexOf(d.region);
        if (r >= 0 && region >= 0) {
            e.seen[static_cast<size_t>(r)].push_back({d.time, region});
            ++e.sightings;
        }
    }
    // A search of a region that did not see her there is a look that missed her.
    std::vector<LearnedBehaviour::Look> looks;
    for (const SimAction &a : run.actions)
        if (a.kind == SimAction::Kind::Search && a.end > a.start)
            looks.push_back({a.start, a.end, a.region});
    std::vector<std::vector<LearnedBehaviour::Look>> spans(e.missed.size());
    for (const SimDetection &d : run.detections)
        spans[static_cast<size_t>(d.resident)].push_back({d.first, d.last, d.region});
    for (size_t r = 0; r < e.missed.size(); ++r) {
        const std::vector<LearnedBehaviour::Look> missed = LearnedBehaviour::missedBy(looks, spans[r]);
        e.missed[r].insert(e.missed[r].end(), missed.begin(), missed.end());
        e.missedLooks += static_cast<int>(missed.size());
    }
}

std::vector<Table2Row> rowsOf(const ExperimentResult &result, const std::string &suffix)
{
    std::vector<Table2Row> rows = result.table2;
    for (Table2Row &r : rows)
        r.strategy += suffix;
    return rows;
}

/// A day of the learners: what they knew, their grid with it, and the night after (SPEC §15).
void learnersDay(const Home &home, const DaysExperimentOptions &options, const ExperimentOptions &grid, const Date &date,
             LearnedBehaviour &learned, DayResult &out)
{
    const Weekday weekday = date.weekday();
    const LearnedBehaviour today = learned.forWeekday(weekday, options.minDays.value_or(home.params.learnedMinDays));
    const Precomputation taught(home, date, &today);
    {
        double sum = 0;
        int count = 0;
        const Seconds end = grid.at + 60.0 * *std::max_element(grid.deadlinesMin.begin(), grid.deadlinesMin.end());
        for (int r = 0; r < static_cast<int>(home.residents.size()); ++r)
            if (!taught.isAbsent(r))
                for (Seconds t = grid.at; t < end; t += 600) {
                    sum += taught.likelihood(r, t, {}).weights[2];
                    ++count;
                }
        out.learnedWeight = count > 0 ? sum / count : 0;
    }
    ExperimentOptions learning = grid;
    learning.strategies = options.learners;
    Experiment draws(taught, learning);
    const std::vector<Table2Row> rows = rowsOf(draws.run(), "+learned");
    out.rows.insert(out.rows.end(), rows.begin(), rows.end());

    // The night: what the robot's real day saw — its first searches with what it knew — and
    // the staff's sightings, learned per weekday and for all days.
    {
        const SimWorld &world = draws.world();
        Planner planner(taught);
        Evidence e;
        e.seen.resize(home.residents.size());
        e.missed.resize(home.residents.size());
        for (int s = 0; s < options.searchesPerDay; ++s) {
            const int n = grid.ns.front();
            const int deadline = grid.deadlinesMin.back();
            const SimulationResult run = simulate(world, planner, draws.query(n, deadline, s), options.learners.front(),
                                                  draws.runSeed(n, deadline, s), grid.simulation);
            addRun(e, run, taught.floor(), home, home.params.learnedSlot);
        }
        const auto learning = std::chrono::steady_clock::now();
        for (size_t r = 0; r < home.residents.size(); ++r)
            if (!taught.isAbsent(static_cast<int>(r)))
                learned.learnDay(home.residents[r].id, weekday, e.seen[r], e.missed[r], home.params.alpha);
        learned.countDay(weekday);
        out.learnMs = millisecondsSince(learning);
        out.sightings = e.sightings;
        out.missedLooks = e.missedLooks;
    }
}

} // namespace

const Table2Row *DayResult::row(const std::string &strategy, int n) const
{
    for (const Table2Row &r : rows)
        if (r.strategy == strategy && r.n == n)
            return &r;
    return nullptr;
}

namespace {
constexpr std::string_view kLearnedSuffix = "+learned";
} // namespace

std::string learnedName(const std::string &strategy)
{
    return strategy + std::string(kLearnedSuffix);
}

bool isLearnedName(const std::string &row)
{
    return row.size() > kLearnedSuffix.size() && std::string_view(row).substr(row.size() - kLearnedSuffix.size()) == kLearnedSuffix;
}

std::string strategyOfRow(const std::string &row)
{
    return isLearnedName(row) ? row.substr(0, row.size() - kLearnedSuffix.size()) : row;
}

DaysExperimentResult runDays(const Home &home, DaysExperimentOptions options)
{
    const auto started = std::chrono::steady_clock::now();
    Issues issues;
    if (options.days < 1 || options.days > 366)
        issues.push_back(Issue::error("days", "the days must be between 1 and 366"));
    for (const std::string &l : options.learners)
        if (std::find(options.grid.strategies.begin(), options.grid.strategies.end(), l) == options.grid.strategies.end())
            issues.push_back(Issue::error(l, "the learner " + l + " is not one of the strategies"));
    if (!issues.empty())
        throw InputError(std::move(issues));

    DaysExperimentResult result;
    result.options = options;
    result.options.progress = nullptr;
    result.options.cancelled = nullptr;
    options.grid.cancelled = options.cancelled;
    result.strategies = options.grid.strategies;
    for (const std::string &l : options.learners)
        result.strategies.push_back(learnedName(l));
    LearnedBehaviour learned(home);

    for (int day = 0; day < options.days; ++day) {
        if (options.cancelled && options.cancelled()) {
            result.cancelled = true;
            break;
        }
        const Date date = Date::fromDaysSinceEpoch(options.first.daysSinceEpoch() + day);
        const Weekday weekday = date.weekday();
        DayResult out;
        out.date = date;
        out.weekdayTable = learned.daysSeen(weekday) >= options.minDays.value_or(home.params.learnedMinDays);
        // Every strategy on the day's draws without learning, the learners again with it.
        ExperimentOptions grid = options.grid;
        grid.seed = day == 0 ? options.grid.seed : mixSeed(options.grid.seed, static_cast<std::uint64_t>(day));
        const Precomputation fresh(home, date);
        const ExperimentResult plain = Experiment(fresh, grid).run();
        out.rows = rowsOf(plain, "");
        if (!options.learners.empty())
            learnersDay(home, options, grid, date, learned, out);
        if (options.cancelled && options.cancelled()) { // the day's grid was cut short: not a day
            result.cancelled = true;
            break;
        }
        result.days.push_back(std::move(out));
        if (options.progress)
            options.progress(day + 1, options.days);
    }
    result.learned = std::move(learned);
    result.seconds = millisecondsSince(started) / 1000;
    return result;
}

} // namespace musb
