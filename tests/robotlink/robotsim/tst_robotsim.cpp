// The simulated robot and the plan follower end to end on the default home, over loopback: the
// queried residents are found with a replan after each detection, the database holds the
// detections and the plans; the robot killed mid-plan and back; bad plans refused; nav2 goals.

#include "../linktesthelpers.h"
#include "../storedhome.h"

#include "robotlink/databaserecorder.h"
#include "robotlink/nav2goal.h"
#include "robotlink/plandispatch.h"
#include "robotlink/searchsession.h"
#include "robotlink/robotsimserver.h"
#include "planning/roomsweep.h"

#include "document/homefile.h"
#include "document/planjson.h"
#include "document/plansequence.h"
#include "model/floor.h"
#include "planning/planner.h"
#include "store/store.h"

#include <QJsonArray>
#include <QSignalSpy>
#include <QTcpServer>
#include <QTemporaryDir>
#include <QTest>
#include <QWebSocket>


#include <algorithm>
#include <cmath>

using namespace musb;
using namespace musb::robot;
using namespace musb::test;
using State = RosbridgeClient::State;

namespace {

RobotSimServer::Options simOptions(quint16 port, double speedup)
{
    RobotSimServer::Options o;
    o.server.port = port;
    o.speedup = speedup;
    o.seed = 7;
    o.date = testDate();
    return o;
}

RosbridgeClient::Settings clientSettings(quint16 port)
{
    RosbridgeClient::Settings s;
    s.url = QUrl(QStringLiteral("ws://127.0.0.1:%1").arg(port));
    s.firstRetryMs = 100;
    s.maxRetryMs = 500;
    return s;
}

/// Starts sim on a free port at speedup and points each client at it; false if it did not start.
bool serve(RobotSimServer &sim, double speedup, std::initializer_list<RosbridgeClient *> clients)
{
    const quint16 port = freePort();
    if (!sim.start(simOptions(port, speedup)))
        return false;
    for (RosbridgeClient *client : clients)
        client->setSettings(clientSettings(port));
    return true;
}

} // namespace

class TestRobotSim : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void nav2Layouts();
    void findsResidentsAndReplans();
    void robotKilledMidPlan();
    void badPlanRefused();
    void nav2GoalDriven();
    void unavailableResidentOnlySeen();
    void aStaffSightingReplans();
    void aSightingRecordedElsewhereReachesTheSearch();
    void severalClients();

private:
    std::unique_ptr<Precomputation> m_pre;
};

void TestRobotSim::initTestCase()
{
    m_pre = std::make_unique<Precomputation>(defaultHome(), testDate());
}

