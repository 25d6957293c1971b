// `musb bench HOME` (SPEC §10): pre-computation and planning times, the paper's Fig. 6.

#include "command/context.h"
#include "command/planneroption.h"
#include "planning/searchplanner.h"

#include "planning/planner.h"
#include "planning/planningcontext.h"

#include <QJsonArray>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <functional>

namespace musb::command {

namespace {

constexpr double kMinCellSeconds = 0.3; ///< default: repeat a measurement for at least this long
constexpr int kMinRepeats = 5;
constexpr int kMaxRepeats = 1000;
constexpr double kPaperPrecomputeMs = 40510; ///< paper §3: 40.51 s at start-up
constexpr double kPaperPlanMs = 4800;        ///< paper §3: 4.8 s for K = 15, 120 min

struct Cell final
{
    int k = 0;
    int horizonMinutes = 0;
    double medianMs = 0;     ///< warm: one Planner reused, as the studio and the robot link do
    double p95Ms = 0;        ///< warm, the 95th percentile (nearest rank)
    int repeats = 0;
    double coldMedianMs = 0; ///< cold: a fresh Planner each time (its workspace not yet touched)
    double cpuMedianMs = 0;  ///< warm, the thread's CPU time: what a busy machine does not inflate
};

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    const size_t n = v.size();
    return n == 0 ? 0 : n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

double threadCpuMs()
{
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return double(ts.tv_sec) * 1e3 + double(ts.tv_nsec) / 1e6;
}

double cpuMillisecondsOf(const std::function<void()> &run)
{
    const double begin = threadCpuMs();
    run();
    return threadCpuMs() - begin;
}

double millisecondsOf(const std::function<void()> &run)
{
    const auto begin = std::chrono::steady_clock::now();
    run();
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - begin).count();
}

double percentile95(std::vector<double> v)
{
    if (v.empty())
        return 0;
    std::sort(v.begin(), v.end());
    return v[static_cast<size_t>(std::ceil(0.95 * double(v.size()))) - 1];
}

/// Repeats a measurement (run() returns its milliseconds): `repeat` times, or (0) until
/// kMinCellSeconds and kMinRepeats are reached; the median and the count (and, if asked, the
/// 95th percentile).
std::pair<double, int> timeMedian(int repeat, const std::function<double()> &run, double *p95 = nullptr)
{
    std::vector<double> ms;
    double total = 0;
    while (repeat > 0 ? int(ms.size()) < repeat
                      : (int(ms.size()) < kMinRepeats || total < kMinCellSeconds * 1000)
                            && int(ms.size()) < kMaxRepeats) {
        ms.push_back(run());
        total += ms.back();
    }
    if (p95)
        *p95 = percentile95(ms);
    return {median(ms), int(ms.size())};
}

/// The first k residents present on date, in the home's order.
std::vector<std::string> firstResidents(const Home &home, const Date &date, int k)
{
    std::vector<std::string> ids;
    for (const Resident &r : home.residents)
        if (int(ids.size()) < k && !r.isAbsentOn(date))
            ids.push_back(r.id);
    return ids;
}

QString milliseconds(double ms) { return QString::number(ms, 'f', ms < 10 ? 2 : 1); }

void printCells(QTextStream &out, const std::vector<Cell> &cells, const std::vector<int> &ks,
                const std::vector<int> &horizons, double Cell::*value)
{
    out << "  " << QStringLiteral("K").leftJustified(6);
    for (int h : horizons)
        out << QStringLiteral("%1 min").arg(h).rightJustified(11);
    out << '\n';
    for (int k : ks) {
        out << "  " << QString::number(k).leftJustified(6);
        for (int h : horizons)
            for (const Cell &c : cells)
                if (c.k == k && c.horizonMinutes == h)
                    out << milliseconds(c.*value).rightJustified(11);
        if (k == 15 && std::find(horizons.begin(), horizons.end(), 120) != horizons.end())
            out << "   paper (120 min): " << QString::number(kPaperPlanMs, 'f', 0);
        out << '\n';
    }
}

void printTable(QTextStream &out, double precomputeMs, int precomputeRepeats, const std::vector<Cell> &cells,
                const std::vector<int> &ks, const std::vector<int> &horizons)
{
    out << "Pre-computation: " << milliseconds(precomputeMs) << " ms (median of " << precomputeRepeats
        << ")   paper: " << QString::number(kPaperPrecomputeMs / 1000, 'f', 2) << " s\n\n"
        << "Planning, median ms per plan (paper: " << QString::number(kPaperPlanMs / 1000, 'f', 1)
        << " s for K = 15, 120 min), one Planner reused as the studio and the robot link do:\n";
    printCells(out, cells, ks, horizons, &Cell::medianMs);
    out << "\nThe same, 95th percentile:\n";
    printCells(out, cells, ks, horizons, &Cell::p95Ms);
    out << "\nThe same, CPU time of the planning thread (what a busy machine does not inflate):\n";
    printCells(out, cells, ks, horizons, &Cell::cpuMedianMs);
    out << "\nThe first plan of a fresh Planner (its workspace's memory not yet touched):\n";
    printCells(out, cells, ks, horizons, &Cell::coldMedianMs);
}

} // namespace

