// Eq. 18–20, Algorithms 1–2: backward induction equals an exhaustive search over all plans on tiny
// floors (cool-down 0), dead ends, ties, h of Eq. 20 from the plan's own remainder.

#include "../plannertesthomes.h"

#include "planning/backwardinduction.h"
#include "model/floor.h"
#include "planning/transitionsystem.h"

#include <QTest>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

using namespace musb;

namespace {

constexpr double kMinusInfinity = -std::numeric_limits<double>::infinity();

struct Exhaustive
{
    const TransitionSystem &ts;
    const Matrix &r;
    const BackwardInduction::Mask &allowed;
    double gamma;
    long plans = 0;

    bool offered(const TransitionSystem::Action &a, int t) const
    {
        return allowed.size() == 0 || !a.barrable || allowed(t, a.region);
    }
    // max over every sequence of offered actions from s at step t to the horizon of Σ γ^k R.
    double best(int s, int t)
    {
        if (t == r.rows()) {
            ++plans;
            return 0;
        }
        double value = kMinusInfinity;
        for (const TransitionSystem::Action &a : ts.actionsOf(s)) {
            if (!offered(a, t))
                continue;
            const double rest = best(a.successor, t + 1);
            if (rest == kMinusInfinity)
                continue;
            value = std::max(value, a.attractivity * r(t, a.region) + gamma * rest);
        }
        return value;
    }
};

/// Two or three regions with T^s ≤ 2 and T^d ≤ 2 (some with a crossing step).
Home tinyFloor(int variant)
{
    Home home;
    home.classes = test::standardClasses();
    switch (variant) {
    case 0: // two 4 × 3 m rooms: T^s = 2, T^d = 1
        home = test::rowHome({"common", "private"});
        break;
    case 1: // a 13 × 1.5 m room (T^s = 2) and a 3 × 3 m one (T^s = 1): len 8 m → T^d = 2, cross 1 (from the long one)
        home.regions = {test::room("long", "corridor", 0, 0, 13, 1.5), test::room("small", "private", 13, 0, 16, 3)};
        home.doorways = {test::door("long", "small", Point(13, 0.25), Point(13, 1.25))};
        break;
    default: // three rooms: the pair above plus a 4 × 4 m one (T^s = 2) off the small room
        home.regions = {test::room("long", "corridor", 0, 0, 13, 1.5), test::room("small", "private", 13, 0, 16, 3),
                        test::room("side", "common", 16, 0, 20, 4)};
        home.doorways = {test::door("long", "small", Point(13, 0.25), Point(13, 1.25)),
                         test::door("small", "side", Point(16, 1), Point(16, 2))};
        break;
    }
    home.robotStartRegion = home.regions[0].id;
    return home;
}

Matrix randomRewards(int steps, int regions, unsigned seed)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0, 1);
    Matrix r(steps, regions);
    for (int t = 0; t < steps; ++t)
        for (int k = 0; k < regions; ++k)
            r(t, k) = u(rng);
    return r;
}

} // namespace

class TestBackwardInduction : public QObject
{
    Q_OBJECT

private slots:
    void tinyFloorsHaveTheShapesWanted();
    void matchesExhaustiveSearch_data();
    void matchesExhaustiveSearch();
    void valueIsTheDiscountedSumOfTheExtractedPlan();
    void tiesGoToTheFirstAction();
    void deadEndsAreAvoided();
    void hZeroesTheEarlierSearch();
    void earlierOfTwoSearchesEarnsNothing();
    void hFollowsThePlansRemainder_data();
    void hFollowsThePlansRemainder();
    void shorterHorizonReusesBuffers();
};

void TestBackwardInduction::tinyFloorsHaveTheShapesWanted()
{
    const Floor one(tinyFloor(1));
    QCOMPARE(one.searchSteps(0), 2);
    QCOMPARE(one.searchSteps(1), 1);
    QCOMPARE(one.drives(0)[0].steps, 2);
    QCOMPARE(one.drives(0)[0].crossSteps, 1);
    QCOMPARE(one.drives(1)[0].crossSteps, 0);
    const Floor two(tinyFloor(2));
    QCOMPARE(two.searchSteps(2), 2);
    for (RegionIndex k = 0; k < two.regionCount(); ++k)
        for (const DrivePath &d : two.drives(k))
            QVERIFY(d.steps <= 2);
}

