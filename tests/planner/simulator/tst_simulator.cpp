// The simulator (SPEC §7, paper §3): residents keep their appointments, walls block detection, the
// robot drives only through doorways and never into a barred room, and a seed fixes the whole run.

#include "simtesthomes.h"

#include "planning/beliefplanner.h"
#include "model/floor.h"
#include "model/geometry.h"
#include "planning/planner.h"
#include "simulation/residentagent.h"
#include "planning/roomsweep.h"
#include "simulation/simrandom.h"
#include "simulation/simworld.h"
#include "model/validation.h"

#include <boost/geometry/algorithms/within.hpp>

#include <QTest>

#include <memory>

using namespace musb;
using namespace musb::simtest;

namespace {

/// Everything one simulated run needs, built from a home that must be valid.
struct Fixture
{
    explicit Fixture(const Home &home)
        : pre(home, testDate())
        , world(pre)
        , planner(pre)
        , belief(pre)
    {}
    SimQuery query(std::vector<std::string> find, Seconds minutes) const
    {
        std::vector<int> residents;
        for (const std::string &id : find)
            residents.push_back(pre.home().residentIndex(id));
        return simQuery(pre, std::move(residents), kAt, minutes * 60, pre.home().robotStartRegion);
    }
    SimulationResult run(const std::string &strategy, const SimQuery &q, std::uint64_t seed,
                         SimulationOptions options)
    {
        const StrategyContext context = strategyContext(world, planner, q, mixSeed(seed, 2), &belief);
        std::unique_ptr<Strategy> s = strategy == "rest" ? std::make_unique<RestingStrategy>()
                                                         : makeStrategy(strategy, context);
        Simulator simulator(world, q, options, seed);
        return simulator.run(*s);
    }

    Precomputation pre;
    SimWorld world;
    Planner planner;
    BeliefPlanner belief;
};

bool samePoint(const Point &a, const Point &b)
{
    return a.x() == b.x() && a.y() == b.y();
}

} // namespace

class TestSimulator : public QObject
{
    Q_OBJECT

private slots:
    void residentKeepsAppointments_data();
    void residentKeepsAppointments();
    void residentsWalkThroughDoorways();
    void wallsBlockDetection_data();
    void wallsBlockDetection();
    void robotPathCrossesOnlyDoorways_data();
    void robotPathCrossesOnlyDoorways();
    void sameSeedSameRun_data();
    void sameSeedSameRun();
    void robotNeverEntersBarredRegion_data();
    void robotNeverEntersBarredRegion();
    void metrics();
    void sweepFindsWhoeverStandsInTheRoom();
    void enterStopsAtTheDoor();
};

void TestSimulator::residentKeepsAppointments_data()
{
    QTest::addColumn<double>("pMiss");
    QTest::addColumn<int>("seed");
    QTest::newRow("kept, seed 1") << 0.0 << 1;
    QTest::newRow("kept, seed 2") << 0.0 << 2;
    QTest::newRow("kept, seed 3") << 0.0 << 3;
    QTest::newRow("skipped") << 1.0 << 4;
}

void TestSimulator::residentKeepsAppointments()
{
    QFETCH(double, pMiss);
    QFETCH(int, seed);
    Home home = ringHome();
    // Away from the own room c, one at the window's start, with short gaps between them.
    home.residents[0].schedule = {item(13.5, 13.75, "b", false), item(14.0, 14.25, "d", true),
                                  item(14.5, 14.75, "a", false)};
    QVERIFY(valid(home));
    Fixture f(home);
    ResidentBehaviour behaviour;
    behaviour.pMiss = pMiss;
    behaviour.spareDwellMean = 120; // restless, so that it is elsewhere when an item is due
    ResidentAgent agent(f.world, 0, behaviour, static_cast<std::uint64_t>(seed));
    const Floor &floor = f.pre.floor();
    const auto &items = home.residents[0].schedule;
    agent.start(12 * 3600);
    int checked = 0;
    for (Seconds t = 12 * 3600; t < 15 * 3600; t += 1) {
        agent.update(t, 1);
        const Seconds now = t + 1;
        for (size_t i = 0; i < items.size(); ++i) {
            if (now < items[i].start || now >= items[i].end)
                continue;
            QCOMPARE(agent.skips(i), pMiss > 0.5);
            QCOMPARE(agent.available(now), items[i].available || agent.skips(i));
            if (!agent.skips(i)) {
                QCOMPARE(floor.regionId(agent.region()), items[i].region);
                ++checked;
            }
        }
    }
    QCOMPARE(checked, pMiss > 0.5 ? 0 : 3 * 15 * 60); // every second of the three items
}

