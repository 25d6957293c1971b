// The search session against a robot that behaves as ROS 2's rosbridge_server and nav2 do —
// robot-sim in its default mode: never a status op, one frame at a time per connection with a
// goal holding its connection until it ends, result false with a string for a goal it cannot
// convert, no answer at all for a goal nav2 rejects — over loopback sockets. An aborted goal is
// noticed and answered with a replan, then an outcome naming the abort; a detection during a long
// goal gets the old goal cancelled at once; a rejected goal ends in a clear refusal; a finished
// route goes on with the next part; no goal without poses; connection errors say what happened.

#include "../linktesthelpers.h"

#include "robotlink/plandispatch.h"
#include "robotlink/robotsimserver.h"
#include "robotlink/rosbridgeclient.h"
#include "robotlink/searchsession.h"

#include "document/homefile.h"
#include "model/floor.h"
#include "planning/planner.h"

#include <QElapsedTimer>
#include <QSignalSpy>
#include <QTcpServer>
#include <QTcpSocket>
#include <QTest>

#include <algorithm>
#include <memory>

using namespace musb;
using namespace musb::robot;
using namespace musb::test;
using Outcome = SearchSession::Outcome;

namespace {

/// A robot that behaves as rosbridge_server (default parameters) and nav2 do.
struct Robot
{
    explicit Robot(double speedup, RobotSimServer::GoalFault fault = RobotSimServer::GoalFault::None, Seconds after = 0,
                   RobotSimServer::Nav2Release release = RobotSimServer::Nav2Release::Any, Home home = defaultHome())
        : sim(std::move(home))
        , port(freePort())
    {
        RobotSimServer::Options o;
        o.server.port = port;
        o.speedup = speedup;
        o.seed = 3;
        o.date = testDate();
        o.fault = fault;
        o.faultAfter = after;
        o.nav2 = release;
        if (!sim.start(o))
            qFatal("robot-sim does not start");
    }
    RosbridgeClient::Settings link(Nav2Layout nav2, int silenceMs = 10000) const
    {
        RosbridgeClient::Settings s;
        s.url = QUrl(QStringLiteral("ws://127.0.0.1:%1").arg(port));
        s.nav2 = nav2;
        s.firstRetryMs = 100;
        s.maxRetryMs = 500;
        s.goalSilenceMs = silenceMs;
        return s;
    }
    RobotSimServer sim;
    quint16 port;
};

SearchSession::Options sessionOptions(Nav2Layout nav2, int maxGoalFailures = 3)
{
    SearchSession::Options o;
    o.nav2 = nav2;
    o.maxGoalFailures = maxGoalFailures;
    return o;
}

/// Collects any status op or dropped frame in *warnings: the real server sends neither.
void watchLink(RosbridgeClient &client, QStringList *warnings)
{
    QObject::connect(&client, &RosbridgeClient::robotStatus, &client, [warnings](const QString &, const QString &text) {
        *warnings << QStringLiteral("status op: ") + text;
    });
    QObject::connect(&client, &RosbridgeClient::log, &client, [warnings](LogLevel, const QString &line) {
        if (line.startsWith(QLatin1String("dropped")))
            *warnings << line;
    });
}

/// A search on robot as the studio and `musb dispatch` run one: a client linked to it (its status
/// ops and dropped frames kept in warnings) and a session over that client.
struct Search final
{
    Search(const Robot &robot, const Precomputation &pre, Nav2Layout nav2, int maxGoalFailures = 3,
           int silenceMs = 10000)
        : session(pre, client)
    {
        client.setSettings(robot.link(nav2, silenceMs));
        watchLink(client, &warnings);
        session.setOptions(sessionOptions(nav2, maxGoalFailures));
    }
    /// Plans q and links the client: the first goal goes out once the link is up.
    void begin(const Query &q)
    {
        session.start(q);
        client.open();
    }
    RosbridgeClient client;
    QStringList warnings;
    SearchSession session;
};

} // namespace

class TestNav2Goals : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void outcomeOfResult_data();
    void outcomeOfResult();
    void abortedGoalReplannedThenHandedOver();
    void detectionCancelsLongGoalAtOnce();
    void rejectedGoalEndsInRefusal();
    void unconvertibleGoalRefusedWithText();
    void finishedRouteGoesOn();
    void noGoalWithoutPoses();
    void connectionErrorsSayWhat_data();
    void connectionErrorsSayWhat();