void TestBackwardInduction::matchesExhaustiveSearch_data()
{
    QTest::addColumn<int>("variant");
    QTest::addColumn<int>("steps");
    QTest::addColumn<unsigned>("seed");
    QTest::addColumn<bool>("barred");
    for (int variant = 0; variant < 3; ++variant)
        for (int steps : {1, 2, 5, 8})
            for (unsigned seed : {1u, 2u, 3u})
                for (bool barred : {false, true})
                    QTest::addRow("floor %d, H=%d, seed %u%s", variant, steps, seed, barred ? ", barred" : "")
                        << variant << steps << seed << barred;
}

void TestBackwardInduction::matchesExhaustiveSearch()
{
    QFETCH(int, variant);
    QFETCH(int, steps);
    QFETCH(unsigned, seed);
    QFETCH(bool, barred);
    const Home home = tinyFloor(variant);
    const Floor floor(home);
    const TransitionSystem ts(floor, home.params);
    const Matrix r = randomRewards(steps, floor.regionCount(), seed);
    BackwardInduction::Mask allowed;
    if (barred) {
        std::mt19937 rng(seed * 7 + 1);
        allowed.resize(steps, floor.regionCount());
        for (int t = 0; t < steps; ++t)
            for (int k = 0; k < floor.regionCount(); ++k)
                allowed(t, k) = (rng() % 4) != 0;
    }
    BackwardInduction bi(ts);
    bi.solve(r, allowed, {0.9, 0, true});
    for (RegionIndex start = 0; start < floor.regionCount(); ++start) {
        Exhaustive search{ts, r, allowed, 0.9};
        const double expected = search.best(ts.idleState(start), 0);
        const double got = bi.value(ts.idleState(start));
        if (expected == kMinusInfinity) {
            QCOMPARE(got, kMinusInfinity);
            continue;
        }
        QVERIFY2(std::abs(got - expected) <= 1e-12 * std::max(1.0, std::abs(expected)),
                 qPrintable(QString("start %1: %2 vs %3").arg(start).arg(got, 0, 'g', 17).arg(expected, 0, 'g', 17)));
        QVERIFY(search.plans > 0);
    }
}

void TestBackwardInduction::valueIsTheDiscountedSumOfTheExtractedPlan()
{
    const Home home = test::corridorHome(3, 0);
    const Floor floor(home);
    const TransitionSystem ts(floor, home.params);
    const Matrix r = randomRewards(300, floor.regionCount(), 11);
    BackwardInduction bi(ts);
    for (int cooldown : {0, 1, 4}) {
        for (bool hDrives : {true, false}) {
            bi.solve(r, {}, {0.99, cooldown, hDrives});
            std::vector<int> plan;
            bi.extract(ts.idleState(0), plan);
            QCOMPARE(plan.size(), size_t(300));
            std::vector<double> rewards;
            bi.rewards(plan, r, rewards);
            double sum = 0, discount = 1;
            for (double x : rewards) {
                sum += discount * x;
                discount *= 0.99;
            }
            QVERIFY2(std::abs(sum - bi.value(ts.idleState(0))) <= 1e-9 * std::abs(sum),
                     qPrintable(QString("cooldown %1: %2 vs %3").arg(cooldown).arg(sum).arg(bi.value(0))));
        }
    }
}

void TestBackwardInduction::tiesGoToTheFirstAction()
{
    const Home home = test::rowHome({"common", "private"});
    const Floor floor(home);
    const TransitionSystem ts(floor, home.params);
    BackwardInduction bi(ts);
    bi.solve(Matrix::Zero(6, 2), {}, {0.99, 4, true}); // every action earns 0: rest wins everywhere
    for (int t = 0; t < 6; ++t)
        for (RegionIndex k = 0; k < 2; ++k)
            QCOMPARE(ts.action(bi.policy(t, k)).kind, ActionKind::Rest);
}