void TestRobotSim::nav2Layouts()
{
    Planner planner(*m_pre);
    const Plan plan = planner.plan(query({"r18", "r16"}, 14 * kHour, 20));
    const std::vector<PlanarPose> poses = Nav2Goal::poses(plan, m_pre->floor(), 1.8);
    QVERIFY(!poses.empty());
    for (const PlanarPose &p : poses)
        QVERIFY(m_pre->floor().regionAt(Point(p.x, p.y)) >= 0);
    const QJsonObject humble = Nav2Goal::goal(poses, Nav2Layout::Humble);
    const QJsonObject kilted = Nav2Goal::goal(poses, Nav2Layout::Kilted);
    QVERIFY(humble.value(QStringLiteral("poses")).isArray());
    QVERIFY(kilted.value(QStringLiteral("poses")).toObject().value(QStringLiteral("goals")).isArray());
    QCOMPARE(kilted.value(QStringLiteral("poses")).toObject().value(QStringLiteral("header")).toObject()
                 .value(QStringLiteral("frame_id")).toString(), QStringLiteral("map"));
    QVERIFY(Nav2Goal::goal(poses, Nav2Layout::Off).isEmpty());
    for (const QJsonObject &goal : {humble, kilted}) {
        QString error;
        const auto back = Nav2Goal::read(goal, &error);
        QVERIFY2(back, qPrintable(error));
        QCOMPARE(back->size(), poses.size());
        QVERIFY(std::abs(back->back().x - poses.back().x) < 1e-9);
    }
    // Each searched region is swept from the door the robot enters it by: the door, then the
    // sweep's lane ends from there, in order among the poses.
    const Floor &floor = m_pre->floor();
    const RoomSweep sweep(floor, 1.8);
    const auto near = [](const PlanarPose &p, const Point &q) { return std::hypot(p.x - q.x(), p.y - q.y()) < 0.06; };
    const std::vector<doc::PlanSequence> sequences = doc::planSequences(plan);
    RegionIndex region = plan.from;
    size_t cursor = 0;
    int entered = 0;
    for (size_t i = 0; i + 1 < sequences.size(); ++i) {
        if (sequences[i].kind != ActionKind::Drive)
            continue;
        const DrivePath *drive = floor.drive(region, sequences[i].to);
        region = sequences[i].to;
        if (!drive || sequences[i + 1].kind != ActionKind::Search || sequences[i + 1].region != region)
            continue;
        ++entered;
        while (cursor < poses.size() && !near(poses[cursor], drive->door()))
            ++cursor;
        QVERIFY2(cursor < poses.size(), floor.regionId(region).c_str());
        for (const Point &p : sweep.sweep(region, drive->door())) {
            while (cursor < poses.size() && !near(poses[cursor], p))
                ++cursor;
            QVERIFY2(cursor < poses.size(), floor.regionId(region).c_str());
        }
    }
    QVERIFY(entered >= 2); // one room for each resident at least
}