private:
    std::unique_ptr<Precomputation> m_pre;
};

void TestNav2Goals::initTestCase()
{
    m_pre = std::make_unique<Precomputation>(defaultHome(), testDate());
}

void TestNav2Goals::outcomeOfResult_data()
{
    QTest::addColumn<int>("status");
    QTest::addColumn<bool>("result");
    QTest::addColumn<QByteArray>("values");
    QTest::addColumn<int>("kind");
    QTest::addColumn<QString>("why");
    using K = GoalOutcome::Kind;
    QTest::newRow("succeeded, Humble") << 4 << true << QByteArray(R"({"result":{}})") << int(K::Succeeded) << "reached";
    QTest::newRow("aborted, Humble") << 6 << true << QByteArray(R"({"result":{}})") << int(K::Aborted) << "nav2 aborted the goal";
    QTest::newRow("aborted, Jazzy") << 6 << true << QByteArray(R"({"error_code":9103,"error_msg":"timed out"})") << int(K::Aborted)
                                    << "nav2 aborted the goal (error 9103: timed out)";
    QTest::newRow("canceled") << 5 << true << QByteArray(R"({"error_code":0,"error_msg":""})") << int(K::Canceled) << "cancelled";
    QTest::newRow("refused, string") << 0 << false << QByteArray(R"("NavigateThroughPoses_Goal message requires a list")")
                                     << int(K::Refused) << "rosbridge could not send the goal: NavigateThroughPoses_Goal";
    QTest::newRow("other status") << 2 << true << QByteArray("{}") << int(K::Aborted) << "status 2";
}

void TestNav2Goals::outcomeOfResult()
{
    // rosbridge's action_result parses whatever its values are, and is judged by status and result.
    QFETCH(int, status);
    QFETCH(bool, result);
    QFETCH(QByteArray, values);
    QFETCH(int, kind);
    QFETCH(QString, why);
    const QByteArray frame = R"({"op":"action_result","id":"g","action":"/navigate_through_poses","values":)" + values
                             + R"(,"status":)" + QByteArray::number(status) + R"(,"result":)" + (result ? "true" : "false") + "}";
    const ParseResult parsed = parseRosbridgeFrame(frame);
    QVERIFY2(parsed.ok(), qPrintable(parsed.error));
    const GoalOutcome o = GoalOutcome::fromResult(parsed.message->id, parsed.message->goalStatus, parsed.message->result,
                                                  parsed.message->values);
    QCOMPARE(int(o.kind), kind);
    QVERIFY2(o.why.contains(why), qPrintable(o.why));
}

void TestNav2Goals::abortedGoalReplannedThenHandedOver()
{
    // nav2 aborts every goal 20 simulated seconds in (2 s here): each abort is noticed from the
    // action_result alone and replanned from the robot's last pose, twice; the third ends it.
    Robot robot(10, RobotSimServer::GoalFault::Abort, 20);
    Search s(robot, *m_pre, Nav2Layout::Humble, 2);
    QSignalSpy failed(&s.session, &SearchSession::goalFailed);
    QSignalSpy finished(&s.session, &SearchSession::finished);
    QSignalSpy started(&robot.sim, &RobotSimServer::goalStarted);
    connect(&s.session, &SearchSession::log, this, [](LogLevel, const QString &line) { qInfo("session: %s", qPrintable(line)); });
    QSignalSpy ended(&robot.sim, &RobotSimServer::goalEnded);
    s.begin(query({"r13", "r25"}, 14 * kHour, 60));
    QTRY_COMPARE_WITH_TIMEOUT(started.count(), 1, 20000);
    QTRY_COMPARE_WITH_TIMEOUT(ended.count(), 1, 20000);
    QCOMPARE(ended.at(0).at(1).toInt(), goal_status::aborted);
    // Noticed within 10 s of the abort, and answered with a replan.
    QTRY_COMPARE_WITH_TIMEOUT(failed.count(), 1, 10000);
    const auto first = failed.at(0).at(0).value<SearchSession::GoalFailure>();
    QVERIFY2(first.why.contains(QStringLiteral("aborted")), qPrintable(first.why));
    QTRY_COMPARE_WITH_TIMEOUT(started.count(), 2, 10000);
    QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 60000);
    const auto report = finished.at(0).at(0).value<SearchSession::Report>();
    QCOMPARE(report.outcome, Outcome::RobotFailed);
    QVERIFY(report.failed());
    QVERIFY2(report.reason.contains(QStringLiteral("nav2 aborted the goal")), qPrintable(report.reason));
    QVERIFY2(report.reason.contains(QStringLiteral("staff")), qPrintable(report.reason));
    QCOMPARE(int(report.goalFailures.size()), 3);
    // The first plan, a replan after each of the first two aborts, and one after each find.
    QCOMPARE(report.plans, 3 + int(report.found.size()));
    QVERIFY2(s.warnings.isEmpty(), qPrintable(s.warnings.join(u'\n')));
    s.client.close();
}

