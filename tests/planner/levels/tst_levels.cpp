// Homes on several floors (SPEC §14) as the planners and the simulator see them: lift rides as
// drives with the §14 time, lifts out of service, residents without stairs, sensing per level.

#include "model/floor.h"
#include "model/validation.h"
#include "planning/beliefplanner.h"
#include "planning/planner.h"
#include "planning/plannerregistry.h"
#include "simulation/simulator.h"
#include "simulation/strategy.h"
#include "simulation/simrandom.h"
#include "simulation/simresidents.h"
#include "simulation/simrobot.h"
#include "simulation/simworld.h"

#include "../plannertesthomes.h"

#include <QTest>

#include <algorithm>
#include <cmath>

using namespace musb;
using namespace musb::test;

namespace {

const Date kDate{2024, 5, 6};

bool valid(const Home &home)
{
    for (const Issue &issue : validate(home))
        if (issue.isError()) {
            qWarning("%s: %s", issue.feature.c_str(), issue.message.c_str());
            return false;
        }
    return true;
}

/// A resident in the private room upstairs all day, and free.
Home withUpstairsResident(Home home)
{
    home.residents.push_back(resident("r1", "u1", {item(hm(8, 0), hm(20, 0), "u1")}));
    return home;
}

/// Find r1 from the ground floor's common room, 10:00–10:20.
Query upstairsQuery()
{
    Query query;
    query.find = {"r1"};
    query.start = hm(10, 0);
    query.deadline = hm(10, 20);
    query.from = "g1";
    return query;
}

std::vector<const PlannedAction *> rides(const Plan &plan)
{
    std::vector<const PlannedAction *> out;
    for (const PlannedAction &a : plan.actions)
        if (a.kind == ActionKind::Drive && a.connector >= 0 && a.phase == 0)
            out.push_back(&a);
    return out;
}

} // namespace

class TestLevels : public QObject
{
    Q_OBJECT

private slots:
    void rideTimeIsTheFormulas();
    void planRidesUpToAResident();
    void planAvoidsALiftOutOfService();
    void robotAvoidsALiftOutOfService();
    void residentWithoutStairsTakesTheLift();
    void residentStraightAboveIsNotSeen();
    void everyStrategyRunsAcrossLevels();
    void oneLevelFloorHasNoConnectors();
};

void TestLevels::rideTimeIsTheFormulas()
{
    const Home home = twoLevelHome();
    QVERIFY(valid(home));
    const Floor floor(home);
    QVERIFY(floor.isMultiLevel());
    QCOMPARE(floor.levelCount(), 2);
    const RegionIndex g0 = floor.indexOf("g0"), u0 = floor.indexOf("u0");
    QCOMPARE(floor.level(g0), 0);
    QCOMPARE(floor.level(u0), 1);
    const DrivePath *ride = floor.drive(g0, u0);
    QVERIFY(ride);
    QVERIFY(ride->isRide());
    QCOMPARE(home.connectors[static_cast<size_t>(ride->connector)].id, std::string("lift-a"));
    // mean_wait + door + ride·|i − j| + door = 40 + 8 + 5 + 8
    QCOMPARE(ride->rideSeconds, 61.0);
    const Real legs = ride->floorLength();
    QCOMPARE(legs, 2 * std::hypot(0.5, 0.0)); // rep (1, 1) → door (0.5, 1) on each level
    const Real seconds = legs / home.params.robotSpeed + 61;
    QCOMPARE(ride->steps, static_cast<int>(std::ceil(seconds / home.params.dt - 1e-9)));
    // The robot never takes the stairs: g1 → u1 is lift B's ride, not the 20 s stairs.
    const DrivePath *up = floor.drive(floor.indexOf("g1"), floor.indexOf("u1"));
    QVERIFY(up);
    QCOMPARE(home.connectors[static_cast<size_t>(up->connector)].id, std::string("lift-b"));
    // Residents' distances count the connector as speed × its time: the stairs for one who
    // takes them, lift B for one who does not.
    const Matrix walker = floor.walkingDistances(0.15, true);
    const Matrix noStairs = floor.walkingDistances(0.15, false);
    const RegionIndex g1 = floor.indexOf("g1"), u1 = floor.indexOf("u1");
    QCOMPARE(walker(g1, u1), 2 * 1.0 + 0.15 * 20);  // rep (5, 1) → (6, 1) twice, 20 s of stairs
    QCOMPARE(noStairs(g1, u1), 2 * 2.5 + 0.15 * 61); // rep (5, 1) → (7.5, 1) twice, lift B
    QCOMPARE(floor.regionAt(Point(1, 1), 0), g0);
    QCOMPARE(floor.regionAt(Point(1, 1), 1), u0);
}

