// The strategies (paper §3, SPEC §7): the Weighted Informed Walk's weights and sampler, its
// repeat rule, stochastic universal sampling, and M-USB's replanning when it finds someone.

#include "../simulator/simtesthomes.h"

#include "model/floor.h"
#include "simulation/musbstrategy.h"
#include "simulation/simulate.h"
#include "planning/beliefplanner.h"
#include "planning/planner.h"
#include "planning/plannerregistry.h"
#include "planning/searchplanner.h"
#include "simulation/simrandom.h"
#include "simulation/simworld.h"
#include "simulation/universalsampler.h"
#include "model/validation.h"
#include "simulation/weightedinformedwalk.h"

#include <QTest>

#include <algorithm>
#include <cmath>
#include <deque>
#include <numeric>

using namespace musb;
using namespace musb::simtest;

namespace {

/// A corridor h (0–16 × 0–2) with eight private rooms p1…p8 above it (2 m wide each) and a common
/// room g east of it; r1…r8 live in p1…p8.
Home combOfEightResidents()
{
    Home h;
    h.name = "comb";
    h.classes = standardClasses();
    h.regions = {region("h", "corridor", rectangle(0, 0, 16, 2)), region("g", "common", rectangle(16, 0, 20, 4))};
    h.doorways = {doorway("h", "g", {16, 0.5}, {16, 1.5})};
    for (int i = 0; i < 8; ++i) {
        const std::string room = "p" + std::to_string(i + 1);
        h.regions.push_back(region(room, "private", rectangle(2 * i, 2, 2 * i + 2, 5)));
        h.doorways.push_back(doorway("h", room, {2 * i + 0.5, 2}, {2 * i + 1.5, 2}));
        h.residents.push_back(resident("r" + std::to_string(i + 1), room));
    }
    h.robotStartRegion = "g";
    return h;
}

std::vector<int> residentsOf(const Home &home, std::initializer_list<const char *> ids)
{
    std::vector<int> out;
    for (const char *id : ids)
        out.push_back(home.residentIndex(id));
    return out;
}

} // namespace

class TestStrategies : public QObject
{
    Q_OBJECT

private slots:
    void wiwWeights_data();
    void wiwWeights();
    void wiwSamplerMatchesWeights();
    void wiwNeverRepeatsTheLastFour();
    void universalSamplingCounts_data();
    void universalSamplingCounts();
    void musbReplansWhenItFinds_data();
    void musbReplansWhenItFinds();
    void strategyNames();
};

void TestStrategies::wiwWeights_data()
{
    // Ring: a common, b corridor, c (r1's) and d (r2's) private. Hand-computed from 0.5 / 0.25 /
    // 0.25, each split equally over its regions; a class without regions drops out.
    QTest::addColumn<QStringList>("remaining");
    QTest::addColumn<QList<double>>("expected"); // a, b, c, d
    QTest::newRow("r1") << QStringList{"r1"} << QList<double>{0.25, 0.125, 0.5, 0.125};
    QTest::newRow("r1, r2") << QStringList{"r1", "r2"} << QList<double>{0.25, 0.25, 0.25, 0.25};
    QTest::newRow("nobody") << QStringList{} << QList<double>{0.5, 0.5 / 3, 0.5 / 3, 0.5 / 3};
}

void TestStrategies::wiwWeights()
{
    QFETCH(QStringList, remaining);
    QFETCH(QList<double>, expected);
    const Home home = ringHome();
    QVERIFY(valid(home));
    const Precomputation pre(home, testDate());
    const SimWorld world(pre);
    WeightedInformedWalk wiw(world, 1);
    std::vector<int> residents;
    for (const QString &id : remaining)
        residents.push_back(home.residentIndex(id.toStdString()));
    const std::vector<Real> w = wiw.weights(residents);
    QCOMPARE(int(w.size()), 4);
    for (const char *id : {"a", "b", "c", "d"}) {
        const int r = pre.floor().indexOf(id);
        QVERIFY2(std::abs(w[size_t(r)] - expected[int(id[0] - 'a')]) < 1e-12, id);
    }
}