void TestSimulator::residentsWalkThroughDoorways()
{
    Home home = ringHome();
    QVERIFY(valid(home));
    Fixture f(home);
    ResidentBehaviour behaviour;
    behaviour.spareDwellMean = 30;
    behaviour.uniformSpareTime = true;
    const Floor &floor = f.pre.floor();
    for (int r = 0; r < 2; ++r) {
        ResidentAgent agent(f.world, r, behaviour, 11 + static_cast<std::uint64_t>(r));
        agent.start(kAt);
        Point last = agent.position();
        int moves = 0;
        for (Seconds t = kAt; t < kAt + 3600; t += 1) {
            agent.update(t, 1);
            QVERIFY2(floor.insideFloor(last, agent.position()), "a resident walked through a wall");
            moves += samePoint(last, agent.position()) ? 0 : 1;
            last = agent.position();
        }
        QVERIFY(moves > 600); // it did walk around
    }
}

void TestSimulator::wallsBlockDetection_data()
{
    QTest::addColumn<bool>("door");
    QTest::newRow("wall between") << false;
    QTest::newRow("doorway between") << true;
}

void TestSimulator::wallsBlockDetection()
{
    QFETCH(bool, door);
    const Home home = wallHome(door);
    QVERIFY(valid(home));
    Fixture f(home);
    SimulationOptions options = SimulationOptions::forHome(home);
    options.residents.pMiss = 0;
    const SimulationResult result = f.run("rest", f.query({"r1"}, 5), 1, options);
    // r1 stands somewhere in c, at most 1.61 m from the robot at rep(a): only a wall can hide her.
    QCOMPARE(result.detections.empty(), !door);
    QCOMPARE(result.found.size(), door ? size_t(1) : size_t(0));
    if (door) {
        QCOMPARE(result.found.front().time, kAt);
        QCOMPARE(result.successRate(), 1.0);
        QCOMPARE(result.meanSearchTimeMinutes(), 0.0);
    }
}

void TestSimulator::robotPathCrossesOnlyDoorways_data()
{
    QTest::addColumn<QString>("strategy");
    QTest::addColumn<int>("seed");
    for (const char *s : {"musb", "musb-memory", "musb-belief", "wiw", "random"})
        for (int seed : {1, 2})
            QTest::addRow("%s, seed %d", s, seed) << QString::fromLatin1(s) << seed;
}

void TestSimulator::robotPathCrossesOnlyDoorways()
{
    QFETCH(QString, strategy);
    QFETCH(int, seed);
    Home home = ringHome();
    // r2 waits in d, unavailable until 13:40 and available after: every strategy has to drive.
    home.residents[1].schedule = {item(13, 13 + 40 / 60.0, "d", false), item(13 + 40 / 60.0, 15, "d", true)};
    QVERIFY(valid(home));
    Fixture f(home);
    SimulationOptions options = SimulationOptions::forHome(home);
    options.recordPath = true;
    const SimulationResult result = f.run(strategy.toStdString(), f.query({"r1", "r2"}, 20), static_cast<std::uint64_t>(seed), options);
    const Floor &floor = f.pre.floor();
    QVERIFY(result.robotPath.size() > 100);
    QVERIFY(!result.visits.empty());
    for (size_t i = 1; i < result.robotPath.size(); ++i)
        QVERIFY2(floor.insideFloor(result.robotPath[i - 1], result.robotPath[i]), "the robot crossed a wall");
    RegionIndex at = f.pre.floor().indexOf("a");
    for (const SimVisit &v : result.visits) {
        QVERIFY2(floor.drive(at, v.region), "entered a region that is no robot neighbour");
        at = v.region;
    }
}

