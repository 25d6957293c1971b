// The oracle and the wall around it (SPEC §13): it finds everyone on a tiny home with time to
// spare; every other strategy decides the same whatever residents do out of the robot's sight;
// the censored time to find.

#include "../simulator/simtesthomes.h"

#include "planning/beliefplanner.h"
#include "simulation/oraclestrategy.h"
#include "planning/planner.h"
#include "simulation/simworld.h"
#include "model/validation.h"

#include <QTest>

#include <algorithm>
#include <cmath>

using namespace musb;
using namespace musb::simtest;

namespace {

/// The robot's part g (common) – h (corridor) and, behind x (a corridor the robot may never
/// enter), the residents' part: b1, b2 (their rooms) and the lounge b3. Nothing spare time draws
/// them to lies on the robot's side, so the robot can never see them.
Home isolatedHome()
{
    Home h;
    h.name = "isolated";
    h.classes = {{"common", "Common room", 0.0, false, ""},
                 {"corridor", "Corridor", 0.0, false, ""},
                 {"private", "Private room", 0.5, true, ""},
                 {"lounge", "Lounge", 0.5, false, ""}};
    h.regions = {region("g", "common", rectangle(0, 0, 6, 4)), region("h", "corridor", rectangle(6, 0, 20, 2)),
                 region("x", "corridor", rectangle(20, 0, 30, 2)), region("b1", "private", rectangle(30, 0, 34, 4)),
                 region("b2", "private", rectangle(30, 4, 34, 8)), region("b3", "lounge", rectangle(34, 0, 40, 8))};
    h.regions[2].robotAllowed = false;
    h.doorways = {doorway("g", "h", {6, 0.5}, {6, 1.5}), doorway("h", "x", {20, 0.5}, {20, 1.5}),
                  doorway("x", "b1", {30, 0.5}, {30, 1.5}), doorway("b1", "b2", {31, 4}, {32, 4}),
                  doorway("b1", "b3", {34, 1}, {34, 2}), doorway("b2", "b3", {34, 5}, {34, 6})};
    h.residents = {resident("r1", "b1", {item(13, 16, "b3", true)}), resident("r2", "b2", {item(13, 16, "b3", true)})};
    h.robotStartRegion = "g";
    return h;
}

SimulationResult simulate(const Home &home, const std::string &strategy, Real pMiss, std::vector<int> queried,
                          Seconds minutes)
{
    const Precomputation pre(home, testDate());
    const SimWorld world(pre);
    Planner planner(pre);
    BeliefPlanner belief(pre);
    const SimQuery q = simQuery(pre, std::move(queried), kAt, minutes * 60, home.robotStartRegion);
    const StrategyContext context = strategyContext(world, planner, q, 11, &belief);
    const std::unique_ptr<Strategy> s = makeStrategy(strategy, context);
    if (!s)
        return {};
    SimulationOptions options = SimulationOptions::forHome(home);
    options.residents.pMiss = pMiss;
    options.traceInterval = 30;
    Simulator simulator(world, q, options, 21);
    return simulator.run(*s);
}

} // namespace

class TestOracle : public QObject
{
    Q_OBJECT

private slots:
    void findsEveryoneWithTimeToSpare();
    void strategiesSeeNoTruth_data();
    void strategiesSeeNoTruth();
    void censoredTime();
};

void TestOracle::findsEveryoneWithTimeToSpare()
{
    Home home = ringHome();
    home.residents[0].schedule = {item(13, 16, "c", true)};
    home.residents[1].schedule = {item(13, 16, "d", true)};
    QVERIFY(valid(home));
    // r2 first: her room d lies on the way to r1's c, so query order and geometry agree.
    const SimulationResult r = simulate(home, "oracle", 0, {home.residentIndex("r2"), home.residentIndex("r1")}, 20);
    QCOMPARE(r.found.size(), size_t(2));
    // Two rooms a few metres away and a minute's talk each: done in a quarter of the window.
    QVERIFY2(r.end <= kAt + 5 * 60, qPrintable(QString::number((r.end - kAt) / 60)));
    QCOMPARE(r.found[0].resident, home.residentIndex("r2")); // in query order
    QCOMPARE(r.censoredTimeMinutes(), ((r.found[0].time - kAt) + (r.found[1].time - kAt)) / 2 / 60);
}

void TestOracle::strategiesSeeNoTruth_data()
{
    QTest::addColumn<QString>("strategy");
    for (const char *s : {"musb", "musb-memory", "musb-belief", "wiw", "random"})
        QTest::newRow(s) << s;
}

void TestOracle::strategiesSeeNoTruth()
{
    // The same run twice, the residents behind x keeping their appointments in one and skipping
    // them in the other: where they are differs, what the robot does must not.
    QFETCH(QString, strategy);
    const Home home = isolatedHome();
    QVERIFY(valid(home));
    const std::vector<int> queried{home.residentIndex("r1"), home.residentIndex("r2")};
    const SimulationResult keep = simulate(home, strategy.toStdString(), 0, queried, 20);
    const SimulationResult skip = simulate(home, strategy.toStdString(), 1, queried, 20);
    QVERIFY(!keep.actions.empty());
    QVERIFY(keep.detections.empty() && skip.detections.empty());

    bool residentsDiffer = false;
    QCOMPARE(keep.trace.size(), skip.trace.size());
    for (size_t i = 0; i < keep.trace.size(); ++i) {
        residentsDiffer = residentsDiffer || keep.trace[i].residentRegions != skip.trace[i].residentRegions;
        QCOMPARE(keep.trace[i].robot.x(), skip.trace[i].robot.x());
        QCOMPARE(keep.trace[i].robot.y(), skip.trace[i].robot.y());
    }
    QVERIFY2(residentsDiffer, "the two runs' residents did not move differently: the test shows nothing");
    QCOMPARE(keep.actions.size(), skip.actions.size());
    for (size_t i = 0; i < keep.actions.size(); ++i) {
        QCOMPARE(int(keep.actions[i].kind), int(skip.actions[i].kind));
        QCOMPARE(keep.actions[i].start, skip.actions[i].start);
        QCOMPARE(keep.actions[i].region, skip.actions[i].region);
        QCOMPARE(keep.actions[i].to, skip.actions[i].to);
    }
}

void TestOracle::censoredTime()
{
    SimulationResult r;
    r.query.residents = {0, 1, 2, 3};
    r.query.start = kAt;
    r.query.deadline = kAt + 600;
    r.found = {{0, 0, kAt + 60, {}, {}}, {2, 0, kAt + 180, {}, {}}};
    // (1 + 3 + 10 + 10) / 4 minutes: the two not found count as the deadline.
    QCOMPARE(r.censoredTimeMinutes(), 6.0);
    r.query.residents.clear();
    QVERIFY(std::isnan(r.censoredTimeMinutes()));
}

QTEST_GUILESS_MAIN(TestOracle)
#include "tst_oracle.moc"