void TestRobotSim::findsResidentsAndReplans()
{
    QTemporaryDir dir;
    const QString homeName = databaseWithDefaultHome(dir.filePath(QStringLiteral("musb.sqlite")));
    store::Store db(dir.filePath(QStringLiteral("musb.sqlite")));
    DatabaseRecorder recorder(db, homeName, QStringLiteral("ws://test"));

    RobotSimServer sim(defaultHome());
    RosbridgeClient client;
    QVERIFY(serve(sim, 120, {&client}));
    SearchSession follower(*m_pre, client, &recorder);
    connect(&follower, &SearchSession::log, this, [](LogLevel level, const QString &line) {
        if (level == LogLevel::Error)
            qWarning("follower: %s", qPrintable(line));
    });
    QSignalSpy finished(&follower, &SearchSession::finished);
    QSignalSpy found(&follower, &SearchSession::residentFound);
    QSignalSpy dispatched(&follower, &SearchSession::dispatched);
    QSignalSpy started(&sim, &RobotSimServer::planStarted);

    // r24 and r17 in the garden, r23 in the dining hall, all available at 14:00.
    follower.start(query({"r24", "r23", "r17"}, 14 * kHour, 45));
    client.open();
    QTRY_VERIFY_WITH_TIMEOUT(!finished.isEmpty(), 240000);
    const SearchSession::Report report = finished.at(0).at(0).value<SearchSession::Report>();
    qInfo("%s at %s; found %d, plans %d", qPrintable(report.reason), formatTimeOfDay(report.end).c_str(),
          int(report.found.size()), report.plans);
    for (const SearchSession::Found &f : report.found)
        qInfo("  found %s in %s at %s", f.resident.c_str(), f.region.c_str(), formatTimeOfDay(f.time).c_str());
    const std::vector<double> &ms = follower.replanMilliseconds();
    const std::vector<double> &planner = follower.replanPlannerMilliseconds();
    for (size_t i = 0; i < ms.size(); ++i)
        qInfo("  replan: detection to new plan sent %.2f ms, of which the planner %.2f ms", ms[i], planner[i]);

    QCOMPARE(report.reason, QStringLiteral("everyone was found"));
    // The reason's template, for the studio to say in its language: the same English words.
    QCOMPARE(QString::fromUtf8(report.reasonText.source ? report.reasonText.source : ""), report.reason);
    QCOMPARE(QString::fromStdString(report.reasonText.english()), report.reason);
    QCOMPARE(report.found.size(), size_t(3));
    QVERIFY(report.notFound.empty());
    // One plan at the start and one after each find but the last.
    QCOMPARE(report.plans, 3);
    QCOMPARE(dispatched.count(), 3);
    QCOMPARE(ms.size(), size_t(2));
    QTRY_COMPARE_WITH_TIMEOUT(started.count(), 3, 20000); // the robot executed every plan
    for (const SearchSession::Found &f : report.found) {
        QVERIFY(f.time >= 14 * kHour && f.time < 14.75 * kHour);
        QVERIFY(m_pre->floor().indexOf(f.region) >= 0);
    }
    // SPEC: detection to new plan sent ≤ 50 ms — a figure for the benchmarks, reported, not asserted
    // (a timed test fails on a loaded machine or under a sanitizer without anything being wrong).
    for (size_t i = 0; i < ms.size(); ++i) {
        QVERIFY(ms[i] > 0 && planner[i] > 0 && planner[i] <= ms[i]);
        qInfo("replan %zu: %.1f ms from the detection to the plan sent, the planner %.1f ms", i, ms[i], planner[i]);
    }

    // The database holds the detections and the plans.
    const std::vector<Detection> kept = db.detections(homeName, testDate());
    QCOMPARE(kept.size(), follower.detections().size());
    for (const SearchSession::Found &f : report.found)
        QVERIFY(std::any_of(kept.begin(), kept.end(), [&](const Detection &d) {
            return d.resident == f.resident && d.region == f.region && std::abs(d.time - f.time) < 1;
        }));
    const std::vector<store::PlanRecord> plans = db.plans(homeName);
    QCOMPARE(int(plans.size()), 3);
    // Each later plan searches for fewer residents.
    std::vector<size_t> sizes;
    for (const store::PlanRecord &p : plans)
        sizes.push_back(p.residents.size());
    std::sort(sizes.begin(), sizes.end());
    QCOMPARE(sizes, (std::vector<size_t>{1, 2, 3}));

    // And the regions the robot searched (SPEC §15): spans of the search's window, each once.
    const std::vector<RegionSearch> searches = db.searches(homeName, testDate());
    QVERIFY(!searches.empty());
    for (size_t i = 0; i < searches.size(); ++i) {
        const RegionSearch &s = searches[i];
        QVERIFY2(s.start >= 14 * kHour && s.end > s.start && s.end <= report.end + 1e-6, s.region.c_str());
        QVERIFY(m_pre->floor().indexOf(s.region) >= 0);
        if (i > 0)
            QVERIFY(s.start >= searches[i - 1].end - 1e-6); // no span kept twice
    }
    // The night learns from them: every search missed someone of the home.
    const store::LearnOutcome night = db.learn(homeName, testDate());
    QCOMPARE(night.searches, int(searches.size()));
    QVERIFY(night.missedLooks >= night.searches);
    client.close();
}