void TestSimulator::sameSeedSameRun_data()
{
    QTest::addColumn<QString>("strategy");
    QTest::newRow("musb") << "musb";
    QTest::newRow("wiw") << "wiw";
    QTest::newRow("random") << "random";
}

void TestSimulator::sameSeedSameRun()
{
    QFETCH(QString, strategy);
    Home home = ringHome();
    QVERIFY(valid(home));
    Fixture f(home);
    SimulationOptions options = SimulationOptions::forHome(home);
    options.traceInterval = 1;
    options.residents.spareDwellMean = 120;
    const SimQuery q = f.query({"r1", "r2"}, 15);
    const SimulationResult a = f.run(strategy.toStdString(), q, 7, options);
    const SimulationResult b = f.run(strategy.toStdString(), q, 7, options);
    const SimulationResult c = f.run(strategy.toStdString(), q, 8, options);
    QCOMPARE(a.trace.size(), b.trace.size());
    QVERIFY(a.trace.size() > 10);
    bool differs = false;
    for (size_t i = 0; i < a.trace.size(); ++i) {
        QVERIFY(samePoint(a.trace[i].robot, b.trace[i].robot));
        for (size_t r = 0; r < a.trace[i].residents.size(); ++r)
            QVERIFY(samePoint(a.trace[i].residents[r], b.trace[i].residents[r]));
        if (i < c.trace.size())
            differs = differs || !samePoint(a.trace[i].residents[0], c.trace[i].residents[0]);
    }
    QVERIFY2(differs, "another seed gave the same residents' day");
    QCOMPARE(a.actions.size(), b.actions.size());
    for (size_t i = 0; i < a.actions.size(); ++i) {
        QCOMPARE(a.actions[i].start, b.actions[i].start);
        QCOMPARE(a.actions[i].region, b.actions[i].region);
    }
    QCOMPARE(a.detections.size(), b.detections.size());
    QCOMPARE(a.found.size(), b.found.size());
}

void TestSimulator::robotNeverEntersBarredRegion_data()
{
    QTest::addColumn<QString>("strategy");
    QTest::addColumn<bool>("quiet");
    for (const char *s : {"musb", "musb-memory", "wiw", "random"}) {
        QTest::addRow("%s, robot_allowed false", s) << QString::fromLatin1(s) << false;
        QTest::addRow("%s, robot_quiet", s) << QString::fromLatin1(s) << true;
    }
}

void TestSimulator::robotNeverEntersBarredRegion()
{
    QFETCH(QString, strategy);
    QFETCH(bool, quiet);
    Home home = ringHome();
    Region &c = home.regions[2];
    QCOMPARE(c.id, std::string("c"));
    if (quiet)
        c.robotQuiet = {{13 * 3600, 15 * 3600}};
    else
        c.robotAllowed = false;
    QVERIFY(valid(home));
    Fixture f(home);
    const RegionIndex barred = f.pre.floor().indexOf("c");
    SimulationOptions options = SimulationOptions::forHome(home);
    options.recordPath = true;
    options.traceInterval = 1;
    size_t visits = 0;
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
        // r1 lives in c, where the robot may not go: the search for her goes on to the deadline.
        const SimulationResult result = f.run(strategy.toStdString(), f.query({"r1", "r2"}, 20), seed, options);
        visits += result.visits.size();
        for (const SimVisit &v : result.visits)
            QVERIFY(v.region != barred);
        for (const TraceFrame &frame : result.trace)
            QVERIFY(frame.robotRegion != barred);
        for (const Point &p : result.robotPath)
            QVERIFY2(!boost::geometry::within(p, f.pre.floor().polygon(barred)), "the robot stood in a barred region");
    }
    QVERIFY(visits > 0); // it did drive around
}