void TestNav2Goals::detectionCancelsLongGoalAtOnce()
{
    // Real time: the first goal would run for many minutes, and holds its own connection on the
    // robot all the while. A detection then gets the old goal cancelled and the new one started
    // within 3 s: the cancel and the new plan do not queue behind the running goal.
    Robot robot(1);
    Search s(robot, *m_pre, Nav2Layout::Humble);
    QSignalSpy started(&robot.sim, &RobotSimServer::goalStarted);
    QSignalSpy ended(&robot.sim, &RobotSimServer::goalEnded);
    QSignalSpy dispatched(&s.session, &SearchSession::dispatched);
    QSignalSpy received(&robot.sim.server(), &RosbridgeServer::received);
    s.begin(query({"r24", "r23", "r17"}, 14 * kHour, 45));
    QTRY_COMPARE_WITH_TIMEOUT(started.count(), 1, 20000);
    const QString oldGoal = started.at(0).at(0).toString();
    QCOMPARE(oldGoal, RosbridgeClient::goalIdFor(s.session.planId()));
    QTest::qWait(1500); // the goal is under way, feedback flowing
    QVERIFY(ended.isEmpty());
    QCOMPARE(s.client.goalConnections(), 1);

    QElapsedTimer sinceDetection;
    sinceDetection.start();
    robot.sim.server().publish(QLatin1String(topic::detections),
                               encodeDetection({QStringLiteral("r17"), QStringLiteral("garden"), robot.sim.simulation().time()}));
    const auto cancelled = [&] {
        return std::any_of(received.begin(), received.end(), [&](const QList<QVariant> &r) {
            const auto m = r.at(1).value<RosbridgeMessage>();
            return m.op == Op::CancelActionGoal && m.id == oldGoal;
        });
    };
    QTRY_VERIFY_WITH_TIMEOUT(cancelled(), 3000); // the cancel_action_goal itself, on the main connection
    QTRY_COMPARE_WITH_TIMEOUT(ended.count(), 1, 3000);
    QCOMPARE(ended.at(0).at(0).toString(), oldGoal);
    QCOMPARE(ended.at(0).at(1).toInt(), goal_status::canceled);
    QTRY_COMPARE_WITH_TIMEOUT(started.count(), 2, 3000);
    qInfo("detection to old goal cancelled and new goal running on the robot: %lld ms (at most 3,000)",
          qint64(sinceDetection.elapsed()));
    QCOMPARE(started.at(1).at(0).toString(), RosbridgeClient::goalIdFor(s.session.planId()));
    QCOMPARE(dispatched.count(), 2);
    QVERIFY(s.session.isActive());
    QVERIFY2(s.warnings.isEmpty(), qPrintable(s.warnings.join(u'\n')));
    s.session.stop();
    QTRY_COMPARE_WITH_TIMEOUT(ended.count(), 2, 3000); // the stop cancels the second goal too
    s.client.close();
}

void TestNav2Goals::rejectedGoalEndsInRefusal()
{
    // nav2 rejects the goal: rosbridge says nothing, ever. The silence is the refusal; one replan,
    // refused again, then the search ends with a message that says why.
    Robot robot(10, RobotSimServer::GoalFault::Reject);
    Search s(robot, *m_pre, Nav2Layout::Kilted, 1, 1500);
    QSignalSpy failed(&s.session, &SearchSession::goalFailed);
    QSignalSpy finished(&s.session, &SearchSession::finished);
    s.begin(query({"r13"}, 14 * kHour, 30));
    QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 30000);
    QCOMPARE(failed.count(), 2);
    const auto report = finished.at(0).at(0).value<SearchSession::Report>();
    QCOMPARE(report.outcome, Outcome::RobotFailed);
    QVERIFY2(report.reason.contains(QStringLiteral("no feedback or result for 1.5 s")), qPrintable(report.reason));
    QVERIFY2(report.reason.contains(QStringLiteral("did not take the goal")), qPrintable(report.reason));
    QCOMPARE(report.plans, 2);
    s.client.close();
}