void TestRobotSim::robotKilledMidPlan()
{
    const quint16 port = freePort();
    auto sim = std::make_unique<RobotSimServer>(defaultHome());
    QVERIFY(sim->start(simOptions(port, 20)));
    RosbridgeClient client;
    client.setSettings(clientSettings(port));
    SearchSession follower(*m_pre, client);
    QSignalSpy states(&client, &RosbridgeClient::stateChanged);
    // Nobody to be found quickly: r13 has no appointments today (spare time anywhere).
    follower.start(query({"r13", "r25"}, 14 * kHour, 60));
    client.open();
    QTRY_COMPARE_WITH_TIMEOUT(client.state(), State::Ready, 20000);
    QTRY_COMPARE_WITH_TIMEOUT(sim->planId(), follower.planId(), 20000);
    const QString planId = follower.planId();
    QTest::qWait(500);

    sim.reset(); // the robot side goes away mid-plan
    QTRY_COMPARE_WITH_TIMEOUT(client.state(), State::Disconnected, 20000);
    QVERIFY(!client.lastError().isEmpty());
    QVERIFY(follower.isActive());
    QTest::qWait(1000); // a few failed attempts

    sim = std::make_unique<RobotSimServer>(defaultHome());
    QSignalSpy started(sim.get(), &RobotSimServer::planStarted);
    QVERIFY(sim->start(simOptions(port, 20)));
    QTRY_COMPARE_WITH_TIMEOUT(client.state(), State::Ready, 40000);
    QTRY_COMPARE_WITH_TIMEOUT(started.count(), 1, 20000);
    // The same plan sent again, or — once the robot's clock has passed its first step — a new
    // plan from the robot's time, so that the restarted robot does not restart the old one.
    QCOMPARE(started.at(0).at(0).toString(), follower.planId());
    if (follower.planId() != planId)
        QVERIFY(follower.plan()->query.start > 14 * kHour);
    QVERIFY(follower.isActive());
    follower.stop();
    client.close();
}

void TestRobotSim::badPlanRefused()
{
    // A plan naming a region the robot's home does not have: with --status-ops a status error
    // (by default only the robot's log says it, as ROS 2's rosbridge does); the link stays up.
    const quint16 port = freePort();
    RobotSimServer sim(defaultHome());
    RobotSimServer::Options options = simOptions(port, 1);
    options.server.statusOps = true;
    QVERIFY(sim.start(options));
    QWebSocket raw;
    QSignalSpy replies(&raw, &QWebSocket::textMessageReceived);
    raw.open(QUrl(QStringLiteral("ws://127.0.0.1:%1").arg(port)));
    QTRY_COMPARE_WITH_TIMEOUT(raw.state(), QAbstractSocket::ConnectedState, 20000);
    Planner planner(*m_pre);
    QJsonObject json = doc::planToJson(planner.plan(query({"r18"}, 14 * kHour, 10)), m_pre->floor(), 0);
    QJsonObject q = json.value(QStringLiteral("query")).toObject();
    q.insert(QStringLiteral("from"), QStringLiteral("attic"));
    json.insert(QStringLiteral("query"), q);
    raw.sendTextMessage(QString::fromUtf8(toFrame(makePublish(QLatin1String(topic::plan), encodePlan({QStringLiteral("bad"), json})))));
    QTRY_COMPARE_WITH_TIMEOUT(replies.count(), 1, 20000);
    const ParseResult r = parseRosbridgeFrame(replies.at(0).at(0).toString().toUtf8());
    QVERIFY(r.ok());
    QCOMPARE(r.message->op, Op::Status);
    QCOMPARE(r.message->level, QStringLiteral("error"));
    QVERIFY2(r.message->text.contains(QStringLiteral("unknown region attic")), qPrintable(r.message->text));
    QVERIFY(sim.planId().isEmpty());
    QCOMPARE(raw.state(), QAbstractSocket::ConnectedState);
}