void TestSimulator::metrics()
{
    // Hand-built result: 2 of 4 found, after 3 and 6 minutes; 5 entries.
    SimulationResult r;
    r.query.residents = {0, 1, 2, 3};
    r.query.start = kAt;
    SimFound first, second;
    first.resident = 0;
    first.time = kAt + 180;
    second.resident = 2;
    second.time = kAt + 360;
    r.found = {first, second};
    r.visits.resize(5);
    QCOMPARE(r.successRate(), 0.5);
    QCOMPARE(r.meanSearchTimeMinutes(), 4.5);
    QCOMPARE(r.visitedRegions(), 5);
    r.found.clear();
    QVERIFY(std::isnan(r.meanSearchTimeMinutes()));
}

namespace {

/// Drives into region `room` (to its representative point, or with enter only through its door),
/// then searches it once from where it arrived: by a sweep, or by the paper's random walk.
class SearchOnceStrategy final : public Strategy
{
public:
    SearchOnceStrategy(RegionIndex room, bool sweep, bool enter = false)
        : m_room(room)
        , m_sweep(sweep)
        , m_enter(enter)
    {}
    std::string name() const override { return "search once"; }
    RobotCommand next(const RobotView &view) override
    {
        if (view.region != m_room)
            return m_enter ? RobotCommand::enter(m_room) : RobotCommand::goTo(m_room);
        if (arrived)
            return RobotCommand::rest(3600);
        arrived = view;
        return m_sweep ? RobotCommand::sweep() : RobotCommand::search();
    }
    bool found(const RobotView &, int) override { return false; }

    std::optional<RobotView> arrived; ///< where and when the search began

private:
    RegionIndex m_room;
    bool m_sweep;
    bool m_enter;
};

/// A 10 × 8 m hall h behind a small hall a, where the robot starts; r1's own room p beside a, and
/// her afternoon the one item given.
Home hallHome(const ScheduleItem &afternoon)
{
    Home home;
    home.name = "hall";
    home.classes = standardClasses();
    home.regions = {region("a", "common", rectangle(0, 0, 3, 3)), region("h", "common", rectangle(3, 0, 13, 8)),
                    region("p", "private", rectangle(0, 3, 3, 6))};
    home.doorways = {doorway("a", "h", {3, 1}, {3, 2}), doorway("a", "p", {1, 3}, {2, 3})};
    home.residents = {resident("r1", "p", {afternoon})};
    home.robotStartRegion = "a";
    return home;
}

} // namespace

