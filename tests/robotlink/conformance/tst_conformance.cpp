// Every frame the app sends, checked against the ROS 2 interface definitions it claims (kept as
// test data with where they came from: tests/data/ros2-interfaces/SOURCES.md): std_msgs/String,
// nav_msgs/Path with its PoseStamped, the NavigateThroughPoses goal in the Humble/Jazzy and the
// Kilted layout — field names, JSON types, integer sec/nanosec, no goal without poses; a lift ride's
// rmf_lift_msgs requests, nav2's LoadMap call and /initialpose. And the frames robot-sim sends back
// (pose, feedback, result, lift states) against the same definitions per release.

#include "../linktesthelpers.h"
#include "../ros2interfaces.h"

#include "robotlink/plandispatch.h"
#include "robotlink/robotsimserver.h"
#include "robotlink/rosbridgeclient.h"
#include "robotlink/searchsession.h"

#include "document/homefile.h"
#include "planning/planner.h"

#include <QJsonDocument>
#include <QSignalSpy>
#include <QTcpServer>
#include <QTest>
#include <QWebSocket>
#include <QWebSocketServer>

#include <memory>

using namespace musb;
using namespace musb::robot;
using namespace musb::test;

namespace {

QString interfaces()
{
    return QStringLiteral(MUSB_TEST_DATA "/ros2-interfaces");
}

/// Loopback WebSocket server that keeps every text frame of every connection, and can talk back.
class Recorder final : public QObject
{
public:
    Recorder()
        : m_server(QStringLiteral("recorder"), QWebSocketServer::NonSecureMode)
    {
        m_server.listen(QHostAddress::LocalHost, 0);
        connect(&m_server, &QWebSocketServer::newConnection, this, [this] {
            while (QWebSocket *s = m_server.nextPendingConnection()) {
                s->setParent(this);
                sockets.append(s);
                connect(s, &QWebSocket::textMessageReceived, this, [this](const QString &t) { frames.append(t.toUtf8()); });
            }
        });
    }
    QUrl url() const { return QUrl(QStringLiteral("ws://127.0.0.1:%1").arg(m_server.serverPort())); }
    int count(const char *op) const
    {
        int n = 0;
        for (const QByteArray &f : frames)
            n += QJsonDocument::fromJson(f).object().value(QLatin1String("op")).toString() == QLatin1String(op);
        return n;
    }

    QList<QByteArray> frames;
    QList<QWebSocket *> sockets;

private:
    QWebSocketServer m_server;
};

} // namespace

class TestConformance : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void checkerCatchesFaults_data();
    void checkerCatchesFaults();
    void everyFrameTheAppSends_data();
    void everyFrameTheAppSends();
    void robotSimFramesConform_data();
    void robotSimFramesConform();
    void aLiftRideConforms();
    void robotSimLiftStatesConform();

private:
    /// Checks one frame the app sent; the topics' types come from the advertisements seen so far.
    QStringList checkAppFrame(const QByteArray &frame, Ros2Interfaces &defs, QHash<QString, QString> &advertised);
    std::unique_ptr<Precomputation> m_pre;
};

void TestConformance::initTestCase()
{
    m_pre = std::make_unique<Precomputation>(defaultHome(), testDate());
}

void TestConformance::checkerCatchesFaults_data()
{
    QTest::addColumn<QByteArray>("msg");
    QTest::addColumn<QString>("type");
    QTest::addColumn<QString>("fault");
    const QByteArray pose = R"("pose":{"position":{"x":1,"y":2,"z":0},"orientation":{"x":0,"y":0,"z":0,"w":1}})";
    QTest::newRow("good") << QByteArray(R"({"header":{"stamp":{"sec":1,"nanosec":5},"frame_id":"map"},)" + pose + "}")
                          << "geometry_msgs/msg/PoseStamped" << "";
    QTest::newRow("float sec") << QByteArray(R"({"header":{"stamp":{"sec":1.5,"nanosec":0},"frame_id":"map"},)" + pose + "}")
                               << "geometry_msgs/msg/PoseStamped" << "msg.header.stamp.sec must be a JSON integer";
    QTest::newRow("negative nanosec") << QByteArray(R"({"header":{"stamp":{"sec":1,"nanosec":-1}},)" + pose + "}")
                                      << "geometry_msgs/msg/PoseStamped" << "out of range for uint32";
    QTest::newRow("unknown field") << QByteArray(R"({"header":{"frame":"map"}})") << "geometry_msgs/msg/PoseStamped"
                                   << "msg.header.frame is not a field of std_msgs/Header";
    QTest::newRow("string for number") << QByteArray(R"({"pose":{"position":{"x":"1"}}})") << "geometry_msgs/msg/PoseStamped"
                                       << "msg.pose.position.x must be a finite number";
    QTest::newRow("covariance of 35") << QByteArray(R"({"pose":{"covariance":[)" + QByteArray("0,").repeated(34) + "0]}}")
                                      << "geometry_msgs/msg/PoseWithCovarianceStamped" << "must have 36 elements, not 35";
    QTest::newRow("data not a string") << QByteArray(R"({"data":{}})") << "std_msgs/msg/String" << "msg.data must be a string";
    QTest::newRow("kilted goal as humble") << QByteArray(R"({"poses":{"header":{},"goals":[]}})")
                                           << "nav2_msgs/action/NavigateThroughPoses#goal" << "msg.poses must be a list";
}