void TestStrategies::wiwSamplerMatchesWeights()
{
    const Home home = combOfEightResidents();
    QVERIFY(valid(home));
    const Precomputation pre(home, testDate());
    const SimWorld world(pre);
    WeightedInformedWalk wiw(world, 42);
    wiw.setRepeatRule(false);
    const std::vector<int> remaining = residentsOf(home, {"r2", "r5", "r7"});
    // 0.5 over p2, p5, p7; 0.25 on g; 0.25 over h and the five other rooms.
    std::vector<double> expected(10, 0.25 / 6);
    expected[size_t(pre.floor().indexOf("g"))] = 0.25;
    for (const char *p : {"p2", "p5", "p7"})
        expected[size_t(pre.floor().indexOf(p))] = 0.5 / 3;
    const std::vector<bool> eligible(10, true);
    const int draws = 60000;
    std::vector<int> count(10, 0);
    for (int i = 0; i < draws; ++i)
        ++count[size_t(wiw.pick(remaining, eligible))];
    for (size_t r = 0; r < 10; ++r) {
        const double share = double(count[r]) / draws;
        // SUS batches are tighter than independent draws: 4 binomial standard errors is generous.
        const double tolerance = 4 * std::sqrt(expected[r] * (1 - expected[r]) / draws);
        QVERIFY2(std::abs(share - expected[r]) < tolerance,
                 qPrintable(QStringLiteral("%1: %2 vs %3").arg(QString::fromStdString(pre.floor().regionId(int(r)))).arg(share).arg(expected[r])));
    }
}

void TestStrategies::wiwNeverRepeatsTheLastFour()
{
    const Home home = combOfEightResidents();
    QVERIFY(valid(home));
    const Precomputation pre(home, testDate());
    const SimWorld world(pre);
    WeightedInformedWalk wiw(world, 7);
    const std::vector<int> remaining = residentsOf(home, {"r1"}); // p1 weighs 0.5: it wants repeats
    const std::vector<bool> eligible(10, true);
    std::deque<int> last;
    std::vector<int> count(10, 0);
    for (int i = 0; i < 5000; ++i) {
        const int r = wiw.pick(remaining, eligible);
        QVERIFY(r >= 0);
        QVERIFY2(std::find(last.begin(), last.end(), r) == last.end(), "picked one of the last 4 searched");
        wiw.searched(r);
        last.push_back(r);
        if (last.size() > 4)
            last.pop_front();
        ++count[size_t(r)];
    }
    // p1 comes back as soon as the rule allows: every fifth search at most, and about that often.
    const int p1 = count[size_t(pre.floor().indexOf("p1"))];
    QVERIFY(p1 <= 1000);
    QVERIFY(p1 > 800);
}

void TestStrategies::universalSamplingCounts_data()
{
    QTest::addColumn<QList<double>>("weights");
    QTest::addColumn<int>("n");
    QTest::newRow("equal") << QList<double>{1, 1, 1, 1} << 8;
    QTest::newRow("skewed") << QList<double>{0.5, 0.25, 0.125, 0.125} << 10;
    QTest::newRow("with zeros") << QList<double>{0, 3, 0, 1, 0} << 7;
    QTest::newRow("one pointer") << QList<double>{0.2, 0.8} << 1;
}

void TestStrategies::universalSamplingCounts()
{
    QFETCH(QList<double>, weights);
    QFETCH(int, n);
    const std::vector<Real> w(weights.begin(), weights.end());
    const double total = std::accumulate(w.begin(), w.end(), 0.0);
    SimRandom random(3);
    for (int trial = 0; trial < 200; ++trial) {
        const std::vector<int> picks = UniversalSampler::sample(w, n, random);
        QCOMPARE(int(picks.size()), n);
        for (size_t i = 0; i < w.size(); ++i) {
            // Equally spaced pointers: each item ⌊n·w⌋ or ⌈n·w⌉ times, never a zero-weight one.
            const int k = int(std::count(picks.begin(), picks.end(), int(i)));
            const double expected = n * w[i] / total;
            QVERIFY(k >= int(std::floor(expected + 1e-9)) && k <= int(std::ceil(expected - 1e-9)));
        }
    }
}

void TestStrategies::musbReplansWhenItFinds_data()
{
    QTest::addColumn<QString>("strategy");
    QTest::newRow("musb") << "musb";
    QTest::newRow("musb-memory") << "musb-memory";
}

