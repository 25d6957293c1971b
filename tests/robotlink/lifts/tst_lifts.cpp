// The robot across levels (SPEC §14 "The robot across levels"): a search on the shipped three-floor
// home against robot-sim's lifts, in process over real loopback sockets. The plan goes a leg per
// level; between legs the app rides the lift (LiftRide), and each way a ride fails ends its leg
// within its limit, with the lift and the reason named and a new plan without that lift.

#include "../linktesthelpers.h"

#include "robotlink/robotsimserver.h"
#include "robotlink/rosbridgeclient.h"
#include "robotlink/searchsession.h"

#include "robotlink/livesimulation.h"
#include "robotlink/simulatedlifts.h"
#include "simulation/simworld.h"

#include "model/floor.h"
#include "planning/planlegs.h"
#include "planning/planner.h"

#include <QElapsedTimer>
#include <QSignalSpy>
#include <QTest>

#include <functional>
#include <memory>

using namespace musb;
using namespace musb::robot;
using namespace musb::test;

Q_DECLARE_METATYPE(musb::robot::SimulatedLifts::Fault)

namespace {

constexpr double kSpeedup = 120;

/// A robot-sim, a client and a search session over them.
struct Rig
{
    explicit Rig(SimulatedLifts::Fault fault, Nav2Layout nav2 = Nav2Layout::Off, std::uint64_t seed = 2)
        : home(buildingWithMaps())
        , sim(home)
        , pre(std::make_unique<Precomputation>(home, buildingDate()))
    {
        RobotSimServer::Options o;
        o.server.port = freePort();
        o.speedup = kSpeedup;
        o.seed = seed;
        o.date = buildingDate();
        o.liftFault = fault;
        if (!sim.start(o))
            qFatal("robot-sim does not start");
        RosbridgeClient::Settings s;
        s.url = QUrl(QStringLiteral("ws://127.0.0.1:%1").arg(o.server.port));
        s.nav2 = nav2;
        s.lifts = true;
        client.setSettings(s);
        session = std::make_unique<SearchSession>(*pre, client);
        SearchSession::Options so;
        so.nav2 = nav2;
        so.liftLimits.staleMs = 1500; // a real second and a half: the tests do not wait five
        session->setOptions(so);
    }
    ~Rig() { client.close(); }

    Home home;
    RobotSimServer sim;
    std::unique_ptr<Precomputation> pre;
    RosbridgeClient client;
    std::unique_ptr<SearchSession> session;
};

} // namespace

class TestLifts : public QObject
{
    Q_OBJECT

private slots:
    void aPlanGoesALegAtATime();
    void theRobotRidesUpstairsAndFindsHer_data();
    void theRobotRidesUpstairsAndFindsHer();
    void robotSimsLiftsServeOneSessionAtATime();
    void eachLiftFaultEndsItsLeg_data();
    void eachLiftFaultEndsItsLeg();
};

void TestLifts::aPlanGoesALegAtATime()
{
    // The legs of a plan: each on one level, each but the last ended by a ride; the first leg as
    // sent keeps the ride's actions and ends its path at the lift's door on its own level.
    const Home home = buildingWithMaps();
    const Precomputation pre(home, buildingDate());
    Planner planner(pre);
    Query q = upstairsQuery();
    q.find = {"r05", "r25"};
    q.deadline = q.start + 60 * 60;
    const Plan plan = planner.plan(q);
    const Floor &floor = pre.floor();
    const std::vector<PlanLeg> legs = planLegs(plan, floor);
    QVERIFY2(legs.size() >= 2, "the plan goes upstairs");
    for (size_t i = 0; i < legs.size(); ++i) {
        QCOMPARE(legs[i].endsInRide(), i + 1 < legs.size());
        for (int step = legs[i].firstStep; step < legs[i].endStep; ++step)
            QCOMPARE(floor.level(plan.actions[size_t(step)].region), legs[i].level);
        if (i + 1 < legs.size()) {
            QCOMPARE(legs[i + 1].level, legs[i].toLevel);
            QCOMPARE(legs[i + 1].firstStep, legs[i].rideEnd);
            QVERIFY(legs[i].level != legs[i].toLevel);
        }
    }
    const Plan first = firstLeg(plan, floor);
    QCOMPARE(first.steps, legs.front().rideEnd);
    QCOMPARE(int(first.actions.size()), legs.front().rideEnd);
    QVERIFY(first.actions.back().connector >= 0);
    for (const Waypoint &w : first.waypoints)
        QCOMPARE(w.level, legs.front().level);
    const DrivePath *ride = floor.drive(legs.front().rideFrom, legs.front().rideTo, legs.front().connector);
    QVERIFY(ride);
    QCOMPARE(first.waypoints.back().position.x(), ride->path[ride->rideVertex].x());
    QCOMPARE(first.waypoints.back().position.y(), ride->path[ride->rideVertex].y());
    // A plan that stays on its floor is sent whole.
    Query ground = upstairsQuery();
    ground.find = {"r24"};
    ground.deadline = ground.start + 10 * 60;
    const Plan stays = planner.plan(ground);
    if (planLegs(stays, floor).size() == 1)
        QCOMPARE(firstLeg(stays, floor).actions.size(), stays.actions.size());
}