void TestConformance::checkerCatchesFaults()
{
    // The checker must be able to fail, or the test below proves nothing.
    QFETCH(QByteArray, msg);
    QFETCH(QString, type);
    QFETCH(QString, fault);
    Ros2Interfaces defs(interfaces(), QStringLiteral("humble"));
    const QStringList faults = defs.check(QJsonDocument::fromJson(msg).object(), type);
    if (fault.isEmpty()) {
        QVERIFY2(faults.isEmpty(), qPrintable(faults.join(u'\n')));
    } else {
        QVERIFY2(faults.join(u'\n').contains(fault), qPrintable(faults.join(u'\n')));
    }
    QCOMPARE(test::nonIntegerStamps(R"({"stamp":{"sec":1.0,"nanosec":0}})").size(), 1);
    QCOMPARE(test::nonIntegerStamps(R"({"stamp":{"sec":1700000000,"nanosec":999999999}})").size(), 0);
}

QStringList TestConformance::checkAppFrame(const QByteArray &frame, Ros2Interfaces &defs, QHash<QString, QString> &advertised)
{
    QStringList faults = test::nonIntegerStamps(frame);
    const QJsonObject o = QJsonDocument::fromJson(frame).object();
    const QString op = o.value(QLatin1String("op")).toString();
    const auto need = [&](const char *key, bool (QJsonValue::*is)() const, const char *what) {
        if (!(o.value(QLatin1String(key)).*is)())
            faults << QStringLiteral("%1: %2 must be %3").arg(op, QLatin1String(key), QLatin1String(what));
    };
    if (op == u"advertise" || op == u"subscribe") {
        need("topic", &QJsonValue::isString, "a string");
        need("type", &QJsonValue::isString, "a string");
        const QString type = o.value(QLatin1String("type")).toString();
        QString error;
        if (defs.fields(type, &error).isEmpty())
            faults << QStringLiteral("%1 of %2: %3").arg(op, o.value(QLatin1String("topic")).toString(), error);
        if (!type.contains(QLatin1String("/msg/")))
            faults << QStringLiteral("%1: %2 is not a ROS 2 type name (pkg/msg/Name)").arg(op, type);
        if (op == u"advertise")
            advertised.insert(o.value(QLatin1String("topic")).toString(), type);
    } else if (op == u"publish") {
        const QString topic = o.value(QLatin1String("topic")).toString();
        if (!advertised.contains(topic))
            faults << QStringLiteral("publish on %1 before advertising it").arg(topic);
        else
            faults << defs.check(o.value(QLatin1String("msg")), advertised.value(topic), QStringLiteral("publish %1: msg").arg(topic));
    } else if (op == u"send_action_goal") {
        need("id", &QJsonValue::isString, "a string");
        need("feedback", &QJsonValue::isBool, "a boolean");
        if (o.value(QLatin1String("action")).toString() != u"/navigate_through_poses")
            faults << QStringLiteral("send_action_goal: action %1").arg(o.value(QLatin1String("action")).toString());
        if (o.value(QLatin1String("action_type")).toString() != u"nav2_msgs/action/NavigateThroughPoses")
            faults << QStringLiteral("send_action_goal: action_type %1").arg(o.value(QLatin1String("action_type")).toString());
        const QJsonObject args = o.value(QLatin1String("args")).toObject();
        faults << defs.check(args, QStringLiteral("nav2_msgs/action/NavigateThroughPoses#goal"), QStringLiteral("send_action_goal: args"));
        const QJsonValue poses = args.value(QLatin1String("poses"));
        const QJsonArray list = poses.isObject() ? poses.toObject().value(QLatin1String("goals")).toArray() : poses.toArray();
        if (list.isEmpty())
            faults << QStringLiteral("send_action_goal %1 has no poses").arg(o.value(QLatin1String("id")).toString());
    } else if (op == u"call_service") {
        // SPEC §14: nav2's map switch after a ride.
        if (o.value(QLatin1String("service")).toString() != u"/map_server/load_map")
            faults << QStringLiteral("call_service: service %1").arg(o.value(QLatin1String("service")).toString());
        if (o.value(QLatin1String("type")).toString() != u"nav2_msgs/srv/LoadMap")
            faults << QStringLiteral("call_service: type %1").arg(o.value(QLatin1String("type")).toString());
        faults << defs.check(o.value(QLatin1String("args")), QStringLiteral("nav2_msgs/srv/LoadMap#request"), QStringLiteral("call_service: args"));
    } else if (op == u"cancel_action_goal") {
        need("id", &QJsonValue::isString, "a string");
        need("action", &QJsonValue::isString, "a string");
    } else if (op != u"unsubscribe" && op != u"unadvertise") {
        faults << QStringLiteral("the app sent op %1").arg(op);
    }
    return faults;
}