void TestStrategies::musbReplansWhenItFinds()
{
    QFETCH(QString, strategy);
    const Home home = findHome();
    QVERIFY(valid(home));
    const Precomputation pre(home, testDate());
    const SimWorld world(pre);
    Planner planner(pre);
    const SimQuery q = simQuery(pre, residentsOf(home, {"r1", "r2"}), kAt, 900, "e");
    const StrategyContext context = strategyContext(world, planner, q, 5);
    MusbOptions options;
    if (strategy == "musb-memory") {
        options.memory = 600;
        options.replanAfterSearch = true;
        options.keepTiming = false;
    }
    MusbStrategy musb(world, planner, context, options);
    SimulationOptions sim = SimulationOptions::forHome(home);
    sim.residents.pMiss = 0;
    Simulator simulator(world, q, sim, 9);
    const SimulationResult result = simulator.run(musb);

    // r1 is found once the robot is near c; r2 is seen in p2 on the way, unavailable: not found.
    QCOMPARE(result.found.size(), size_t(1));
    QCOMPARE(result.found[0].resident, home.residentIndex("r1"));
    const Seconds found = result.found[0].time;
    QVERIFY(found > kAt);
    const bool sawR2 = std::any_of(result.detections.begin(), result.detections.end(), [&](const SimDetection &d) {
        return d.resident == home.residentIndex("r2") && !d.available;
    });
    QVERIFY2(sawR2, "the unavailable resident's detection was not recorded");
    const std::vector<Seconds> &plans = musb.planTimes();
    QCOMPARE(plans.front(), kAt);
    QVERIFY(plans.size() >= 2);
    // The next plan after the find: after the minute's stop, and after finishing a drive under way.
    const auto next = std::upper_bound(plans.begin(), plans.end(), found);
    QVERIFY(next != plans.end());
    QVERIFY(*next >= found + 60);
    QVERIFY(*next <= found + 60 + 20);
    if (strategy == "musb")
        QCOMPARE(plans.size(), size_t(2)); // the literal M-USB plans only when it finds someone
    QVERIFY(musb.plan());
    const Plan &last = *musb.plan();
    QCOMPARE(last.query.find, std::vector<std::string>{"r2"});
    const bool seenR1 = std::any_of(last.query.seen.begin(), last.query.seen.end(),
                                    [](const Detection &d) { return d.resident == "r1" && d.region == "c"; });
    QVERIFY2(seenR1, "the detection did not reach L_lkr");
    QCOMPARE(result.plans, int(plans.size()));
}

void TestStrategies::strategyNames()
{
    // The registry: every planner once, in a fixed order, the default a robot planner; only musb
    // and musb-belief plan for a robot, and each of the others says why not.
    const std::vector<std::string> names = planners::names();
    QCOMPARE(names, (std::vector<std::string>{"musb", "musb-memory", "musb-belief", "wiw", "random", "oracle"}));
    QCOMPARE(planners::names(true), (std::vector<std::string>{"musb", "musb-belief"}));
    QCOMPARE(planners::defaultPlanner().id, PlannerId::MusbBelief);
    QVERIFY(planners::defaultPlanner().plansForRobot);
    QCOMPARE(planners::namesText(true), std::string("musb, musb-belief"));
    for (const PlannerInfo &p : planners::all()) {
        QCOMPARE(planners::find(p.name), &p);
        QCOMPARE(&planners::info(p.id), &p);
        QCOMPARE(p.simulationOnly.empty(), p.plansForRobot);
    }
    QVERIFY(!planners::find("nonsense"));
    QVERIFY(!planners::find("Oracle")); // names are exact
    StrategyContext none; // no world needed to be refused
    QVERIFY(!makeStrategy("nonsense", none));

    // Every entry makes the simulated robot's strategy, which reports the registry's name.
    const Home home = findHome();
    QVERIFY(valid(home));
    const Precomputation pre(home, testDate());
    const SimWorld world(pre);
    Planner planner(pre);
    BeliefPlanner belief(pre);
    const SimQuery q = simQuery(pre, residentsOf(home, {"r1", "r2"}), kAt, 900, "e");
    const StrategyContext context = strategyContext(world, planner, q, 5, &belief);
    for (const PlannerInfo &p : planners::all()) {
        const std::unique_ptr<Strategy> s = makeStrategy(p.id, context);
        QVERIFY2(s, p.name.data());
        QCOMPARE(s->name(), std::string(p.name));
    }
    // A planning strategy without its planner is refused, not made half.
    StrategyContext noBelief = context;
    noBelief.belief = nullptr;
    QVERIFY(!makeStrategy(PlannerId::MusbBelief, noBelief));

    // SearchPlanner plans with the robot planners only.
    for (const PlannerInfo &p : planners::all()) {
        if (p.plansForRobot)
            QCOMPARE(SearchPlanner(pre, p.id).name(), std::string(p.name));
        else
            QVERIFY_THROWS_EXCEPTION(std::invalid_argument, SearchPlanner(pre, p.id));
    }
}

QTEST_GUILESS_MAIN(TestStrategies)
#include "tst_strategies.moc"