void TestRobotSim::nav2GoalDriven()
{
    // With nav2 on, the robot drives the goal's poses (sweeps included): feedback with fewer poses
    // left as it goes; cancelling the plan cancels the goal (status 5).
    RobotSimServer sim(defaultHome());
    RosbridgeClient client;
    QVERIFY(serve(sim, 60, {&client}));
    QSignalSpy feedback(&client, &RosbridgeClient::feedbackReceived);
    QSignalSpy results(&client, &RosbridgeClient::resultReceived);
    QSignalSpy poses(&client, &RosbridgeClient::poseChanged);
    Planner planner(*m_pre);
    const Plan plan = planner.plan(query({"r13", "r25"}, 14 * kHour, 30));
    const PlanDispatch d = PlanDispatch::build(plan, m_pre->floor(), QStringLiteral("nav"), Nav2Layout::Kilted, 1.8);
    QVERIFY(d.goal.value(QStringLiteral("poses")).toObject().value(QStringLiteral("goals")).toArray().size() > 10);
    client.dispatch(d.plan, d.path, d.goal);
    client.open();
    QTRY_VERIFY_WITH_TIMEOUT(feedback.count() >= 4, 60000);
    QCOMPARE(feedback.first().at(0).toString(), QStringLiteral("musb-goal-nav"));
    const int first = feedback.first().at(1).toJsonObject().value(QStringLiteral("number_of_poses_remaining")).toInt();
    const int later = feedback.last().at(1).toJsonObject().value(QStringLiteral("number_of_poses_remaining")).toInt();
    QVERIFY2(later < first, qPrintable(QStringLiteral("%1 then %2").arg(first).arg(later)));
    // The robot stays on the floor while driving the sweeps.
    for (const QList<QVariant> &p : poses) {
        const RobotPose pose = p.at(0).value<RobotPose>();
        QVERIFY(m_pre->floor().regionAt(Point(pose.pose.x, pose.pose.y)) >= 0);
    }
    client.cancel(QStringLiteral("nav"));
    QTRY_COMPARE_WITH_TIMEOUT(results.count(), 1, 20000);
    QCOMPARE(results.at(0).at(0).toString(), QStringLiteral("musb-goal-nav"));
    QCOMPARE(results.at(0).at(1).toInt(), 5);
    QVERIFY(results.at(0).at(2).toBool()); // rosbridge: result true, status 5
    client.close();
}

void TestRobotSim::unavailableResidentOnlySeen()
{
    // A detection of a queried resident in the room of her appointment with available: false is
    // kept but does not count as found (SPEC §7); found when available, or when met elsewhere
    // while the appointment lasts (she skipped it).
    RobotSimServer sim(defaultHome());
    RosbridgeClient client;
    QVERIFY(serve(sim, 1, {&client}));
    SearchSession follower(*m_pre, client);
    QSignalSpy found(&follower, &SearchSession::residentFound);
    QSignalSpy detected(&follower, &SearchSession::detected);
    follower.start(query({"r03", "r18"}, 14.5 * kHour, 30)); // r03: a visit, not available, 14:25–15:25
    client.open();
    QTRY_COMPARE_WITH_TIMEOUT(client.state(), State::Ready, 20000);
    QTRY_COMPARE_WITH_TIMEOUT(sim.server().clientCount(), 1, 20000);
    const auto seen = [&](const char *resident) {
        return std::any_of(detected.begin(), detected.end(), [&](const QList<QVariant> &d) {
            return d.at(0).value<Detection>().resident == resident;
        });
    };
    // Published again until it arrives: the client's subscription may still be on its way.
    QTRY_VERIFY_WITH_TIMEOUT((sim.server().publish(QLatin1String(topic::detections),
                                                   encodeDetection({QStringLiteral("r03"), QStringLiteral("visit"), 14.6 * kHour})),
                              seen("r03")),
                             20000);
    QCOMPARE(found.count(), 0);
    QCOMPARE(follower.report().notFound.size(), size_t(2));
    sim.server().publish(QLatin1String(topic::detections),
                         encodeDetection({QStringLiteral("r18"), QStringLiteral("tv"), 14.7 * kHour}));
    QTRY_COMPARE_WITH_TIMEOUT(found.count(), 1, 20000);
    QCOMPARE(follower.report().notFound, (std::vector<std::string>{"r03"}));
    QCOMPARE(follower.replanMilliseconds().size(), size_t(1));
    // Met in her own room during the visit, she has skipped it: found.
    sim.server().publish(QLatin1String(topic::detections),
                         encodeDetection({QStringLiteral("r03"), QStringLiteral("p03"), 14.75 * kHour}));
    QTRY_COMPARE_WITH_TIMEOUT(found.count(), 2, 20000);
    QCOMPARE(found.at(1).at(0).toString(), QStringLiteral("r03"));
    follower.stop();
    client.close();
}