void TestConformance::everyFrameTheAppSends_data()
{
    QTest::addColumn<int>("layout");
    QTest::addColumn<QString>("release");
    QTest::newRow("Humble layout, Humble") << int(Nav2Layout::Humble) << "humble";
    QTest::newRow("Humble layout, Jazzy") << int(Nav2Layout::Humble) << "jazzy";
    QTest::newRow("Kilted layout, Kilted") << int(Nav2Layout::Kilted) << "kilted";
    QTest::newRow("nav2 off") << int(Nav2Layout::Off) << "humble";
}

void TestConformance::everyFrameTheAppSends()
{
    // A whole search: connect, dispatch, a detection, the replan (cancel, new plan, new goal), stop.
    QFETCH(int, layout);
    QFETCH(QString, release);
    Recorder robot;
    RosbridgeClient client;
    RosbridgeClient::Settings s;
    s.url = robot.url();
    s.nav2 = Nav2Layout(layout);
    s.goalSilenceMs = 600000; // the recorder says nothing about the goal: no refusal meanwhile
    client.setSettings(s);
    SearchSession session(*m_pre, client);
    SearchSession::Options o;
    o.nav2 = Nav2Layout(layout);
    session.setOptions(o);
    QSignalSpy dispatched(&session, &SearchSession::dispatched);
    session.start(query({"r24", "r23", "r17"}, 14 * kHour, 45));
    client.open();
    const bool nav2 = Nav2Layout(layout) != Nav2Layout::Off;
    QTRY_VERIFY_WITH_TIMEOUT(robot.count("publish") >= 2 && (!nav2 || robot.count("send_action_goal") == 1), 20000);
    // The robot sees r17 in the garden: a find, so a replan.
    const QByteArray detection = toFrame(makePublish(QLatin1String(topic::detections),
                                                     encodeDetection({QStringLiteral("r17"), QStringLiteral("garden"), 14 * kHour + 60})));
    robot.sockets.first()->sendTextMessage(QString::fromUtf8(detection));
    QTRY_COMPARE_WITH_TIMEOUT(dispatched.count(), 2, 20000);
    QTRY_VERIFY_WITH_TIMEOUT(!nav2 || robot.count("send_action_goal") == 2, 20000);
    session.stop();
    QTRY_VERIFY_WITH_TIMEOUT(robot.count("publish") >= 6, 20000); // two plans, two paths, two cancels
    if (nav2)
        QTRY_COMPARE_WITH_TIMEOUT(robot.count("cancel_action_goal"), 2, 20000);
    // Every goal on a connection of its own: one main connection and one per goal.
    QCOMPARE(robot.sockets.size(), nav2 ? 3 : 1);

    Ros2Interfaces defs(interfaces(), release);
    QHash<QString, QString> advertised;
    QStringList faults;
    for (const QByteArray &frame : robot.frames)
        faults << checkAppFrame(frame, defs, advertised);
    QVERIFY2(faults.isEmpty(), qPrintable(faults.join(u'\n')));
    QVERIFY(robot.frames.size() >= 12);
    client.close();
}

