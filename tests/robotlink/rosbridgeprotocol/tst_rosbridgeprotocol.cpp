// The rosbridge frames and ops between client and server on loopback sockets, as rosbridge has them.

#include "robotlink/rosbridgeclient.h"
#include "robotlink/rosbridgeserver.h"

#include "../rosbridgetesthelpers.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QSignalSpy>
#include <QTest>
#include <QWebSocket>

#include <algorithm>

using namespace musb::robot;
using State = RosbridgeClient::State;
using musb::test::anyPort;
using musb::test::settingsFor;

namespace {

/// Opens client to server; true once both ends hold the link.
bool linkUp(RosbridgeClient &client, const RosbridgeServer &server)
{
    client.setSettings(settingsFor(server.port()));
    client.open();
    return QTest::qWaitFor([&] { return client.state() == State::Ready && server.clientCount() == 1; }, 40000);
}

/// Opens a bare socket to server, as a client that is not ours would; true once it is connected.
bool rawUp(QWebSocket &raw, const RosbridgeServer &server)
{
    raw.open(QUrl(QStringLiteral("ws://127.0.0.1:%1").arg(server.port())));
    return QTest::qWaitFor([&] { return raw.state() == QAbstractSocket::ConnectedState; }, 20000);
}

} // namespace

/// Malformed and oversized frames both ways, status ops, services, throttle_rate, unsubscribe by
/// id, a goal holding its connection.
class TestRosbridgeProtocol : public QObject
{
    Q_OBJECT

private slots:
    void malformedFromClient_data();
    void malformedFromClient();
    void oversizeFromClient();
    void oversizeAlwaysReads1009();
    void malformedFromServer();
    void oversizeFromServer();
    void statusOpsOff();
    void callService();
    void throttleRate();
    void unsubscribeById();
    void goalHoldsItsConnection_data();
    void goalHoldsItsConnection();
};

void TestRosbridgeProtocol::malformedFromClient_data()
{
    QTest::addColumn<QByteArray>("frame");
    QTest::addColumn<QString>("error");
    QTest::newRow("not JSON") << QByteArray("{\"op\":") << "not JSON";
    QTest::newRow("unknown op") << QByteArray(R"({"op":"teleport","to":"/reset"})") << "unknown op";
    QTest::newRow("unknown topic") << QByteArray(R"({"op":"publish","topic":"/cmd_vel","msg":{}})") << "unknown topic /cmd_vel";
    QTest::newRow("wrong type") << QByteArray(R"({"op":"publish","topic":"/musb/plan","msg":{"data":42}})") << "msg.data must be a string";
    QTest::newRow("robot's topic") << QByteArray(R"({"op":"publish","topic":"/amcl_pose","msg":{"pose":{"pose":{"position":{"x":0,"y":0}}}}})")
                                   << "/amcl_pose is published by the robot";
    QTest::newRow("robot's op") << QByteArray(R"({"op":"action_result","id":"g","action":"/navigate_through_poses","status":4,"result":true})")
                                << "the robot's action and service servers send these";
}

void TestRosbridgeProtocol::malformedFromClient()
{
    QFETCH(QByteArray, frame);
    QFETCH(QString, error);
    RosbridgeServer server;
    RosbridgeServer::Options o = anyPort();
    o.statusOps = true; // robot-sim --status-ops; ROS 2's rosbridge only logs them (see statusOpsOff)
    QVERIFY(server.listen(o));
    QWebSocket raw;
    QSignalSpy replies(&raw, &QWebSocket::textMessageReceived);
    QVERIFY(rawUp(raw, server));
    raw.sendTextMessage(QString::fromUtf8(frame));
    QTRY_COMPARE_WITH_TIMEOUT(replies.count(), 1, 20000);
    const ParseResult status = parseRosbridgeFrame(replies.at(0).at(0).toString().toUtf8());
    QVERIFY2(status.ok(), qPrintable(status.error));
    QCOMPARE(status.message->op, Op::Status);
    QCOMPARE(status.message->level, QStringLiteral("error"));
    QVERIFY2(status.message->text.contains(error), qPrintable(status.message->text));
    // The connection stays up and still works.
    raw.sendTextMessage(QString::fromUtf8(toFrame(makeSubscribe(QLatin1String(topic::status)))));
    QTest::qWait(50);
    server.publish(QLatin1String(topic::status), encodeStatus({QStringLiteral("p"), 1, PlanStatus::State::Running}));
    QTRY_COMPARE_WITH_TIMEOUT(replies.count(), 2, 20000);
    QCOMPARE(raw.state(), QAbstractSocket::ConnectedState);
    QCOMPARE(server.clientCount(), 1);
}