void TestBackwardInduction::deadEndsAreAvoided()
{
    // Floor 1: the long room's search takes 2 steps, the drive out 2 (phase 0 still in the long room,
    // before the crossing, so allowed while it is barred). Bar the long room at steps 1–2: a search
    // begun at step 0 is a dead end; resting first or driving at once both work, driving earns more.
    const Home home = tinyFloor(1);
    const Floor floor(home);
    const TransitionSystem ts(floor, home.params);
    Matrix r = Matrix::Constant(3, 2, 1.0);
    BackwardInduction::Mask allowed = BackwardInduction::Mask::Ones(3, 2);
    allowed(1, 0) = 0;
    allowed(2, 0) = 0;
    BackwardInduction bi(ts);
    bi.solve(r, allowed, {0.99, 0, true});
    QVERIFY(std::isfinite(bi.value(0)));
    std::vector<int> plan;
    bi.extract(0, plan);
    QCOMPARE(ts.action(plan[0]).kind, ActionKind::Drive);
    QCOMPARE(ts.action(plan[1]).region, 1);
    // Barring the small room at steps 1 and 2 too leaves nothing: −∞.
    allowed(1, 1) = 0;
    allowed(2, 1) = 0;
    bi.solve(r, allowed, {0.99, 0, true});
    QCOMPARE(bi.value(0), kMinusInfinity);
}

void TestBackwardInduction::hZeroesTheEarlierSearch()
{
    // One region only (no drives): a 4 × 3 m room, T^s = 2, constant reward, γ = 1, cool-down 2.
    // Backwards: at step 19 a search (1/12) beats a rest (0.7/12); at 18 a search starting there
    // earns 2/12; before that every rest and every search has a later search start of the same
    // room in its future, so h = 0 (Eq. 20) and rest wins the ties: the greedy h of Algorithm 2
    // rests unrewarded for 18 steps and searches at the end, U_0 = 2/12.
    const Home home = test::rowHome({"common"});
    const Floor floor(home);
    const TransitionSystem ts(floor, home.params);
    const Matrix r = Matrix::Constant(20, 1, 1.0);
    BackwardInduction bi(ts);
    bi.solve(r, {}, {1.0, 2, true});
    QVERIFY(std::abs(bi.value(0) - 2.0 / 12) < 1e-15);
    std::vector<int> plan;
    bi.extract(0, plan);
    std::vector<double> rewards;
    bi.rewards(plan, r, rewards);
    for (size_t t = 0; t < 18; ++t) {
        QCOMPARE(ts.action(plan[t]).kind, ActionKind::Rest);
        QCOMPARE(rewards[t], 0.0);
    }
    QVERIFY(ts.action(plan[18]).startsSearch);
    QCOMPARE(rewards[18], 1.0 / 12);
    QCOMPARE(rewards[19], 1.0 / 12);
}

void TestBackwardInduction::earlierOfTwoSearchesEarnsNothing()
{
    // One 4 × 3 m room (T^s = 2), resting worth nothing (a = 0); r = 1 at steps 0–1 and 4–5, else 0.
    // Without h the best plan searches twice: U_0 = (1 + γ + γ⁴ + γ⁵)/12. With a cool-down of 4 the
    // earlier search would earn 0 — the later one starts within the cool-down — so U_0 = (γ⁴ + γ⁵)/12
    // and the plan does not search at step 0.
    Home home = test::rowHome({"common"});
    home.params.a = 0;
    const Floor floor(home);
    const TransitionSystem ts(floor, home.params);
    Matrix r(6, 1);
    r << 1, 1, 0, 0, 1, 1;
    const double g = 0.9;
    BackwardInduction bi(ts);
    bi.solve(r, {}, {g, 0, true});
    QVERIFY(std::abs(bi.value(0) - (1 + g + std::pow(g, 4) + std::pow(g, 5)) / 12) < 1e-15);
    bi.solve(r, {}, {g, 4, true});
    QVERIFY(std::abs(bi.value(0) - (std::pow(g, 4) + std::pow(g, 5)) / 12) < 1e-15);
    QCOMPARE(ts.action(bi.policy(0, 0)).kind, ActionKind::Rest);
    // Searching at step 0 is offered, but h makes it worth nothing: its R′ is 0 in this plan's future.
    std::vector<int> plan;
    bi.extract(0, plan);
    std::vector<int> searchFirst = plan;
    searchFirst[0] = ts.actionBegin(0) + 1;                         // search_k^0
    searchFirst[1] = ts.actionBegin(ts.action(searchFirst[0]).successor); // search_k^1
    std::vector<double> rewards;
    bi.rewards(searchFirst, r, rewards);
    QCOMPARE(rewards[0], 0.0);
    QCOMPARE(rewards[1], 0.0);
}