void TestLifts::theRobotRidesUpstairsAndFindsHer_data()
{
    QTest::addColumn<int>("nav2");
    QTest::newRow("the robot follows /musb/plan") << int(Nav2Layout::Off);
    QTest::newRow("nav2 goals, Humble") << int(Nav2Layout::Humble);
}

void TestLifts::theRobotRidesUpstairsAndFindsHer()
{
    QFETCH(int, nav2);
    Rig rig(SimulatedLifts::Fault::None, Nav2Layout(nav2));
    QSignalSpy finished(rig.session.get(), &SearchSession::finished);
    QSignalSpy levels(rig.session.get(), &SearchSession::levelChanged);
    QSignalSpy activity(rig.session.get(), &SearchSession::liftChanged);
    int mapsLoaded = 0;
    connect(&rig.sim, &RobotSimServer::log, this, [&](const QString &line) { mapsLoaded += line.startsWith(u"loaded the map"); });
    rig.session->start(upstairsQuery());
    rig.client.open();
    QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 60000);
    const auto report = finished.first().first().value<SearchSession::Report>();
    QCOMPARE(report.outcome, SearchSession::Outcome::EveryoneFound);
    QCOMPARE(report.found.size(), size_t(1));
    const Floor &floor = rig.pre->floor();
    QVERIFY(floor.level(floor.indexOf(report.found.front().region)) > 0); // found upstairs
    QVERIFY(!report.rides.empty());
    for (const SearchSession::Ride &r : report.rides) {
        QVERIFY2(r.ok, qPrintable(r.why));
        QVERIFY(r.end >= r.start);
        QVERIFY(r.from != r.to);
    }
    QCOMPARE(levels.count(), int(report.rides.size()));
    QCOMPARE(mapsLoaded, int(report.rides.size())); // nav2's map switched on every arrival
    QCOMPARE(rig.sim.mapLevel(), rig.session->robotLevel());
    QVERIFY(report.plans >= 2); // the next leg planned on arrival
    QStringList said;
    for (const QList<QVariant> &a : activity)
        said << a.first().toString();
    QVERIFY2(said.join(u'|').contains(QLatin1String("waiting for Lift")), qPrintable(said.join(u'|')));
    QVERIFY2(said.join(u'|').contains(QLatin1String("riding Lift")), qPrintable(said.join(u'|')));
}

void TestLifts::robotSimsLiftsServeOneSessionAtATime()
{
    // robot-sim's lifts: one session at a time, the next queued until the first ends; a lift
    // out of service comes only after; the cabin takes the robot standing at its door along.
    const Home home = buildingWithMaps();
    const Precomputation pre(home, buildingDate());
    const SimWorld world(pre);
    LiveSimulation sim(world, SimulationOptions::forHome(home), 1);
    const Floor &floor = pre.floor();
    const ConnectorStop &ground = home.findConnector("lift-a")->stops.front();
    sim.reset(13.5 * kHour, floor.indexOf(ground.region));
    SimulatedLifts lifts(home, floor, 1);
    const auto state = [&](const char *lift) {
        for (const LiftState &s : lifts.states(0))
            if (s.liftName == QLatin1String(lift))
                return s;
        return LiftState();
    };
    Seconds t = 13.5 * kHour;
    const auto runUntil = [&](const std::function<bool()> &done, Seconds limit) {
        for (const Seconds end = t + limit; t < end && !done(); t += 1) {
            sim.advance(1);
            lifts.advance(t, sim);
        }
        return done();
    };
    QVERIFY(lifts.request({QStringLiteral("lift-a"), 0, QStringLiteral("first"), lift::requestAgvMode, QStringLiteral("L0"), lift::doorOpen}, t));
    QVERIFY(lifts.request({QStringLiteral("lift-a"), 0, QStringLiteral("second"), lift::requestAgvMode, QStringLiteral("L2"), lift::doorOpen}, t));
    QCOMPARE(state("lift-a").sessionId, QStringLiteral("first"));
    QVERIFY(runUntil([&] { return state("lift-a").doorState == lift::doorOpen; }, 3600));
    QCOMPARE(state("lift-a").currentFloor, QStringLiteral("L0"));
    QCOMPARE(state("lift-a").sessionId, QStringLiteral("first")); // the second waits
    // The robot stands at the door; the first session rides to L1 and takes it along.
    sim.followPoses({ground.door});
    QVERIFY(runUntil([&] { return !sim.busy(); }, 120));
    QVERIFY(lifts.request({QStringLiteral("lift-a"), 0, QStringLiteral("first"), lift::requestAgvMode, QStringLiteral("L1"), lift::doorOpen}, t));
    QVERIFY(runUntil([&] { return state("lift-a").currentFloor == u"L1" && state("lift-a").doorState == lift::doorOpen; }, 600));
    QCOMPARE(floor.level(sim.region()), home.levelIndex("L1"));
    QVERIFY(lifts.request({QStringLiteral("lift-a"), 0, QStringLiteral("first"), lift::requestEndSession, QString(), lift::doorClosed}, t));
    QCOMPARE(state("lift-a").sessionId, QStringLiteral("second")); // now the second's turn
    // Lift B is out of service 10:00–11:00: asked at 10:05 it comes after 11:00.
    SimulatedLifts morning(home, floor, 1);
    QVERIFY(morning.request({QStringLiteral("lift-b"), 0, QStringLiteral("early"), lift::requestAgvMode, QStringLiteral("L0"), lift::doorOpen}, 10 * kHour + 300));
    morning.advance(11 * kHour - 1, sim);
    bool open = false;
    for (const LiftState &s : morning.states(0))
        open = open || (s.liftName == u"lift-b" && s.doorState == lift::doorOpen);
    QVERIFY(!open);
    // A lift or a floor the home has not is refused with its reason.
    QString error;
    QVERIFY(!lifts.request({QStringLiteral("lift-z"), 0, QStringLiteral("x"), lift::requestAgvMode, QStringLiteral("L0"), lift::doorOpen}, t, &error));
    QVERIFY2(error.contains(QLatin1String("no lift lift-z")), qPrintable(error));
    QVERIFY(!lifts.request({QStringLiteral("lift-a"), 0, QStringLiteral("x"), lift::requestAgvMode, QStringLiteral("L9"), lift::doorOpen}, t, &error));
    QVERIFY2(error.contains(QLatin1String("does not stop at L9")), qPrintable(error));
}