void TestRosbridgeProtocol::oversizeFromClient()
{
    // Over 1 MiB: that connection is closed with 1009; the other client is served on.
    RosbridgeServer server;
    QVERIFY(server.listen(anyPort()));
    QWebSocket big;
    QWebSocket other;
    const QUrl url(QStringLiteral("ws://127.0.0.1:%1").arg(server.port()));
    big.open(url);
    other.open(url);
    QTRY_COMPARE_WITH_TIMEOUT(server.clientCount(), 2, 20000);
    QTRY_COMPARE_WITH_TIMEOUT(big.state(), QAbstractSocket::ConnectedState, 20000);
    QTRY_COMPARE_WITH_TIMEOUT(other.state(), QAbstractSocket::ConnectedState, 20000);
    QSignalSpy otherMessages(&other, &QWebSocket::textMessageReceived);
    other.sendTextMessage(QString::fromUtf8(toFrame(makeSubscribe(QLatin1String(topic::status)))));

    const QString huge = QStringLiteral(R"({"op":"status","level":"info","msg":"%1"})").arg(QString(int(kMaxFrameBytes), u'x'));
    big.sendTextMessage(huge);
    QTRY_COMPARE_WITH_TIMEOUT(big.state(), QAbstractSocket::UnconnectedState, 40000);
    QCOMPARE(big.closeCode(), QWebSocketProtocol::CloseCodeTooMuchData);
    QTRY_COMPARE_WITH_TIMEOUT(server.clientCount(), 1, 20000);
    server.publish(QLatin1String(topic::status), encodeStatus({QStringLiteral("p"), 2, PlanStatus::State::Done}));
    QTRY_COMPARE_WITH_TIMEOUT(otherMessages.count(), 1, 20000);
    QCOMPARE(other.state(), QAbstractSocket::ConnectedState);
}

void TestRosbridgeProtocol::malformedFromServer()
{
    RosbridgeServer server;
    QVERIFY(server.listen(anyPort()));
    RosbridgeClient client;
    QSignalSpy logs(&client, &RosbridgeClient::log);
    QSignalSpy detections(&client, &RosbridgeClient::detectionReceived);
    QSignalSpy states(&client, &RosbridgeClient::stateChanged);
    QVERIFY(linkUp(client, server));
    states.clear();

    const QList<QByteArray> bad = {
        "not json at all",
        R"({"op":"fragment","id":"f","data":"x","num":0,"total":2})",
        R"({"op":"publish","topic":"/tf","msg":{}})",
        R"({"op":"publish","topic":"/musb/detections","msg":{"data":"{\"resident\":7}"}})",
        R"({"op":"publish","topic":"/amcl_pose","msg":{"pose":{"pose":{"position":{"x":[1],"y":0}}}}})",
        R"({"op":"subscribe","topic":"/amcl_pose"})", // an op the app does not serve
    };
    for (const QByteArray &frame : bad)
        server.broadcastRaw(frame);
    server.broadcastRaw(toFrame(makePublish(QLatin1String(topic::detections),
                                            encodeDetection({QStringLiteral("r2"), QStringLiteral("dining"), 7200}))));
    QTRY_COMPARE_WITH_TIMEOUT(detections.count(), 1, 20000);
    QCOMPARE(client.stats().malformedDropped, quint64(bad.size()));
    int warnings = 0;
    for (const QList<QVariant> &l : logs)
        warnings += l.at(0).value<LogLevel>() == LogLevel::Warning && l.at(1).toString().startsWith(QStringLiteral("dropped")) ? 1 : 0;
    QCOMPARE(warnings, bad.size());
    QCOMPARE(states.count(), 0); // the link stayed up
    QCOMPARE(client.state(), State::Ready);
}