void TestNav2Goals::unconvertibleGoalRefusedWithText()
{
    // A Humble-layout goal to a Kilted robot: rosbridge cannot convert it and answers result
    // false with its exception's text as values, a string. The client reads it, no frame dropped.
    Robot robot(10, RobotSimServer::GoalFault::None, 0, RobotSimServer::Nav2Release::Kilted);
    Search s(robot, *m_pre, Nav2Layout::Humble, 0);
    QSignalSpy finished(&s.session, &SearchSession::finished);
    QSignalSpy results(&s.client, &RosbridgeClient::resultReceived);
    s.begin(query({"r13"}, 14 * kHour, 30));
    QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 20000);
    QCOMPARE(results.count(), 1);
    QVERIFY(!results.at(0).at(2).toBool());
    QVERIFY(results.at(0).at(3).value<QJsonValue>().isString());
    const auto report = finished.at(0).at(0).value<SearchSession::Report>();
    QCOMPARE(report.outcome, Outcome::RobotFailed);
    QVERIFY2(report.reason.contains(QStringLiteral("rosbridge could not send the goal: nav2_msgs/action/NavigateThroughPoses_Goal message requires")),
             qPrintable(report.reason));
    // And what to do about it: the robot's release takes the other layout.
    QVERIFY2(report.reason.contains(QStringLiteral("set nav2 to kilted")), qPrintable(report.reason));
    QCOMPARE(s.client.stats().malformedDropped, quint64(0));
    QVERIFY2(s.warnings.isEmpty(), qPrintable(s.warnings.join(u'\n')));
    s.client.close();
}

void TestNav2Goals::finishedRouteGoesOn()
{
    // nav2 keeps its own pace: the route is driven long before the deadline. Its success (status 4)
    // is acted on at once — the next part is planned from where the robot is — not waited out.
    // On the robot's side r13 is away today, so that no find replans the first route.
    Home away = defaultHome();
    for (Resident &r : away.residents)
        if (r.id == "r13")
            r.absent.push_back({testDate(), testDate(), "away"});
    Robot robot(300, RobotSimServer::GoalFault::None, 0, RobotSimServer::Nav2Release::Any, away);
    Search s(robot, *m_pre, Nav2Layout::Humble);
    QSignalSpy ended(&robot.sim, &RobotSimServer::goalEnded);
    QSignalSpy dispatched(&s.session, &SearchSession::dispatched);
    QSignalSpy finished(&s.session, &SearchSession::finished);
    connect(&robot.sim, &RobotSimServer::log, this, [](const QString &line) { qInfo("robot: %s", qPrintable(line)); });
    connect(&s.session, &SearchSession::log, this, [](LogLevel, const QString &line) { qInfo("session: %s", qPrintable(line)); });
    s.session.start(query({"r13"}, 14 * kHour, 45));
    std::vector<RegionIndex> searchedFirst; // the first route's searches
    for (const Visit &v : s.session.plan()->visits)
        if (v.searchStart)
            searchedFirst.push_back(v.region);
    s.client.open();
    QTRY_VERIFY_WITH_TIMEOUT(!ended.isEmpty(), 60000);
    QCOMPARE(ended.at(0).at(1).toInt(), goal_status::succeeded);
    QTRY_VERIFY_WITH_TIMEOUT(dispatched.count() >= 2 || !finished.isEmpty(), 5000);
    if (!finished.isEmpty()) {
        const auto report = finished.at(0).at(0).value<SearchSession::Report>();
        QVERIFY(report.outcome == Outcome::RouteCompleted || report.outcome == Outcome::DeadlinePassed
                || report.outcome == Outcome::EveryoneFound);
    } else {
        QVERIFY(s.session.plan()->query.start > 14 * kHour); // planned from the robot's clock
        // The next part knows the route's searches, all of them done (negative information).
        const LookMemory &looks = s.session.looks();
        for (RegionIndex r : searchedFirst)
            QVERIFY2(looks.lastLook(r) > 14 * kHour, m_pre->floor().regionId(r).c_str());
    }
    s.session.stop();
    s.client.close();
}