// On a larger floor with random rewards: every extracted reward is δ·r times the h the plan's own
// remainder implies (next `cooldown` search starts / entries), and Σ γ^t R′ = U_0.
void TestBackwardInduction::hFollowsThePlansRemainder_data()
{
    QTest::addColumn<int>("cooldown");
    QTest::addColumn<bool>("hDrives");
    QTest::addColumn<unsigned>("seed");
    for (int cooldown : {1, 2, 4})
        for (bool hDrives : {true, false})
            for (unsigned seed : {5u, 6u})
                QTest::addRow("cooldown %d, hDrives %d, seed %u", cooldown, int(hDrives), seed) << cooldown << hDrives << seed;
}

void TestBackwardInduction::hFollowsThePlansRemainder()
{
    QFETCH(int, cooldown);
    QFETCH(bool, hDrives);
    QFETCH(unsigned, seed);
    const Home home = test::corridorHome(2, 0);
    const Floor floor(home);
    const TransitionSystem ts(floor, home.params);
    const Matrix r = randomRewards(200, floor.regionCount(), seed);
    BackwardInduction bi(ts);
    bi.solve(r, {}, {0.99, cooldown, hDrives});
    std::vector<int> plan;
    bi.extract(0, plan);
    std::vector<double> rewards;
    bi.rewards(plan, r, rewards);
    int zeroedSearches = 0;
    for (size_t t = 0; t < plan.size(); ++t) {
        const TransitionSystem::Action &a = ts.action(plan[t]);
        std::vector<int> starts, entries;
        for (size_t u = t + 1; u < plan.size(); ++u) {
            const TransitionSystem::Action &b = ts.action(plan[u]);
            if (b.startsSearch && int(starts.size()) < cooldown)
                starts.push_back(b.from);
            if (b.entersRegion && int(entries.size()) < cooldown)
                entries.push_back(b.to);
        }
        const auto has = [](const std::vector<int> &v, int x) { return std::find(v.begin(), v.end(), x) != v.end(); };
        bool zero = false;
        if (a.kind != ActionKind::Drive)
            zero = has(starts, a.from);
        else
            zero = hDrives && has(entries, a.region);
        QCOMPARE(rewards[t], zero ? 0.0 : a.attractivity * r(static_cast<Eigen::Index>(t), a.region));
        zeroedSearches += zero && a.kind == ActionKind::Search;
    }
    double sum = 0, discount = 1;
    for (double x : rewards) {
        sum += discount * x;
        discount *= 0.99;
    }
    QVERIFY(std::abs(sum - bi.value(0)) <= 1e-9 * std::abs(sum));
    qInfo("searches zeroed by h: %d", zeroedSearches);
}

void TestBackwardInduction::shorterHorizonReusesBuffers()
{
    const Home home = test::corridorHome(3, 0);
    const Floor floor(home);
    const TransitionSystem ts(floor, home.params);
    BackwardInduction bi(ts);
    bi.solve(randomRewards(50, floor.regionCount(), 1), {}, {0.99, 4, true});
    const Matrix shorter = randomRewards(20, floor.regionCount(), 2);
    bi.solve(shorter, {}, {0.99, 4, true});
    QCOMPARE(bi.steps(), 20);
    BackwardInduction fresh(ts);
    fresh.solve(shorter, {}, {0.99, 4, true});
    for (int s = 0; s < ts.stateCount(); ++s) {
        QCOMPARE(bi.value(s), fresh.value(s));
        for (int t = 0; t < 20; ++t)
            QCOMPARE(bi.policy(t, s), fresh.policy(t, s));
    }
}

QTEST_GUILESS_MAIN(TestBackwardInduction)
#include "tst_backwardinduction.moc"