void TestRosbridgeProtocol::oversizeFromServer()
{
    // The client closes with 1009 and reconnects.
    RosbridgeServer server;
    QVERIFY(server.listen(anyPort()));
    RosbridgeClient client;
    QSignalSpy ready(&client, &RosbridgeClient::ready);
    QVERIFY(linkUp(client, server));
    QTRY_COMPARE_WITH_TIMEOUT(ready.count(), 1, 20000);
    QSignalSpy states(&client, &RosbridgeClient::stateChanged);
    server.broadcastRaw(R"({"op":"status","level":"info","msg":")" + QByteArray(kMaxFrameBytes, 'y') + "\"}");
    QTRY_VERIFY_WITH_TIMEOUT(!states.isEmpty(), 40000);
    QCOMPARE(states.at(0).at(0).value<State>(), State::Disconnected);
    QVERIFY2(client.lastError().contains(QStringLiteral("1009")), qPrintable(client.lastError()));
    QTRY_COMPARE_WITH_TIMEOUT(ready.count(), 2, 40000);
    QCOMPARE(client.state(), State::Ready);
}

void TestRosbridgeProtocol::oversizeAlwaysReads1009()
{
    // The close frame first, then the rest of the frame drained: the sender reads 1009 every
    // time, not a reset connection (1006).
    RosbridgeServer server;
    QVERIFY(server.listen(anyPort()));
    const QString huge = QStringLiteral(R"({"op":"publish","topic":"/musb/plan","msg":{"data":"%1"}})").arg(QString(int(kMaxFrameBytes) + 4096, u'x'));
    QList<int> codes;
    for (int i = 0; i < 10; ++i) {
        QWebSocket big;
        QVERIFY(rawUp(big, server));
        big.sendTextMessage(huge);
        QTRY_COMPARE_WITH_TIMEOUT(big.state(), QAbstractSocket::UnconnectedState, 20000);
        codes << int(big.closeCode());
    }
    QCOMPARE(codes, QList<int>(10, int(QWebSocketProtocol::CloseCodeTooMuchData)));
}

void TestRosbridgeProtocol::statusOpsOff()
{
    // By default, as ROS 2's rosbridge: a bad frame is logged on the robot, nothing comes back.
    RosbridgeServer server;
    QVERIFY(server.listen(anyPort()));
    QSignalSpy logged(&server, &RosbridgeServer::log);
    QWebSocket raw;
    QSignalSpy replies(&raw, &QWebSocket::textMessageReceived);
    QVERIFY(rawUp(raw, server));
    raw.sendTextMessage(QStringLiteral(R"({"op":"publish","topic":"/musb/plan","msg":{"data":42}})"));
    QTRY_VERIFY_WITH_TIMEOUT(std::any_of(logged.begin(), logged.end(), [](const QList<QVariant> &l) {
        return l.at(0).toString().contains(QStringLiteral("msg.data must be a string"));
    }), 20000);
    // A frame after it is answered, so the bad one would have been answered before it.
    raw.sendTextMessage(QString::fromUtf8(toFrame(makeCallService(QStringLiteral("/rosapi/topics"), {}, QStringLiteral("t")))));
    QTRY_COMPARE_WITH_TIMEOUT(replies.count(), 1, 20000);
    QCOMPARE(parseRosbridgeFrame(replies.at(0).at(0).toString().toUtf8()).message->op, Op::ServiceResponse);
}

void TestRosbridgeProtocol::callService()
{
    // roslibjs's getTopics calls /rosapi/topics; any other service does not exist here, and
    // rosbridge says so in a service_response with result false and the error as a string.
    RosbridgeServer server;
    QVERIFY(server.listen(anyPort()));
    QWebSocket raw;
    QSignalSpy replies(&raw, &QWebSocket::textMessageReceived);
    QVERIFY(rawUp(raw, server));
    raw.sendTextMessage(QString::fromUtf8(toFrame(makeAdvertise(QLatin1String(topic::plan)))));
    raw.sendTextMessage(QString::fromUtf8(toFrame(makeCallService(QStringLiteral("/rosapi/topics"), {}, QStringLiteral("call:1")))));
    raw.sendTextMessage(QStringLiteral(R"({"op":"call_service","id":"call:2","service":"/reset_world","args":{}})"));
    QTRY_COMPARE_WITH_TIMEOUT(replies.count(), 2, 20000);
    const QJsonObject topics = QJsonDocument::fromJson(replies.at(0).at(0).toString().toUtf8()).object();
    QCOMPARE(topics.value(QLatin1String("op")).toString(), QStringLiteral("service_response"));
    QCOMPARE(topics.value(QLatin1String("id")).toString(), QStringLiteral("call:1"));
    QCOMPARE(topics.value(QLatin1String("result")).toBool(), true);
    const QJsonArray names = topics.value(QLatin1String("values")).toObject().value(QLatin1String("topics")).toArray();
    const QJsonArray types = topics.value(QLatin1String("values")).toObject().value(QLatin1String("types")).toArray();
    QCOMPARE(names.size(), types.size());
    QVERIFY(names.contains(QStringLiteral("/amcl_pose")));
    QVERIFY(names.contains(QStringLiteral("/musb/plan")));
    QVERIFY(types.contains(QStringLiteral("geometry_msgs/msg/PoseWithCovarianceStamped")));
    const QJsonObject missing = QJsonDocument::fromJson(replies.at(1).at(0).toString().toUtf8()).object();
    QCOMPARE(missing.value(QLatin1String("id")).toString(), QStringLiteral("call:2"));
    QCOMPARE(missing.value(QLatin1String("result")).toBool(), false);
    QCOMPARE(missing.value(QLatin1String("values")).toString(), QStringLiteral("Service /reset_world does not exist"));
}