void TestConformance::robotSimFramesConform_data()
{
    QTest::addColumn<QString>("release");
    QTest::addColumn<int>("layout");
    QTest::newRow("humble") << "humble" << int(Nav2Layout::Humble);
    QTest::newRow("jazzy") << "jazzy" << int(Nav2Layout::Humble);
    QTest::newRow("kilted") << "kilted" << int(Nav2Layout::Kilted);
}

void TestConformance::robotSimFramesConform()
{
    // What robot-sim sends back is what rosbridge and that nav2 release would: the pose as
    // PoseWithCovarianceStamped, the feedback and the result as NavigateThroughPoses has them.
    QFETCH(QString, release);
    QFETCH(int, layout);
    QTcpServer probe;
    probe.listen(QHostAddress::LocalHost, 0);
    const quint16 port = probe.serverPort();
    probe.close();
    RobotSimServer sim(defaultHome());
    RobotSimServer::Options o;
    o.server.port = port;
    o.speedup = 30;
    o.date = testDate();
    o.nav2 = *parseNav2Release(release);
    QVERIFY(sim.start(o));

    QWebSocket main;
    QWebSocket goal;
    QList<QByteArray> frames;
    for (QWebSocket *ws : {&main, &goal})
        connect(ws, &QWebSocket::textMessageReceived, this, [&frames](const QString &t) { frames.append(t.toUtf8()); });
    main.open(QUrl(QStringLiteral("ws://127.0.0.1:%1").arg(port)));
    goal.open(QUrl(QStringLiteral("ws://127.0.0.1:%1").arg(port)));
    QTRY_VERIFY_WITH_TIMEOUT(main.state() == QAbstractSocket::ConnectedState && goal.state() == QAbstractSocket::ConnectedState, 20000);
    main.sendTextMessage(QString::fromUtf8(toFrame(makeSubscribe(QLatin1String(topic::pose)))));
    Planner planner(*m_pre);
    const PlanDispatch d = PlanDispatch::build(planner.plan(query({"r13"}, 14 * kHour, 20)), m_pre->floor(),
                                               QStringLiteral("c"), Nav2Layout(layout), 1.8);
    QVERIFY(!d.goal.isEmpty());
    goal.sendTextMessage(QString::fromUtf8(toFrame(makeSendActionGoal(QStringLiteral("g1"), d.goal))));
    const auto has = [&frames](const char *op) {
        return std::any_of(frames.begin(), frames.end(), [op](const QByteArray &f) {
            return QJsonDocument::fromJson(f).object().value(QLatin1String("op")).toString() == QLatin1String(op);
        });
    };
    QTRY_VERIFY_WITH_TIMEOUT(has("action_feedback") && has("publish"), 20000);
    main.sendTextMessage(QString::fromUtf8(toFrame(makeCancelActionGoal(QStringLiteral("g1")))));
    QTRY_VERIFY_WITH_TIMEOUT(has("action_result"), 20000);

    Ros2Interfaces defs(interfaces(), release);
    QStringList faults;
    for (const QByteArray &frame : frames) {
        faults << test::nonIntegerStamps(frame);
        const QJsonObject f = QJsonDocument::fromJson(frame).object();
        const QString op = f.value(QLatin1String("op")).toString();
        if (op == u"publish" && f.value(QLatin1String("topic")).toString() == QLatin1String(topic::pose))
            faults << defs.check(f.value(QLatin1String("msg")), QStringLiteral("geometry_msgs/msg/PoseWithCovarianceStamped"), QStringLiteral("pose"));
        else if (op == u"action_feedback")
            faults << defs.check(f.value(QLatin1String("values")), QStringLiteral("nav2_msgs/action/NavigateThroughPoses#feedback"), QStringLiteral("feedback"));
        else if (op == u"action_result") {
            // rosbridge's _success: status, result true, values the GetResult response's result.
            QCOMPARE(f.value(QLatin1String("status")).toInt(), goal_status::canceled);
            QCOMPARE(f.value(QLatin1String("result")).toBool(), true);
            QCOMPARE(f.value(QLatin1String("id")).toString(), QStringLiteral("g1"));
            faults << defs.check(f.value(QLatin1String("values")), QStringLiteral("nav2_msgs/action/NavigateThroughPoses#result"), QStringLiteral("result"));
            const QJsonObject values = f.value(QLatin1String("values")).toObject();
            QCOMPARE(values.contains(QLatin1String("result")), release == u"humble");
            QCOMPARE(values.contains(QLatin1String("error_code")), release != u"humble");
            QCOMPARE(values.contains(QLatin1String("waypoint_statuses")), release == u"kilted");
        }
    }
    QVERIFY2(faults.isEmpty(), qPrintable(faults.join(u'\n')));
}