void TestLevels::planRidesUpToAResident()
{
    const Home home = withUpstairsResident(twoLevelHome(false));
    QVERIFY(valid(home));
    const Precomputation pre(home, kDate);
    Planner planner(pre);
    const Query query = upstairsQuery();
    const Plan plan = planner.plan(query);
    const auto legs = rides(plan);
    QVERIFY2(!legs.empty(), "the plan never rides to the floor the resident is on");
    const PlannedAction &ride = *legs.front();
    QCOMPARE(home.connectors[static_cast<size_t>(ride.connector)].id, std::string("lift-a"));
    const DrivePath *path = pre.floor().drive(pre.floor().indexOf("g0"), pre.floor().indexOf("u0"));
    QCOMPARE(ride.length, path->steps);
    const bool searchesUpstairs = std::any_of(plan.actions.begin(), plan.actions.end(), [&](const PlannedAction &a) {
        return a.kind == ActionKind::Search && a.region == pre.floor().indexOf("u1");
    });
    QVERIFY(searchesUpstairs);
    QCOMPARE(plan.levelAt(query.start), 0);
    QCOMPARE(plan.levelAt(query.deadline), 1);
    // No step of the ride earns a reward while in the cabin.
    for (const PlannedAction &a : plan.actions)
        if (a.connector >= 0 && a.phase > path->crossSteps - (path->rideLength / (home.params.robotSpeed * plan.dt)) + 1 &&
            a.phase < path->crossSteps)
            QCOMPARE(a.reward, 0.0);
}

void TestLevels::planAvoidsALiftOutOfService()
{
    Home home = withUpstairsResident(twoLevelHome());
    home.connectors[1].outOfService = {{hm(9, 0), hm(12, 0)}}; // lift B, beside the resident's room
    QVERIFY(valid(home));
    const Precomputation pre(home, kDate);
    Planner planner(pre);
    const Query query = upstairsQuery();
    const Plan plan = planner.plan(query);
    const auto legs = rides(plan);
    QVERIFY(!legs.empty());
    for (const PlannedAction *ride : legs)
        QCOMPARE(home.connectors[static_cast<size_t>(ride->connector)].id, std::string("lift-a"));

    // Both lifts out of service: the plan stays on the ground floor.
    home.connectors[0].outOfService = {{hm(9, 0), hm(12, 0)}};
    const Precomputation closed(home, kDate);
    Planner closedPlanner(closed);
    const Plan downstairs = closedPlanner.plan(query);
    QVERIFY(rides(downstairs).empty());
    for (const PlannedAction &a : downstairs.actions)
        QCOMPARE(closed.floor().level(a.region), 0);
}

void TestLevels::robotAvoidsALiftOutOfService()
{
    Home home = twoLevelHome();
    home.connectors[1].outOfService = {{hm(9, 0), hm(12, 0)}};
    QVERIFY(valid(home));
    const Precomputation pre(home, kDate);
    const SimWorld world(pre);
    const Floor &floor = pre.floor();
    const RegionIndex g1 = floor.indexOf("g1"), u1 = floor.indexOf("u1");
    QVERIFY(!world.navigator().hop(g1, u1, hm(10, 0)));
    QVERIFY(world.navigator().hop(g1, u1, hm(13, 0)));
    const std::vector<RegionIndex> route = world.navigator().route(g1, u1, hm(10, 0));
    QCOMPARE(route, (std::vector<RegionIndex>{g1, floor.indexOf("g0"), floor.indexOf("u0"), u1}));

    struct Once final : SimRobot::Commander
    {
        RegionIndex target;
        bool sent = false;
        bool next(SimRobot &robot, Seconds now) override
        {
            if (sent)
                return false;
            sent = true;
            return robot.start(RobotCommand::goTo(target), now);
        }
    } commander;
    commander.target = u1;
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
        SimRobot robot(world, g1, seed, false);
        commander.sent = false;
        for (Seconds t = hm(10, 0); t < hm(10, 30); t += 1)
            robot.advance(t, 1, commander);
        QCOMPARE(robot.region(), u1);
        for (const SimAction &a : robot.actions())
            QVERIFY2(!(a.kind == SimAction::Kind::Drive && a.region == g1 && a.to == u1),
                     "the robot rode lift B while it was out of service");
    }
}