void TestRosbridgeProtocol::throttleRate()
{
    // throttle_rate: at most one message per that many ms reaches the subscriber; the lowest
    // rate of a connection's subscriptions to a topic counts, as in rosbridge.
    RosbridgeServer server;
    QVERIFY(server.listen(anyPort()));
    QWebSocket slow, fast;
    QSignalSpy slowGot(&slow, &QWebSocket::textMessageReceived);
    QSignalSpy fastGot(&fast, &QWebSocket::textMessageReceived);
    QVERIFY(rawUp(slow, server) && rawUp(fast, server));
    slow.sendTextMessage(QStringLiteral(R"({"op":"subscribe","id":"s","topic":"/amcl_pose","throttle_rate":600000})"));
    fast.sendTextMessage(QStringLiteral(R"({"op":"subscribe","id":"f","topic":"/amcl_pose"})"));
    const QJsonObject pose = encodePose({{1, 2, 0}, QStringLiteral("map"), 0});
    QTRY_VERIFY_WITH_TIMEOUT((server.publish(QLatin1String(topic::pose), pose), !slowGot.isEmpty() && !fastGot.isEmpty()), 20000);
    // A service call's answer comes after every frame sent before it: then nothing is in flight.
    const auto settle = [&](QWebSocket &ws, QSignalSpy &got) {
        ws.sendTextMessage(QString::fromUtf8(toFrame(makeCallService(QStringLiteral("/rosapi/topics")))));
        QTRY_VERIFY_WITH_TIMEOUT(!got.isEmpty() && got.last().at(0).toString().contains(QStringLiteral("service_response")), 20000);
        got.clear();
    };
    settle(slow, slowGot);
    settle(fast, fastGot);
    for (int i = 0; i < 10; ++i)
        server.publish(QLatin1String(topic::pose), pose);
    QTRY_COMPARE_WITH_TIMEOUT(fastGot.count(), 10, 20000);
    slow.sendTextMessage(QString::fromUtf8(toFrame(makeCallService(QStringLiteral("/rosapi/topics")))));
    QTRY_COMPARE_WITH_TIMEOUT(slowGot.count(), 1, 20000);
    QVERIFY(slowGot.at(0).at(0).toString().contains(QStringLiteral("service_response"))); // no pose: all within the throttle
}