void TestLifts::eachLiftFaultEndsItsLeg_data()
{
    QTest::addColumn<SimulatedLifts::Fault>("fault");
    QTest::addColumn<QString>("reason");
    QTest::newRow("the lift never comes") << SimulatedLifts::Fault::Never << "did not come to Ground floor within 120 s";
    QTest::newRow("its state goes stale") << SimulatedLifts::Fault::Stale << "state went stale";
    QTest::newRow("the door closes on the robot") << SimulatedLifts::Fault::Door << "door closed before the robot was in";
    QTest::newRow("the map does not load") << SimulatedLifts::Fault::Map << "did not load: result 1";
}

void TestLifts::eachLiftFaultEndsItsLeg()
{
    QFETCH(SimulatedLifts::Fault, fault);
    QFETCH(QString, reason);
    Rig rig(fault);
    QSignalSpy dispatched(rig.session.get(), &SearchSession::dispatched);
    QSignalSpy finished(rig.session.get(), &SearchSession::finished);
    int plansAtFailure = -1;
    QString failedRide;
    QElapsedTimer sinceRide;
    double rideMs = -1;
    connect(rig.session.get(), &SearchSession::liftChanged, this, [&](const QString &text) {
        if (text.startsWith(u"waiting for") && !sinceRide.isValid())
            sinceRide.start();
        if (text.contains(reason) && plansAtFailure < 0) {
            plansAtFailure = int(dispatched.count());
            failedRide = text;
            rideMs = double(sinceRide.elapsed());
        }
    });
    rig.session->start(upstairsQuery());
    rig.client.open();
    QTRY_VERIFY_WITH_TIMEOUT(plansAtFailure >= 0, 30000);
    QVERIFY2(failedRide.contains(QLatin1String("Lift ")), qPrintable(failedRide)); // names the lift
    // Within its limit: 120 s of the lift's clock is a second at ×120; stale after 1.5 s; the
    // map's return ride a few seconds more. Nothing waits for ever.
    QVERIFY2(rideMs < 8000, qPrintable(QString::number(rideMs)));
    // A new plan without that lift, right after.
    QTRY_VERIFY_WITH_TIMEOUT(dispatched.count() > plansAtFailure, 10000);
    rig.session->stop();
    QCOMPARE(finished.count(), 1);
    const auto report = finished.first().first().value<SearchSession::Report>();
    QVERIFY(!report.rides.empty());
    QVERIFY(!report.rides.front().ok);
    QVERIFY2(report.rides.front().why.contains(reason), qPrintable(report.rides.front().why));
    // Planned without the lift: the search's home now keeps the robot out of it.
    const Home &now = rig.session->precomputation().home();
    const Connector *lift = nullptr;
    for (const Connector &c : now.connectors)
        if (QString::fromStdString(c.name) == report.rides.front().lift)
            lift = &c;
    QVERIFY(lift);
    QVERIFY(!lift->robotAllowed);
    QVERIFY(rig.pre->home().connectors.front().robotAllowed); // the session's own home is untouched
}

QTEST_GUILESS_MAIN(TestLifts)
#include "tst_lifts.moc"
