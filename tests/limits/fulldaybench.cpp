// fullday_bench [--runs N]: a 24-hour plan (00:00–24:00, dt 10 s: 8,640 steps) on the default
// home for K = 1, 3, 5 residents — the median and the worst of N plans with one Planner, and the
// first plan of a fresh Planner (its buffers allocated). The target: under 200 ms.

#include "document/homefile.h"
#include "planning/planner.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QStringList>

#include <algorithm>
#include <cstdio>

using namespace musb;

int main(int argc, char **argv)
{
    QCoreApplication app(argc, argv);
    const QStringList args = app.arguments();
    const qsizetype at = args.indexOf(QStringLiteral("--runs"));
    const int runs = at >= 0 && at + 1 < args.size() ? std::max(1, args[at + 1].toInt()) : 9;
    const doc::LoadResult loaded = doc::loadHomeFile(QStringLiteral(MUSB_FLOORPLANS "/default-home.json"));
    if (!loaded.ok()) {
        std::fprintf(stderr, "the default home does not load\n");
        return 1;
    }
    const Home &home = loaded.document->home;
    QElapsedTimer timer;
    timer.start();
    const Precomputation pre(home, Date{2024, 3, 4}, nullptr);
    std::printf("precompute %.1f ms; %d plans per K, 00:00-24:00\n", double(timer.nsecsElapsed()) / 1e6, runs);
    for (int k : {1, 3, 5}) {
        Query query;
        for (int i = 0; i < k; ++i)
            query.find.push_back(home.residents[size_t(i)].id);
        query.start = 0;
        query.deadline = kDaySeconds;
        Planner planner(pre);
        Plan plan;
        std::vector<double> ms;
        double first = 0;
        for (int r = 0; r <= runs; ++r) {
            timer.restart();
            planner.plan(query, plan);
            const double t = double(timer.nsecsElapsed()) / 1e6;
            if (r == 0)
                first = t;
            else
                ms.push_back(t);
        }
        std::sort(ms.begin(), ms.end());
        std::printf("K = %d: %d steps, median %.1f ms, worst %.1f ms, first (fresh buffers) %.1f ms\n", k, plan.steps,
                    ms[ms.size() / 2], ms.back(), first);
    }
    return 0;
}