void TestRosbridgeProtocol::unsubscribeById()
{
    // Two subscriptions to one topic on one connection: unsubscribing one id keeps the other.
    RosbridgeServer server;
    QVERIFY(server.listen(anyPort()));
    QWebSocket raw;
    QSignalSpy got(&raw, &QWebSocket::textMessageReceived);
    QVERIFY(rawUp(raw, server));
    raw.sendTextMessage(QString::fromUtf8(toFrame(makeSubscribe(QLatin1String(topic::status), QStringLiteral("a")))));
    raw.sendTextMessage(QString::fromUtf8(toFrame(makeSubscribe(QLatin1String(topic::status), QStringLiteral("b")))));
    raw.sendTextMessage(QString::fromUtf8(toFrame(makeUnsubscribe(QLatin1String(topic::status), QStringLiteral("a")))));
    const QJsonObject status = encodeStatus({QStringLiteral("p"), 1, PlanStatus::State::Running});
    QTRY_VERIFY_WITH_TIMEOUT((server.publish(QLatin1String(topic::status), status), !got.isEmpty()), 20000);
    raw.sendTextMessage(QString::fromUtf8(toFrame(makeUnsubscribe(QLatin1String(topic::status), QStringLiteral("b")))));
    // A service call after it: its answer means the unsubscribe was handled.
    raw.sendTextMessage(QString::fromUtf8(toFrame(makeCallService(QStringLiteral("/rosapi/topics")))));
    QTRY_VERIFY_WITH_TIMEOUT(got.last().at(0).toString().contains(QStringLiteral("service_response")), 20000);
    got.clear();
    for (int i = 0; i < 5; ++i)
        server.publish(QLatin1String(topic::status), status);
    raw.sendTextMessage(QString::fromUtf8(toFrame(makeCallService(QStringLiteral("/rosapi/topics")))));
    QTRY_COMPARE_WITH_TIMEOUT(got.count(), 1, 20000);
    QVERIFY(got.at(0).at(0).toString().contains(QStringLiteral("service_response")));
}

void TestRosbridgeProtocol::goalHoldsItsConnection_data()
{
    QTest::addColumn<bool>("newThread");
    QTest::newRow("send_action_goals_in_new_thread false (default)") << false;
    QTest::newRow("send_action_goals_in_new_thread true") << true;
}

void TestRosbridgeProtocol::goalHoldsItsConnection()
{
    // rosbridge's default: a send_action_goal holds its connection until the goal's result; the
    // frames behind it wait. Another connection is not held. With new threads nothing is held.
    QFETCH(bool, newThread);
    RosbridgeServer server;
    RosbridgeServer::Options o = anyPort();
    o.goalsInNewThread = newThread;
    QVERIFY(server.listen(o));
    QSignalSpy received(&server, &RosbridgeServer::received);
    QSignalSpy connected(&server, &RosbridgeServer::clientConnected);
    QWebSocket goal, other;
    QSignalSpy goalGot(&goal, &QWebSocket::textMessageReceived);
    QSignalSpy otherGot(&other, &QWebSocket::textMessageReceived);
    goal.open(QUrl(QStringLiteral("ws://127.0.0.1:%1").arg(server.port())));
    QTRY_COMPARE_WITH_TIMEOUT(connected.count(), 1, 20000);
    other.open(QUrl(QStringLiteral("ws://127.0.0.1:%1").arg(server.port())));
    QTRY_COMPARE_WITH_TIMEOUT(connected.count(), 2, 20000);
    const auto goalClient = connected.at(0).at(0).value<RosbridgeServer::ClientId>();
    const QJsonObject args{{QStringLiteral("poses"), QJsonArray{encodePoseStamped({1, 1, 0}, QStringLiteral("map"))}}};
    goal.sendTextMessage(QString::fromUtf8(toFrame(makeSendActionGoal(QStringLiteral("g"), args))));
    goal.sendTextMessage(QString::fromUtf8(toFrame(makeCallService(QStringLiteral("/rosapi/topics"), {}, QStringLiteral("behind")))));
    QTRY_COMPARE_WITH_TIMEOUT(received.count(), 1, 20000);
    QCOMPARE(server.isHeld(goalClient), !newThread);
    other.sendTextMessage(QString::fromUtf8(toFrame(makeCallService(QStringLiteral("/rosapi/topics"), {}, QStringLiteral("free")))));
    QTRY_COMPARE_WITH_TIMEOUT(otherGot.count(), 1, 20000);
    if (newThread) {
        QTRY_COMPARE_WITH_TIMEOUT(goalGot.count(), 1, 20000);
    } else {
        QTest::qWait(200);
        QCOMPARE(goalGot.count(), 0); // the call behind the goal waits
        server.send(goalClient, makeActionResult(QStringLiteral("g"), goal_status::succeeded, true, QJsonObject{{QStringLiteral("result"), QJsonObject()}}));
        QTRY_COMPARE_WITH_TIMEOUT(goalGot.count(), 2, 20000); // the result, then the call's answer
        QVERIFY(goalGot.at(1).at(0).toString().contains(QStringLiteral("behind")));
        QVERIFY(!server.isHeld(goalClient));
    }
}

QTEST_GUILESS_MAIN(TestRosbridgeProtocol)
#include "tst_rosbridgeprotocol.moc"