void TestNav2Goals::noGoalWithoutPoses()
{
    // A plan that only rests has nowhere to drive: no goal goes out, and the running goal is
    // cancelled instead (the robot waits).
    Robot robot(1);
    RosbridgeClient client;
    client.setSettings(robot.link(Nav2Layout::Humble));
    QSignalSpy started(&robot.sim, &RobotSimServer::goalStarted);
    QSignalSpy ended(&robot.sim, &RobotSimServer::goalEnded);
    Planner planner(*m_pre);
    const Plan moving = planner.plan(query({"r13"}, 14 * kHour, 30));
    Plan resting = moving;
    for (PlannedAction &a : resting.actions) {
        a.kind = ActionKind::Rest;
        a.region = resting.from;
        a.to = -1;
        a.phase = 0;
        a.length = 1;
    }
    const PlanDispatch first = PlanDispatch::build(moving, m_pre->floor(), QStringLiteral("m1"), Nav2Layout::Humble, 1.8);
    const PlanDispatch second = PlanDispatch::build(resting, m_pre->floor(), QStringLiteral("m2"), Nav2Layout::Humble, 1.8);
    QVERIFY(!first.goal.isEmpty());
    QVERIFY(second.goal.isEmpty());
    QVERIFY(second.goalPoses.empty());
    client.dispatch(first.plan, first.path, first.goal);
    client.open();
    QTRY_COMPARE_WITH_TIMEOUT(started.count(), 1, 20000);
    client.dispatch(second.plan, second.path, second.goal);
    QTRY_COMPARE_WITH_TIMEOUT(ended.count(), 1, 3000);
    QCOMPARE(ended.at(0).at(1).toInt(), goal_status::canceled);
    QTest::qWait(500);
    QCOMPARE(started.count(), 1);
    QVERIFY(client.currentGoal().isEmpty());
    client.close();
}

void TestNav2Goals::connectionErrorsSayWhat_data()
{
    QTest::addColumn<QString>("url");
    QTest::addColumn<int>("kind");
    QTest::addColumn<QString>("text");
    QTest::newRow("refused") << QStringLiteral("ws://127.0.0.1:%1").arg(freePort()) << int(LinkFailure::Kind::Refused)
                             << "connection refused by 127.0.0.1:";
    QTest::newRow("host not found") << "ws://no-such-robot.invalid:9090" << int(LinkFailure::Kind::HostNotFound)
                                    << "host not found: no-such-robot.invalid";
    QTest::newRow("TLS to a plain server") << "tls" << int(LinkFailure::Kind::Tls) << "TLS: ";
}

void TestNav2Goals::connectionErrorsSayWhat()
{
    QFETCH(QString, url);
    QFETCH(int, kind);
    QFETCH(QString, text);
    // A plain HTTP server where the robot should speak TLS: the handshake fails.
    QTcpServer plain;
    if (url == u"tls") {
        plain.listen(QHostAddress::LocalHost, 0);
        connect(&plain, &QTcpServer::newConnection, this, [&plain] {
            while (QTcpSocket *s = plain.nextPendingConnection())
                s->write("HTTP/1.1 400 Bad Request\r\nContent-Length: 0\r\n\r\n");
        });
        url = QStringLiteral("wss://127.0.0.1:%1").arg(plain.serverPort());
    }
    RosbridgeClient client;
    RosbridgeClient::Settings s;
    s.url = QUrl(url);
    s.firstRetryMs = 60000; // one attempt is enough to read
    s.connectTimeoutMs = 20000;
    client.setSettings(s);
    QSignalSpy states(&client, &RosbridgeClient::stateChanged);
    client.open();
    QTRY_VERIFY_WITH_TIMEOUT(client.lastFailure().kind != LinkFailure::Kind::None, 25000);
    QVERIFY2(client.lastError().contains(text), qPrintable(client.lastError()));
    QCOMPARE(int(client.lastFailure().kind), kind);
    QVERIFY2(!client.lastError().contains(QStringLiteral("code 1000")), qPrintable(client.lastError()));
    client.close();
}

QTEST_GUILESS_MAIN(TestNav2Goals)
#include "tst_nav2goals.moc"
