// Not a test: `planner_bench` times the literal planner on the corridor home of tests/planner (52
// regions, 25 residents) and prints medians of repeated runs. Targets (docs/speed.md): a day's
// pre-computation under 100 ms, a plan for K = 15 over 120 minutes under 10 ms, over 24 h under
// 200 ms. The same figures for a home file come from `musb bench`.

#include "../plannertesthomes.h"

#include "planning/planner.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <vector>

using namespace musb;

namespace {

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

double minimum(const std::vector<double> &v) { return *std::min_element(v.begin(), v.end()); }

Query query(const Home &home, size_t residents, Seconds start, Seconds deadline, const Date &date)
{
    Query q;
    for (size_t i = 0; i < residents && i < home.residents.size(); ++i)
        q.find.push_back(home.residents[i].id);
    q.start = start;
    q.deadline = deadline;
    q.date = date;
    return q;
}

} // namespace

int main()
{
    const Home home = test::corridorHome(13, 25);
    const Date tuesday = *Date::parse("2024-03-05");
    std::vector<double> precompute;
    for (int run = 0; run < 7; ++run)
        precompute.push_back(Precomputation(home, tuesday).milliseconds());
    const Precomputation pre(home, tuesday);
    Planner planner(pre);
    const Query twoHours = query(home, 15, test::hm(13, 30), test::hm(15, 30), tuesday);
    std::vector<double> fresh, reused, day;
    Plan plan;
    const std::clock_t cpu = std::clock();
    for (int run = 0; run < 21; ++run) {
        const auto start = std::chrono::steady_clock::now();
        planner.plan(twoHours, plan);
        reused.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    }
    const double cpuMs = 1000.0 * double(std::clock() - cpu) / CLOCKS_PER_SEC / 21;
    for (int run = 0; run < 11; ++run)
        fresh.push_back(planner.plan(twoHours).planMs);
    for (int run = 0; run < 5; ++run) {
        planner.plan(query(home, 15, 0, test::hm(24, 0), tuesday), plan);
        day.push_back(plan.planMs);
    }
    std::printf("52 regions, 25 residents\n"
                "pre-computation: median %.2f ms (min %.2f) of 7\n"
                "K=15, 720 steps: median %.2f ms (min %.2f, CPU %.2f) reusing the plan, %.2f ms new, of 21\n"
                "24 h, 8640 steps: median %.1f ms of 5\n",
                median(precompute), minimum(precompute), median(reused), minimum(reused), cpuMs, median(fresh),
                median(day));
    return 0;
}