void TestRobotSim::aStaffSightingReplans()
{
    // Staff see r13 in the garden while the robot looks for r13 and r25 (SPEC §15): she is found,
    // the search replans for r25 alone from the robot's time, and the robot takes the new plan.
    RobotSimServer sim(defaultHome());
    RosbridgeClient client;
    QVERIFY(serve(sim, 1, {&client}));
    SearchSession follower(*m_pre, client);
    QSignalSpy found(&follower, &SearchSession::residentFound);
    QSignalSpy dispatched(&follower, &SearchSession::dispatched);
    follower.start(query({"r13", "r25"}, 14 * kHour, 60)); // neither has an appointment today
    client.open();
    QTRY_COMPARE_WITH_TIMEOUT(sim.planId(), follower.planId(), 20000);
    QCOMPARE(dispatched.count(), 1);
    const QString first = follower.planId();

    // Someone not sought, and someone not in the home: kept or ignored, no replan.
    follower.addSighting({"r01", "garden", 14 * kHour, DetectionSource::Staff});
    follower.addSighting({"r99", "garden", 14 * kHour, DetectionSource::Staff});
    QCOMPARE(dispatched.count(), 1);
    QCOMPARE(follower.detections().size(), size_t(1));

    const Detection staff{"r13", "garden", 14 * kHour - 120, DetectionSource::Staff};
    follower.addSighting(staff);
    QCOMPARE(found.count(), 1);
    QCOMPARE(found.at(0).at(0).toString(), QStringLiteral("r13"));
    QCOMPARE(dispatched.count(), 2);
    QVERIFY(follower.planId() != first);
    QCOMPARE(follower.plan()->query.find, std::vector<std::string>{"r25"});
    QVERIFY(follower.plan()->query.start >= 14 * kHour); // the robot's time, not the sighting's
    QCOMPARE(follower.detections().back(), staff);
    QCOMPARE(follower.replanMilliseconds().size(), size_t(1));
    QCOMPARE(follower.report().notFound, std::vector<std::string>{"r25"});
    QTRY_COMPARE_WITH_TIMEOUT(sim.planId(), follower.planId(), 20000); // the robot follows the new plan
    QVERIFY(follower.isActive());

    // Staff take the sighting back (it was not her): r13 is sought again, first as the query has
    // her, and the robot is sent the new plan; seen again, she is found again.
    const int plans = dispatched.count();
    QVERIFY(follower.removeSighting(staff));
    QVERIFY(!follower.removeSighting(staff)); // it was held once
    QCOMPARE(dispatched.count(), plans + 1);
    QCOMPARE(follower.plan()->query.find, (std::vector<std::string>{"r13", "r25"}));
    QCOMPARE(follower.report().notFound, (std::vector<std::string>{"r13", "r25"}));
    QVERIFY(follower.report().found.empty());
    QVERIFY(std::find(follower.detections().begin(), follower.detections().end(), staff) == follower.detections().end());
    QTRY_COMPARE_WITH_TIMEOUT(sim.planId(), follower.planId(), 20000);
    follower.addSighting(staff);
    QCOMPARE(follower.plan()->query.find, std::vector<std::string>{"r25"});
    // One not sought taken back: the belief changes, the query does not.
    QVERIFY(follower.removeSighting({"r01", "garden", 14 * kHour, DetectionSource::Staff}));
    QCOMPARE(follower.plan()->query.find, std::vector<std::string>{"r25"});
    QCOMPARE(dispatched.count(), plans + 3);

    // The last one sought, seen by staff: the search ends with everyone found.
    QSignalSpy finished(&follower, &SearchSession::finished);
    follower.addSighting({"r25", "tv", 14 * kHour + 60, DetectionSource::Staff});
    QCOMPARE(finished.count(), 1);
    QCOMPARE(follower.report().outcome, SearchSession::Outcome::EveryoneFound);
    client.close();
}