void TestLevels::residentWithoutStairsTakesTheLift()
{
    Home home = twoLevelHome(false);
    home.residents.push_back(resident("walker", "u1"));
    home.regions[static_cast<size_t>(home.regionIndex("u0"))].classId = "private"; // a room of her own
    home.residents.push_back(resident("lift-only", "u0"));
    home.residents.back().stairs = false;
    QVERIFY(valid(home));
    const Precomputation pre(home, kDate);
    const SimWorld world(pre);
    const Floor &floor = pre.floor();
    const RegionIndex u1 = floor.indexOf("u1"), g1 = floor.indexOf("g1"), u0 = floor.indexOf("u0");
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
        SimRandom random(seed);
        const Route walker = world.walk(0, u1, Point(4, 1), g1, Point(4, 1), hm(10, 0), random);
        const Route liftOnly = world.walk(1, u1, Point(4, 1), g1, Point(4, 1), hm(10, 0), random);
        const auto passes = [](const Route &r, RegionIndex region) {
            return std::find(r.segmentRegion.begin(), r.segmentRegion.end(), region) != r.segmentRegion.end();
        };
        QVERIFY(!passes(walker, u0)); // the stairs are in her room
        QVERIFY(passes(liftOnly, u0)); // through the hall to the lift
        QVERIFY(std::count(liftOnly.segmentTransit.begin(), liftOnly.segmentTransit.end(), 1) == 1);
        // The ride takes the lift's fixed time at her pace, plus a wait drawn for this ride.
        Real timed = 0;
        for (size_t i = 0; i < liftOnly.segmentTransit.size(); ++i)
            if (liftOnly.segmentTransit[i])
                timed += liftOnly.segmentLength[i];
        QCOMPARE(timed, 0.15 * 21);
    }
}

void TestLevels::residentStraightAboveIsNotSeen()
{
    Home home = twoLevelHome(false);
    home.residents.push_back(resident("above", "u1", {item(hm(8, 0), hm(20, 0), "u0")}));
    QVERIFY(valid(home));
    const Precomputation pre(home, kDate);
    const SimWorld world(pre);
    const Point below = pre.floor().rep(pre.floor().indexOf("g0"));
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
        ResidentBehaviour behaviour;
        behaviour.pMiss = 0;
        SimResidents residents(world, behaviour, seed);
        residents.warmUp(hm(10, 0), 600, 1);
        QCOMPARE(residents.agent(0).region(), pre.floor().indexOf("u0"));
        QVERIFY(residents.sense(below, hm(10, 0), 0).empty()); // on the ground floor, right below
        QCOMPARE(residents.sense(below, hm(10, 0), 1).size(), size_t(1)); // in the hall with her
        QVERIFY(residents.sense(below, hm(10, 0), -1).empty()); // riding: nobody
    }
}

void TestLevels::everyStrategyRunsAcrossLevels()
{
    // Every strategy on a building: the same seed gives the same run; the planners and the
    // oracle find the resident upstairs, riding a lift to her.
    const Home home = withUpstairsResident(twoLevelHome());
    QVERIFY(valid(home));
    const Precomputation pre(home, kDate);
    const SimWorld world(pre);
    Planner planner(pre);
    BeliefPlanner belief(pre);
    SimQuery q;
    q.residents = {0};
    q.start = hm(10, 30);
    q.deadline = hm(11, 0);
    q.from = pre.floor().indexOf("g1");
    StrategyContext context{&world, &planner, &belief, q.residents, q.start, q.deadline, 0};
    SimulationOptions options = SimulationOptions::forHome(home);
    options.residents.pMiss = 0;
    for (const PlannerInfo &info : planners::all()) {
        for (std::uint64_t seed = 1; seed <= 3; ++seed) {
            context.seed = seed;
            SimulationResult runs[2];
            for (SimulationResult &run : runs) {
                const std::unique_ptr<Strategy> strategy = makeStrategy(info.id, context);
                QVERIFY(strategy);
                run = Simulator(world, q, options, seed).run(*strategy);
            }
            QCOMPARE(runs[0].found.size(), runs[1].found.size());
            QCOMPARE(runs[0].actions.size(), runs[1].actions.size());
            for (size_t i = 0; i < runs[0].found.size(); ++i)
                QCOMPARE(runs[0].found[i].time, runs[1].found[i].time);
            const bool rode = std::any_of(runs[0].actions.begin(), runs[0].actions.end(), [&](const SimAction &a) {
                return a.kind == SimAction::Kind::Drive && a.to >= 0 && pre.floor().level(a.region) == 0 &&
                       pre.floor().level(a.to) == 1;
            });
            if (info.id == PlannerId::Musb || info.id == PlannerId::MusbBelief || info.id == PlannerId::Oracle) {
                QVERIFY2(runs[0].found.size() == 1, info.name.data());
                QVERIFY2(rode, info.name.data());
            }
        }
    }
}

void TestLevels::oneLevelFloorHasNoConnectors()
{
    const Home home = rowHome({"common", "corridor", "common"});
    const Floor floor(home);
    QVERIFY(!floor.isMultiLevel());
    QCOMPARE(floor.levelCount(), 1);
    for (RegionIndex r = 0; r < floor.regionCount(); ++r) {
        QCOMPARE(floor.level(r), 0);
        QVERIFY(floor.connectorEdges(r).empty());
        for (const DrivePath &d : floor.drives(r))
            QVERIFY(!d.isRide());
    }
    QVERIFY(floor.walkingDistances(0.3, false) == floor.distances());
}

QTEST_APPLESS_MAIN(TestLevels)
#include "tst_levels.moc"