void TestConformance::aLiftRideConforms()
{
    // A building's search through one ride, the lift played by the test: every frame the app
    // sends — the leg, the lift requests, the map's call_service, /initialpose, the end of the
    // session, the next leg — against rmf_lift_msgs' and nav2's definitions.
    const Home home = buildingWithMaps();
    const Precomputation pre(home, buildingDate());
    Recorder robot;
    RosbridgeClient client;
    RosbridgeClient::Settings s;
    s.url = robot.url();
    s.nav2 = Nav2Layout::Humble;
    s.goalSilenceMs = 600000;
    s.lifts = true;
    client.setSettings(s);
    SearchSession session(pre, client);
    SearchSession::Options o;
    o.nav2 = Nav2Layout::Humble;
    session.setOptions(o);
    QSignalSpy dispatched(&session, &SearchSession::dispatched);
    session.start(upstairsQuery());
    client.open();
    const auto published = [&robot](const QString &topicName) {
        QList<QJsonObject> msgs;
        for (const QByteArray &f : robot.frames) {
            const QJsonObject o = QJsonDocument::fromJson(f).object();
            if (o.value(QLatin1String("op")).toString() == u"publish" && o.value(QLatin1String("topic")).toString() == topicName)
                msgs << o.value(QLatin1String("msg")).toObject();
        }
        return msgs;
    };
    const auto say = [&robot](const RosbridgeMessage &m) { robot.sockets.first()->sendTextMessage(QString::fromUtf8(toFrame(m))); };
    QTRY_VERIFY_WITH_TIMEOUT(!published(QStringLiteral("/musb/plan")).isEmpty(), 20000);
    const QJsonObject plan = QJsonDocument::fromJson(published(QStringLiteral("/musb/plan")).first().value(QLatin1String("data")).toString().toUtf8()).object();
    const QJsonObject leg = plan.value(QLatin1String("leg")).toObject();
    QVERIFY2(!leg.isEmpty(), "a building's plan goes a leg at a time");
    const QString lift = leg.value(QLatin1String("lift")).toString();
    const QString from = leg.value(QLatin1String("level")).toString(), to = leg.value(QLatin1String("to_level")).toString();
    // The leg done at the lift's door: the app calls the lift.
    say(makePublish(QLatin1String(topic::status), encodeStatus({plan.value(QLatin1String("plan_id")).toString(), 5, PlanStatus::State::Done})));
    QTRY_VERIFY_WITH_TIMEOUT(!published(QStringLiteral("/lift_requests")).isEmpty(), 20000);
    const QJsonObject call = published(QStringLiteral("/lift_requests")).first();
    QCOMPARE(call.value(QLatin1String("lift_name")).toString(), lift);
    QCOMPARE(call.value(QLatin1String("destination_floor")).toString(), from);
    QCOMPARE(call.value(QLatin1String("request_type")).toInt(), lift::requestAgvMode);
    const QString sessionId = call.value(QLatin1String("session_id")).toString();
    const auto state = [&](const QString &floor, double t) {
        LiftState st;
        st.liftTime = 1.7e9 + t;
        st.liftName = lift;
        st.availableFloors = {from, to};
        st.currentFloor = floor;
        st.destinationFloor = floor;
        st.doorState = lift::doorOpen;
        st.sessionId = sessionId;
        say(makePublish(QStringLiteral("/lift_states"), encodeLiftState(st)));
    };
    state(from, 0);
    state(from, 20); // the door open long enough: the robot is in, the app asks for its floor
    QTRY_VERIFY_WITH_TIMEOUT(published(QStringLiteral("/lift_requests")).last().value(QLatin1String("destination_floor")).toString() == to, 20000);
    state(to, 40);
    QTRY_VERIFY_WITH_TIMEOUT(robot.count("call_service") == 1, 20000);
    QString callId;
    for (const QByteArray &f : robot.frames)
        if (QJsonDocument::fromJson(f).object().value(QLatin1String("op")).toString() == u"call_service")
            callId = QJsonDocument::fromJson(f).object().value(QLatin1String("id")).toString();
    say(makeServiceResponse(QLatin1String(topic::loadMap), true,
                            QJsonObject{{QStringLiteral("map"), QJsonObject()}, {QStringLiteral("result"), 0}}, callId));
    QTRY_VERIFY_WITH_TIMEOUT(!published(QStringLiteral("/initialpose")).isEmpty(), 20000);
    QTRY_COMPARE_WITH_TIMEOUT(dispatched.count(), 2, 20000); // the next leg, planned on arrival
    QTRY_VERIFY_WITH_TIMEOUT(published(QStringLiteral("/lift_requests")).last().value(QLatin1String("request_type")).toInt()
                                 == lift::requestEndSession, 20000);
    session.stop();
    QTRY_VERIFY_WITH_TIMEOUT(robot.count("publish") >= 8, 20000);

    Ros2Interfaces defs(interfaces(), QStringLiteral("humble"));
    QHash<QString, QString> advertised;
    QStringList faults;
    for (const QByteArray &frame : robot.frames)
        faults << checkAppFrame(frame, defs, advertised);
    QVERIFY2(faults.isEmpty(), qPrintable(faults.join(u'\n')));
    QCOMPARE(advertised.value(QStringLiteral("/lift_requests")), QStringLiteral("rmf_lift_msgs/msg/LiftRequest"));
    QCOMPARE(advertised.value(QStringLiteral("/initialpose")), QStringLiteral("geometry_msgs/msg/PoseWithCovarianceStamped"));
    client.close();
}