void TestRobotSim::aSightingRecordedElsewhereReachesTheSearch()
{
    // Staff record a sighting on another workstation (`musb detect --source staff`) while the
    // robot looks for r13 and r25: the search reads the day's detections again and takes it; taken
    // back there, it lets go of it and looks for r13 again.
    QTemporaryDir dir;
    const QString file = dir.filePath(QStringLiteral("musb.sqlite"));
    const QString homeName = databaseWithDefaultHome(file);
    store::Store db(file);
    DatabaseRecorder recorder(db, homeName, QStringLiteral("ws://test"));

    RobotSimServer sim(defaultHome());
    RosbridgeClient client;
    QVERIFY(serve(sim, 1, {&client}));
    SearchSession follower(*m_pre, client, &recorder);
    SearchSession::Options options = follower.options();
    options.storePollMs = 50;
    follower.setOptions(options);
    QSignalSpy dispatched(&follower, &SearchSession::dispatched);
    follower.start(query({"r13", "r25"}, 14 * kHour, 60));
    client.open();
    QTRY_COMPARE_WITH_TIMEOUT(sim.planId(), follower.planId(), 20000);
    const int plans = dispatched.count();

    const Detection staff{"r13", "garden", 14 * kHour - 120, DetectionSource::Staff};
    {
        store::Store elsewhere(file);
        elsewhere.addDetections(homeName, testDate(), {staff});
    }
    QTRY_COMPARE_WITH_TIMEOUT(follower.report().notFound, std::vector<std::string>{"r25"}, 5000);
    QCOMPARE(dispatched.count(), plans + 1);
    QCOMPARE(follower.detections().back(), staff);
    {
        store::Store elsewhere(file);
        QVERIFY(elsewhere.removeDetection(homeName, testDate(), staff));
    }
    QTRY_COMPARE_WITH_TIMEOUT(follower.report().notFound, (std::vector<std::string>{"r13", "r25"}), 5000);
    QCOMPARE(dispatched.count(), plans + 2);
    client.close();
}

void TestRobotSim::severalClients()
{
    // A monitor and the app at once: both hear the pose at 2 Hz and the plan's progress.
    RobotSimServer sim(defaultHome());
    RosbridgeClient app;
    RosbridgeClient monitor;
    QVERIFY(serve(sim, 30, {&app, &monitor}));
    QSignalSpy appPoses(&app, &RosbridgeClient::poseChanged);
    QSignalSpy monitorPoses(&monitor, &RosbridgeClient::poseChanged);
    QSignalSpy monitorStatus(&monitor, &RosbridgeClient::planStatusReceived);
    SearchSession follower(*m_pre, app);
    follower.start(query({"r03"}, 14.5 * kHour, 20));
    app.open();
    monitor.open();
    QTRY_COMPARE_WITH_TIMEOUT(sim.server().clientCount(), 2, 20000);
    QTRY_VERIFY_WITH_TIMEOUT(appPoses.count() >= 3 && monitorPoses.count() >= 3, 20000);
    QTRY_VERIFY_WITH_TIMEOUT(!monitorStatus.isEmpty(), 20000);
    QCOMPARE(monitorStatus.last().at(0).value<PlanStatus>().planId, follower.planId());
    // 2 Hz of real time: about 2 poses a second, not one per tick.
    appPoses.clear();
    QTest::qWait(2000);
    QVERIFY2(appPoses.count() >= 3 && appPoses.count() <= 6, qPrintable(QString::number(appPoses.count())));
    follower.stop();
    app.close();
    monitor.close();
}

QTEST_GUILESS_MAIN(TestRobotSim)
#include "tst_robotsim.moc"
