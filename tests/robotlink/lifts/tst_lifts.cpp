// The robot across levels (SPEC §14 "The robot across levels"): a search on the shipped three-floor
// home against robot-sim's lifts, in process over real loopback sockets. The plan goes a leg per
// level; between legs the app rides the lift (LiftRide), and each way a ride fails ends its leg
// within its limit, with the lift and the reason named and a new plan without that lift.

#include "../linktesthelpers.h"

#include "robotlink/robotsimserver.h"
#include "robotlink/rosbridgeclient.h"
#include "robotlink/searchsession.h"

#include "model/floor.h"
#include "planning/planlegs.h"
#include "planning/planner.h"

#include <QElapsedTimer>
#include <QSignalSpy>
#include <QTest>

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