void TestSimulator::enterStopsAtTheDoor()
{
    // From a, the robot drives through the door at (3, 1.5) into the hall and stops there, not at
    // rep(h); the sweep from there is as long as its route from that point.
    const Home home = hallHome(item(10, 16, "p", false)); // r1 in p all afternoon
    QVERIFY(valid(home));
    Fixture f(home);
    const Floor &floor = f.pre.floor();
    const RegionIndex hall = floor.indexOf("h");
    const DrivePath *drive = floor.drive(floor.indexOf("a"), hall);
    QVERIFY(drive);
    QVERIFY(musb::distance(drive->door(), Point(3, 1.5)) < 1e-9);
    SimulationOptions options = SimulationOptions::forHome(home);
    options.residents.pMiss = 0;
    SearchOnceStrategy strategy(hall, true, true);
    Simulator simulator(f.world, f.query({"r1"}, 10), options, 1);
    const SimulationResult result = simulator.run(strategy);
    QVERIFY(strategy.arrived);
    const RobotView &at = *strategy.arrived;
    const Real step = home.params.robotSpeed * home.params.dt;
    QCOMPARE(at.region, hall);
    QVERIFY2(musb::distance(at.position, drive->door()) <= step + 1e-9, qPrintable(QString::number(musb::distance(at.position, drive->door()))));
    QVERIFY(musb::distance(at.position, floor.rep(hall)) > 3);
    QVERIFY(at.time - kAt <= drive->cross / home.params.robotSpeed + home.params.dt + 1e-9);
    const auto search = std::find_if(result.actions.begin(), result.actions.end(),
                                     [](const SimAction &a) { return a.kind == SimAction::Kind::Search; });
    QVERIFY(search != result.actions.end());
    QCOMPARE(search->region, hall);
    QVERIFY(search->completed);
    const Seconds sweepSeconds = RoomSweep::length(RoomSweep(floor, home.params.sensingRange).route(hall, at.position))
        / home.params.robotSpeed;
    QVERIFY2(std::abs(search->end - search->start - sweepSeconds) < 1e-6,
             qPrintable(QStringLiteral("%1 s, the sweep %2 s").arg(search->end - search->start).arg(sweepSeconds)));
}

void TestSimulator::sweepFindsWhoeverStandsInTheRoom()
{
    // r1 stands somewhere in the hall all afternoon and keeps the appointment (p_miss 0), a new
    // random point every seed. The sweep (RoomSweep, the search
    // of musb-belief and of a nav2 robot) finds her in every one of 30 seeds, inside the time its
    // drive takes at the robot's speed, which is shorter than the 80 s random walk of SPEC §7.
    const Home home = hallHome(item(10, 16, "h", true));
    QVERIFY(valid(home));
    Fixture f(home);
    const Floor &floor = f.pre.floor();
    const RegionIndex hall = floor.indexOf("h");
    const Seconds sweepSeconds = RoomSweep::length(RoomSweep(floor, home.params.sensingRange).route(hall, floor.rep(hall)))
        / home.params.robotSpeed;
    QVERIFY2(sweepSeconds < 80, qPrintable(QString::number(sweepSeconds)));
    SimulationOptions options = SimulationOptions::forHome(home);
    options.residents.pMiss = 0;
    options.recordPath = true;
    int walkMisses = 0;
    int swept = 0;
    for (std::uint64_t seed = 1; seed <= 30; ++seed) {
        for (const bool sweep : {true, false}) {
            SearchOnceStrategy strategy(hall, sweep);
            Simulator simulator(f.world, f.query({"r1"}, 10), options, seed);
            const SimulationResult result = simulator.run(strategy);
            const auto search = std::find_if(result.actions.begin(), result.actions.end(),
                                             [](const SimAction &a) { return a.kind == SimAction::Kind::Search; });
            if (search == result.actions.end()) { // met on the way in: the run ended before any search
                QVERIFY(!result.found.empty());
                continue;
            }
            QCOMPARE(search->region, hall);
            const bool found = !result.found.empty() && result.found[0].time <= search->end + 1e-9;
            if (!sweep) {
                walkMisses += found ? 0 : 1;
                continue;
            }
            QVERIFY2(found, qPrintable(QStringLiteral("seed %1: the sweep missed r1").arg(seed)));
            ++swept;
            if (search->completed)
                QVERIFY(std::abs(search->end - search->start - sweepSeconds) < 1e-6);
            for (const Point &p : result.robotPath)
                QVERIFY(floor.regionAt(p) >= 0);
        }
    }
    QVERIFY2(swept >= 15, qPrintable(QStringLiteral("only %1 runs came to a sweep").arg(swept)));
    qInfo("%d sweeps found r1; the random walk of 80 s missed her in %d of 30 seeds", swept, walkMisses);
}

QTEST_GUILESS_MAIN(TestSimulator)
#include "tst_simulator.moc"