void TestConformance::robotSimLiftStatesConform()
{
    // robot-sim's lifts publish LiftState as a lift adapter does, and answer a request.
    RobotSimServer sim(buildingWithMaps());
    RobotSimServer::Options o;
    o.server.port = freePort();
    o.speedup = 30;
    o.date = buildingDate();
    QVERIFY(sim.start(o));
    QWebSocket ws;
    QList<QByteArray> frames;
    connect(&ws, &QWebSocket::textMessageReceived, this, [&frames](const QString &t) { frames.append(t.toUtf8()); });
    ws.open(QUrl(QStringLiteral("ws://127.0.0.1:%1").arg(o.server.port)));
    QTRY_VERIFY_WITH_TIMEOUT(ws.state() == QAbstractSocket::ConnectedState, 20000);
    ws.sendTextMessage(QString::fromUtf8(toFrame(makeSubscribe(QStringLiteral("/lift_states")))));
    ws.sendTextMessage(QString::fromUtf8(toFrame(makeAdvertise(QStringLiteral("/lift_requests")))));
    const LiftRequest r{QStringLiteral("lift-a"), 0, QStringLiteral("conformance"), lift::requestAgvMode, QStringLiteral("L1"), lift::doorOpen};
    ws.sendTextMessage(QString::fromUtf8(toFrame(makePublish(QStringLiteral("/lift_requests"), encodeLiftRequest(r)))));
    const auto states = [&frames] {
        QList<QJsonObject> list;
        for (const QByteArray &f : frames) {
            const QJsonObject o = QJsonDocument::fromJson(f).object();
            if (o.value(QLatin1String("topic")).toString() == u"/lift_states")
                list << o.value(QLatin1String("msg")).toObject();
        }
        return list;
    };
    // One list to search: begin() and end() of two calls' lists would walk between two buffers.
    const auto answered = [&states] {
        const QList<QJsonObject> list = states();
        return std::any_of(list.begin(), list.end(), [](const QJsonObject &s) {
            return s.value(QLatin1String("session_id")).toString() == u"conformance";
        });
    };
    QTRY_VERIFY_WITH_TIMEOUT(answered(), 20000);
    Ros2Interfaces defs(interfaces(), QStringLiteral("humble"));
    QStringList faults;
    for (const QByteArray &frame : frames)
        faults << test::nonIntegerStamps(frame);
    for (const QJsonObject &st : states())
        faults << defs.check(st, QStringLiteral("rmf_lift_msgs/msg/LiftState"), QStringLiteral("lift state"));
    QVERIFY2(faults.isEmpty(), qPrintable(faults.join(u'\n')));
    QVERIFY(states().size() >= 2); // both lifts
}

QTEST_GUILESS_MAIN(TestConformance)
#include "tst_conformance.moc"
