// The live robot of `musb robot-sim` is the simulator's robot and residents: given the same orders
// and seed, LiveSimulation and Simulator::run give the same trace, tick by tick; following a plan,
// the robot keeps to the plan's clock.

#include "robotlink/livesimulation.h"
#include "robotlink/receivedplan.h"

#include "document/homefile.h"
#include "document/planjson.h"
#include "model/floor.h"
#include "model/geometry.h"
#include "planning/planner.h"
#include "simulation/simworld.h"

#include <QTest>

#include <memory>

using namespace musb;
using namespace musb::robot;

namespace {

constexpr Seconds kAt = 13.5 * 3600;

/// Gives the simulator's robot a fixed list of commands, then rests.
class ScriptedStrategy final : public Strategy
{
public:
    explicit ScriptedStrategy(std::vector<RobotCommand> commands)
        : m_commands(std::move(commands))
    {}
    std::string name() const override { return "scripted"; }
    RobotCommand next(const RobotView &) override
    {
        return m_next < m_commands.size() ? m_commands[m_next++] : RobotCommand::rest(24 * 3600);
    }

private:
    std::vector<RobotCommand> m_commands;
    size_t m_next = 0;
};

} // namespace

class TestLiveSimulation : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void sameOrdersSameTrace_data();
    void sameOrdersSameTrace();
    void keepsToThePlansClock();
    void searchesFromTheDoor();

private:
    RegionIndex region(const char *id) const { return m_pre->floor().indexOf(id); }
    std::vector<int> residents(const std::vector<std::string> &ids) const
    {
        std::vector<int> r;
        for (const std::string &id : ids)
            r.push_back(m_pre->home().residentIndex(id));
        return r;
    }

    std::unique_ptr<Precomputation> m_pre;
    std::unique_ptr<SimWorld> m_world;
};

void TestLiveSimulation::initTestCase()
{
    doc::LoadResult home = doc::loadHomeFile(QStringLiteral(MUSB_FLOORPLANS "/default-home.json"));
    QVERIFY(home.ok());
    m_pre = std::make_unique<Precomputation>(home.document->home, *Date::parse("2024-03-12")); // a Tuesday
    m_world = std::make_unique<SimWorld>(*m_pre);
}

void TestLiveSimulation::sameOrdersSameTrace_data()
{
    QTest::addColumn<quint64>("seed");
    QTest::addColumn<int>("script");
    for (quint64 seed : {1, 7, 42})
        for (int script : {0, 1}) {
            const QByteArray name = QByteArrayLiteral("seed ") + QByteArray::number(seed) + " script "
                                    + QByteArray::number(script);
            QTest::newRow(name.constData()) << seed << script;
        }
}

void TestLiveSimulation::sameOrdersSameTrace()
{
    QFETCH(quint64, seed);
    QFETCH(int, script);
    const Floor &floor = m_pre->floor();
    const RegionIndex games = region("games");
    QVERIFY(games >= 0);
    // Searches, single drives, routes across the floor, rests: every kind of order.
    std::vector<RobotCommand> commands;
    if (script == 0) {
        commands = {RobotCommand::search(), RobotCommand::drive(floor.drives(games).front().to),
                    RobotCommand::search(), RobotCommand::goTo(floor.regionCount() - 1), RobotCommand::rest(45),
                    RobotCommand::search(), RobotCommand::goTo(games), RobotCommand::search()};
    } else {
        for (RegionIndex r = 0; r < floor.regionCount(); r += 3) {
            commands.push_back(RobotCommand::goTo(r));
            commands.push_back(RobotCommand::search());
        }
    }
    const std::vector<int> queried = residents({"r03", "r07", "r12", "r20"});

    SimQuery q;
    q.residents = queried;
    q.start = kAt;
    q.deadline = kAt + 40 * 60;
    q.from = games;
    SimulationOptions options = SimulationOptions::forHome(m_pre->home());
    options.traceInterval = options.tick;
    Simulator simulator(*m_world, q, options, seed);
    ScriptedStrategy strategy(commands);
    const SimulationResult sim = simulator.run(strategy);

    LiveSimulation live(*m_world, options, seed);
    live.reset(q.start, q.from);
    live.followCommands(commands, queried);
    std::vector<LiveSimulation::Sighting> sightings;
    for (size_t k = 0; k < sim.trace.size(); ++k) {
        if (k > 0)
            live.advance(options.tick);
        else
            live.advance(0); // the look around at t0
        for (const LiveSimulation::Sighting &s : live.takeSightings())
            sightings.push_back(s);
        const TraceFrame &frame = sim.trace[k];
        QCOMPARE(live.time(), frame.time);
        QVERIFY2(live.position().x() == frame.robot.x() && live.position().y() == frame.robot.y(),
                 qPrintable(QStringLiteral("the robots part at %1 s").arg(frame.time - q.start)));
        QCOMPARE(live.region(), frame.robotRegion);
        for (int r = 0; r < live.residents().count(); ++r) {
            const Point &p = live.residents().agent(r).position();
            QVERIFY2(p.x() == frame.residents[size_t(r)].x() && p.y() == frame.residents[size_t(r)].y(),
                     qPrintable(QStringLiteral("resident %1 parts at %2 s").arg(r).arg(frame.time - q.start)));
        }
    }
    QVERIFY(sim.trace.size() > 100);

    // The same sightings (each new one a detection), the same residents found, the same entries.
    std::vector<LiveSimulation::Sighting> fresh, found;
    for (const LiveSimulation::Sighting &s : sightings)
        (s.found ? found : fresh).push_back(s);
    QVERIFY(!sim.detections.empty());
    QCOMPARE(found.size(), sim.found.size());
    for (size_t i = 0; i < found.size(); ++i) {
        QCOMPARE(found[i].resident, sim.found[i].resident);
        QCOMPARE(found[i].time, sim.found[i].time);
    }
    size_t d = 0;
    for (const SimDetection &detection : sim.detections) {
        // A detection found at its first sighting is reported once, as found.
        const bool atFind = std::any_of(sim.found.begin(), sim.found.end(), [&](const SimFound &f) {
            return f.resident == detection.resident && f.time == detection.first;
        });
        if (atFind)
            continue;
        QVERIFY(d < fresh.size());
        QCOMPARE(fresh[d].resident, detection.resident);
        QCOMPARE(fresh[d].region, detection.region);
        QCOMPARE(fresh[d].time, detection.first);
        ++d;
    }
    QCOMPARE(live.visits().size(), sim.visits.size());
    for (size_t i = 0; i < sim.visits.size(); ++i) {
        QCOMPARE(live.visits()[i].region, sim.visits[i].region);
        QCOMPARE(live.visits()[i].time, sim.visits[i].time);
    }
}