int benchCommand(Context &ctx)
{
    ctx.addHomeOptions();
    ctx.addValueOption(QStringLiteral("k"), QStringLiteral("LIST"), QStringLiteral("numbers of residents K (the first K)"), QStringLiteral("1,5,10,15"));
    ctx.addValueOption(QStringLiteral("horizon"), QStringLiteral("LIST"), QStringLiteral("plan horizons in minutes"), QStringLiteral("10,30,60,120"));
    ctx.addValueOption(QStringLiteral("repeat"), QStringLiteral("N"), QStringLiteral("runs per measurement (default: ≥ 0.3 s and ≥ 5)"));
    ctx.addValueOption(QStringLiteral("at"), QStringLiteral("TIME"), QStringLiteral("start of the queries"), QStringLiteral("13:30"));
    ctx.addValueOption(QStringLiteral("from"), QStringLiteral("REGION"), QStringLiteral("the robot's region (default robot.start_region)"));
    addPlannerOption(ctx);
    ctx.addDateOption();
    ctx.addJsonOption();
    ctx.parse();
    const PlannerId kind = plannerOption(ctx);
    const std::vector<int> ks = ctx.intList(QStringLiteral("k"), {1, 5, 10, 15});
    const std::vector<int> horizons = ctx.intList(QStringLiteral("horizon"), {10, 30, 60, 120});
    const int repeat = ctx.integer(QStringLiteral("repeat"), 0, 1);
    const Seconds at = ctx.time(QStringLiteral("at"));
    const Date date = ctx.date();
    const LoadedHome loaded = ctx.loadHome(date);
    const Home &home = loaded.home();
    const std::string from = ctx.region(home, QStringLiteral("from"), home.robotStartRegion);
    for (int h : horizons)
        if (at + h * 60.0 > kDaySeconds)
            throw CommandExit::input(QStringLiteral("--horizon %1: the deadline is after 24:00").arg(h));

    PlanningContext planning(home, loaded.learned);
    // The pre-computation alone (as the paper's 40 s), not the copy of the home a context keeps.
    const auto [precomputeMs, precomputeRepeats] = timeMedian(repeat, [&] {
        return millisecondsOf([&] { const Precomputation pre(planning.home(), date, planning.learned().get()); });
    });
    const Precomputation &pre = *planning.precomputation(date);
    std::vector<Cell> cells;
    for (int k : ks) {
        Query query;
        query.find = firstResidents(home, date, k);
        if (int(query.find.size()) < k)
            ctx.printWarning({}, Issue::warning("k", "K = " + std::to_string(k) + ": only "
                                                         + std::to_string(query.find.size()) + " residents are present"));
        query.start = at;
        query.from = from;
        query.date = date;
        query.seen = loaded.detections;
        for (int h : horizons) {
            query.deadline = at + h * 60.0;
            // Warm: the Planner keeps only its workspace between plans (no result is reused);
            // one plan first so that its memory is touched. Cold: a fresh Planner each time.
            SearchPlanner warm(pre, kind);
            warm.plan(query);
            double p95 = 0;
            const auto [ms, n] = timeMedian(repeat, [&] { return millisecondsOf([&] { warm.plan(query); }); }, &p95);
            const auto [coldMs, coldN] = timeMedian(repeat, [&] {
                SearchPlanner planner(pre, kind);
                return millisecondsOf([&] { planner.plan(query); });
            });
            (void)coldN;
            const auto [cpuMs, cpuN] = timeMedian(repeat, [&] { return cpuMillisecondsOf([&] { warm.plan(query); }); });
            (void)cpuN;
            cells.push_back(Cell{k, h, ms, p95, n, coldMs, cpuMs});
        }
    }

    if (!ctx.json()) {
        ctx.out() << "Planner: " << qs(planners::info(kind).name) << "\n";
        printTable(ctx.out(), precomputeMs, precomputeRepeats, cells, ks, horizons);
        return ExitOk;
    }
    QJsonArray plans;
    for (const Cell &c : cells)
        plans.append(QJsonObject{{QStringLiteral("k"), c.k},
                                 {QStringLiteral("horizon_min"), c.horizonMinutes},
                                 {QStringLiteral("median_ms"), c.medianMs},
                                 {QStringLiteral("p95_ms"), c.p95Ms},
                                 {QStringLiteral("cold_median_ms"), c.coldMedianMs},
                                 {QStringLiteral("cpu_median_ms"), c.cpuMedianMs},
                                 {QStringLiteral("repeats"), c.repeats}});
    ctx.writeJson({{QStringLiteral("strategy"), qs(planners::info(kind).name)},
                   {QStringLiteral("precompute_ms"), precomputeMs},
                   {QStringLiteral("precompute_repeats"), precomputeRepeats},
                   {QStringLiteral("plans"), plans},
                   {QStringLiteral("date"), qs(date.toString())},
                   {QStringLiteral("at"), timeString(at)},
                   {QStringLiteral("from"), qs(from)}});
    return ExitOk;
}

} // namespace musb::command