void TestLiveSimulation::keepsToThePlansClock()
{
    Planner planner(*m_pre);
    Query query;
    query.find = {"r03", "r07"};
    query.start = kAt;
    query.deadline = kAt + 30 * 60;
    query.from = "games";
    query.date = m_pre->date();
    const Plan plan = planner.plan(query);
    QString error;
    const std::optional<ReceivedPlan> received = ReceivedPlan::read(
        QStringLiteral("p1"), doc::planToJson(plan, m_pre->floor(), 0), m_pre->home(), m_pre->floor(), &error);
    QVERIFY2(received, qPrintable(error));

    SimulationOptions options = SimulationOptions::forHome(m_pre->home());
    LiveSimulation live(*m_world, options, 3);
    live.reset(received->start, received->from);
    live.follow(*received);
    QVERIFY(live.busy());
    int step = 0;
    while (live.time() < received->deadline - 1e-9) {
        live.advance(options.tick);
        QVERIFY2(live.planStep() >= step, "the plan's step never goes back");
        step = live.planStep();
        // Never ahead of the plan's clock: an order done early is waited out.
        QVERIFY2(step <= received->stepAt(live.time()), qPrintable(QString::number(live.time())));
    }
    QVERIFY(step > 0);
}

void TestLiveSimulation::searchesFromTheDoor()
{
    // A plan's drive into a room it searches next ends at the door, where the robot waits out
    // the drive's steps; its search is the sweep from there.
    const Floor &floor = m_pre->floor();
    Planner planner(*m_pre);
    Query query;
    query.find = {"r03", "r07", "r12"};
    query.start = kAt;
    query.deadline = kAt + 30 * 60;
    query.from = "games";
    query.date = m_pre->date();
    QString error;
    const std::optional<ReceivedPlan> received = ReceivedPlan::read(
        QStringLiteral("p1"), doc::planToJson(planner.plan(query), floor, 0), m_pre->home(), floor, &error);
    QVERIFY2(received, qPrintable(error));
    // The searches entered by a drive: first step, region and the door.
    struct Entered { int step; RegionIndex region; Point door; };
    std::vector<Entered> entered;
    RegionIndex at = received->from;
    for (size_t i = 0; i + 1 < received->sequences.size(); ++i) {
        const ReceivedPlan::Sequence &s = received->sequences[i];
        const ReceivedPlan::Sequence &next = received->sequences[i + 1];
        if (s.kind != ActionKind::Drive)
            continue;
        const DrivePath *drive = floor.drive(at, s.to);
        at = s.to;
        if (drive && next.kind == ActionKind::Search && next.region == s.to)
            entered.push_back({next.firstStep, s.to, drive->door()});
    }
    QVERIFY(entered.size() >= 2);

    SimulationOptions options = SimulationOptions::forHome(m_pre->home());
    options.residents.pMiss = 0;
    LiveSimulation live(*m_world, options, 5);
    live.reset(received->start, received->from);
    live.follow(*received);
    size_t checked = 0;
    bool found = false;
    while (live.time() < received->deadline - 1e-9 && checked < entered.size()) {
        const Entered &e = entered[checked];
        const Seconds searchStart = received->start + e.step * received->dt;
        if (std::abs(live.time() - searchStart) < options.tick / 2) {
            QCOMPARE(floor.regionId(live.region()), floor.regionId(e.region));
            QVERIFY2(distance(live.position(), e.door) <= m_pre->home().params.robotSpeed * options.tick + 1e-6,
                     qPrintable(QStringLiteral("at %1: %2 m from the door of %3").arg(live.time() - kAt)
                                    .arg(distance(live.position(), e.door)).arg(floor.regionId(e.region).c_str())));
            ++checked;
        }
        live.advance(options.tick);
        for (const LiveSimulation::Sighting &s : live.takeSightings())
            found = found || s.found;
        if (found)
            break; // the robot stops to talk: the plan's clock is the app's to replan
    }
    QVERIFY2(checked >= 1, qPrintable(QStringLiteral("%1 of %2 searches checked").arg(checked).arg(entered.size())));
}

QTEST_GUILESS_MAIN(TestLiveSimulation)
#include "tst_livesimulation.moc"
