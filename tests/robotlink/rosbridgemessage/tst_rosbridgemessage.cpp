// The rosbridge frame parser on good and bad frames, and on mutated bytes (a small fuzz).

#include "robotlink/rosbridgemessage.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QRandomGenerator>
#include <QTest>

#include <cmath>

using namespace musb::robot;

class TestRosbridgeMessage : public QObject
{
    Q_OBJECT

private slots:
    void goodFrames_data();
    void goodFrames();
    void badFrames_data();
    void badFrames();
    void pose();
    void detection();
    void status();
    void plan();
    void path();
    void actions();
    void roundTrip();
    void tooBig();
    void idEchoed();
    void fuzz();
};

void TestRosbridgeMessage::goodFrames_data()
{
    QTest::addColumn<QByteArray>("frame");
    QTest::addColumn<int>("op");
    QTest::addColumn<QString>("topic");

    QTest::newRow("advertise") << QByteArray(R"({"op":"advertise","topic":"/musb/plan","type":"std_msgs/msg/String"})")
                               << int(Op::Advertise) << "/musb/plan";
    QTest::newRow("advertise ROS 1 type") << QByteArray(R"({"op":"advertise","topic":"/musb/cancel","type":"std_msgs/String"})")
                                          << int(Op::Advertise) << "/musb/cancel";
    QTest::newRow("subscribe without slash") << QByteArray(R"({"op":"subscribe","topic":"amcl_pose","id":"s1"})")
                                             << int(Op::Subscribe) << "/amcl_pose";
    QTest::newRow("subscribe with options")
        << QByteArray(R"({"op":"subscribe","topic":"/musb/status","throttle_rate":100,"queue_length":2,"compression":"none"})")
        << int(Op::Subscribe) << "/musb/status";
    QTest::newRow("unsubscribe") << QByteArray(R"({"op":"unsubscribe","topic":"/musb/detections","id":7})")
                                 << int(Op::Unsubscribe) << "/musb/detections";
    QTest::newRow("unadvertise") << QByteArray(R"({"op":"unadvertise","topic":"/musb/plan_path"})")
                                 << int(Op::Unadvertise) << "/musb/plan_path";
    QTest::newRow("cancel") << QByteArray(R"({"op":"publish","topic":"/musb/cancel","msg":{"data":"p-1"}})")
                            << int(Op::Publish) << "/musb/cancel";
    QTest::newRow("status op") << QByteArray(R"({"op":"status","level":"error","msg":"bad"})")
                               << int(Op::Status) << "";
    QTest::newRow("cancel goal")
        << QByteArray(R"({"op":"cancel_action_goal","id":"g1","action":"/navigate_through_poses"})")
        << int(Op::CancelActionGoal) << "";
    // SPEC §14: a lift adapter's topics, under any namespace, and Open-RMF's adapter topic.
    QTest::newRow("lift state")
        << QByteArray(R"({"op":"publish","topic":"/lift_states","msg":{"lift_time":{"sec":5,"nanosec":0},"lift_name":"lift-a","available_floors":["L0","L1"],"current_floor":"L0","destination_floor":"L1","door_state":2,"motion_state":0,"available_modes":[1,2],"current_mode":2,"session_id":"s"}})")
        << int(Op::Publish) << "/lift_states";
    QTest::newRow("lift request, namespaced")
        << QByteArray(R"({"op":"publish","topic":"/building/adapter_lift_requests","msg":{"lift_name":"lift-a","session_id":"s","request_type":1,"destination_floor":"L1","door_state":2}})")
        << int(Op::Publish) << "/building/adapter_lift_requests";
    QTest::newRow("end of session without a floor")
        << QByteArray(R"({"op":"publish","topic":"/lift_requests","msg":{"lift_name":"lift-a","session_id":"s","request_type":0}})")
        << int(Op::Publish) << "/lift_requests";
    QTest::newRow("load map")
        << QByteArray(R"({"op":"call_service","id":"m1","service":"/map_server/load_map","type":"nav2_msgs/srv/LoadMap","args":{"map_url":"first.yaml"}})")
        << int(Op::CallService) << "";
}

void TestRosbridgeMessage::goodFrames()
{
    QFETCH(QByteArray, frame);
    QFETCH(int, op);
    QFETCH(QString, topic);
    const ParseResult r = parseRosbridgeFrame(frame);
    QVERIFY2(r.ok(), qPrintable(r.error));
    QCOMPARE(int(r.message->op), op);
    QCOMPARE(r.message->topic, topic);
}

void TestRosbridgeMessage::badFrames_data()
{
    QTest::addColumn<QByteArray>("frame");
    QTest::addColumn<QString>("error"); // a part of the message that says what is wrong

    QTest::newRow("empty") << QByteArray() << "not JSON";
    QTest::newRow("not JSON") << QByteArray("{op: publish}") << "not JSON";
    QTest::newRow("truncated") << QByteArray(R"({"op":"publish","topic":"/musb/pl)") << "not JSON";
    QTest::newRow("array") << QByteArray(R"([{"op":"publish"}])") << "JSON object";
    QTest::newRow("missing op") << QByteArray(R"({"topic":"/musb/plan"})") << "op is missing";
    QTest::newRow("op a number") << QByteArray(R"({"op":3})") << "op must be a string, not a number";
    QTest::newRow("unknown op") << QByteArray(R"({"op":"teleport","service":"/x"})") << "unknown op \"teleport\"";
    QTest::newRow("unknown topic") << QByteArray(R"({"op":"subscribe","topic":"/chatter"})") << "unknown topic /chatter";
    QTest::newRow("empty topic") << QByteArray(R"({"op":"subscribe","topic":""})") << "topic must not be empty";
    QTest::newRow("topic a list") << QByteArray(R"({"op":"subscribe","topic":["/amcl_pose"]})") << "topic must be a string, not an array";
    QTest::newRow("wrong type") << QByteArray(R"({"op":"advertise","topic":"/musb/plan","type":"nav_msgs/msg/Path"})")
                                << "has type std_msgs/msg/String, not nav_msgs/msg/Path";
    QTest::newRow("advertise no type") << QByteArray(R"({"op":"advertise","topic":"/musb/plan"})") << "type is missing";
    QTest::newRow("id an object") << QByteArray(R"({"op":"subscribe","id":{},"topic":"/amcl_pose"})") << "id must be a string or an integer";
    QTest::newRow("id fractional") << QByteArray(R"({"op":"subscribe","id":1.5,"topic":"/amcl_pose"})") << "id must be a string or an integer";
    QTest::newRow("negative throttle") << QByteArray(R"({"op":"subscribe","topic":"/amcl_pose","throttle_rate":-1})") << "throttle_rate must be at least 0";
    QTest::newRow("cbor") << QByteArray(R"({"op":"subscribe","topic":"/amcl_pose","compression":"cbor"})") << "compression cbor is not supported";
    QTest::newRow("publish no msg") << QByteArray(R"({"op":"publish","topic":"/musb/cancel"})") << "msg is missing";
    QTest::newRow("publish msg string") << QByteArray(R"({"op":"publish","topic":"/musb/cancel","msg":"p1"})") << "msg must be an object, not a string";
    QTest::newRow("cancel data number") << QByteArray(R"({"op":"publish","topic":"/musb/cancel","msg":{"data":5}})") << "msg.data must be a string, not a number";
    QTest::newRow("pose x string")
        << QByteArray(R"({"op":"publish","topic":"/amcl_pose","msg":{"pose":{"pose":{"position":{"x":"1","y":2}}}}})")
        << "msg.pose.pose.position.x must be a number, not a string";
    QTest::newRow("pose no position")
        << QByteArray(R"({"op":"publish","topic":"/amcl_pose","msg":{"pose":{"pose":{}}}})")
        << "msg.pose.pose.position is missing";
    QTest::newRow("pose header a string")
        << QByteArray(R"({"op":"publish","topic":"/amcl_pose","msg":{"header":"map","pose":{"pose":{"position":{"x":1,"y":2}}}}})")
        << "msg.header must be an object";
    QTest::newRow("detection data not JSON")
        << QByteArray(R"({"op":"publish","topic":"/musb/detections","msg":{"data":"r01 in games"}})")
        << "msg.data of /musb/detections is not JSON";
    QTest::newRow("detection bad time")
        << QByteArray(R"({"op":"publish","topic":"/musb/detections","msg":{"data":"{\"resident\":\"r01\",\"region\":\"games\",\"time\":\"25:00\"}"}})")
        << "detection.time \"25:00\" is not HH:MM[:SS]";
    QTest::newRow("detection no resident")
        << QByteArray(R"({"op":"publish","topic":"/musb/detections","msg":{"data":"{\"region\":\"games\",\"time\":\"13:00\"}"}})")
        << "detection.resident is missing";
    QTest::newRow("status bad state")
        << QByteArray(R"({"op":"publish","topic":"/musb/status","msg":{"data":"{\"plan_id\":\"p\",\"step\":1,\"state\":\"lost\"}"}})")
        << "status.state \"lost\"";
    QTest::newRow("lift state door a string")
        << QByteArray(R"({"op":"publish","topic":"/lift_states","msg":{"lift_name":"lift-a","current_floor":"L0","door_state":"open"}})")
        << "msg.door_state must be an integer";
    QTest::newRow("lift state no floor")
        << QByteArray(R"({"op":"publish","topic":"/lift_states","msg":{"lift_name":"lift-a","door_state":2}})")
        << "msg.current_floor is missing";
    QTest::newRow("lift state door out of range")
        << QByteArray(R"({"op":"publish","topic":"/lift_states","msg":{"lift_name":"lift-a","current_floor":"L0","door_state":300}})")
        << "msg.door_state must be at most 255";
    QTest::newRow("lift request without a floor")
        << QByteArray(R"({"op":"publish","topic":"/lift_requests","msg":{"lift_name":"lift-a","session_id":"s","request_type":1}})")
        << "msg.destination_floor must name a floor";
    QTest::newRow("lift request without a session")
        << QByteArray(R"({"op":"publish","topic":"/lift_requests","msg":{"lift_name":"lift-a","request_type":1,"destination_floor":"L1"}})")
        << "msg.session_id is missing";
    QTest::newRow("status negative step")
        << QByteArray(R"({"op":"publish","topic":"/musb/status","msg":{"data":"{\"plan_id\":\"p\",\"step\":-2,\"state\":\"running\"}"}})")
        << "status.step must be at least 0";
    QTest::newRow("plan without id")
        << QByteArray(R"({"op":"publish","topic":"/musb/plan","msg":{"data":"{\"dt\":10}"}})")
        << "plan.plan_id is missing";
    QTest::newRow("plan data an array")
        << QByteArray(R"({"op":"publish","topic":"/musb/plan","msg":{"data":"[1,2]"}})")
        << "must be a JSON object";
    QTest::newRow("path poses an object")
        << QByteArray(R"({"op":"publish","topic":"/musb/plan_path","msg":{"poses":{}}})")
        << "msg.poses must be an array, not an object";
    QTest::newRow("path pose without pose")
        << QByteArray(R"({"op":"publish","topic":"/musb/plan_path","msg":{"poses":[{"header":{}}]}})")
        << "msg.poses[0].pose is missing";
    QTest::newRow("status level") << QByteArray(R"({"op":"status","level":"fatal","msg":"x"})") << "status level \"fatal\"";
    QTest::newRow("status msg number") << QByteArray(R"({"op":"status","level":"info","msg":1})") << "msg must be a string";
    QTest::newRow("unknown action")
        << QByteArray(R"({"op":"send_action_goal","action":"/spin","action_type":"nav2_msgs/action/Spin"})")
        << "unknown action /spin";
    QTest::newRow("wrong action type")
        << QByteArray(R"({"op":"send_action_goal","action":"/navigate_through_poses","action_type":"nav2_msgs/action/NavigateToPose"})")
        << "has type nav2_msgs/action/NavigateThroughPoses";
    QTest::newRow("goal args a string")
        << QByteArray(R"({"op":"send_action_goal","action":"/navigate_through_poses","action_type":"nav2_msgs/action/NavigateThroughPoses","args":"go"})")
        << "args must be an object";
    QTest::newRow("feedback no id")
        << QByteArray(R"({"op":"action_feedback","action":"/navigate_through_poses","values":{}})")
        << "id is missing";
    // Found by the fuzzer: accepted, it built a frame without its id that no longer parsed.
    QTest::newRow("feedback empty id")
        << QByteArray(R"({"op":"action_feedback","id":"","action":"/navigate_through_poses","values":{"number_of_poses_remaining":3}})")
        << "id is empty";
    QTest::newRow("cancel empty id")
        << QByteArray(R"({"op":"cancel_action_goal","id":"","action":"/navigate_through_poses"})")
        << "id is empty";
    QTest::newRow("result status a string")
        << QByteArray(R"({"op":"action_result","id":"g","action":"/navigate_through_poses","status":"4","result":true})")
        << "status must be an integer";
    QTest::newRow("result no result")
        << QByteArray(R"({"op":"action_result","id":"g","action":"/navigate_through_poses","status":4})")
        << "result is missing";
}

void TestRosbridgeMessage::badFrames()
{
    QFETCH(QByteArray, frame);
    QFETCH(QString, error);
    const ParseResult r = parseRosbridgeFrame(frame);
    QVERIFY(!r.ok());
    QVERIFY2(r.error.contains(error), qPrintable(QStringLiteral("got: ") + r.error));
    QVERIFY(!r.tooBig);
}

void TestRosbridgeMessage::pose()
{
    // A quarter turn: q = (0, 0, sin(π/4), cos(π/4)); stamp 12 s + 0.5e9 ns.
    const QByteArray frame = R"({"op":"publish","topic":"/amcl_pose","msg":{
        "header":{"frame_id":"map","stamp":{"sec":12,"nanosec":500000000}},
        "pose":{"pose":{"position":{"x":3.5,"y":-1.25,"z":0},
                        "orientation":{"x":0,"y":0,"z":0.7071067811865476,"w":0.7071067811865476}},
                "covariance":[]}}})";
    const ParseResult r = parseRosbridgeFrame(frame);
    QVERIFY2(r.ok(), qPrintable(r.error));
    const auto *pose = std::get_if<RobotPose>(&r.message->payload);
    QVERIFY(pose);
    QCOMPARE(pose->frame, QStringLiteral("map"));
    QVERIFY(std::abs(pose->pose.x - 3.5) < 1e-12);
    QVERIFY(std::abs(pose->pose.y + 1.25) < 1e-12);
    QVERIFY(std::abs(pose->pose.yaw - M_PI / 2) < 1e-9);
    QVERIFY(std::abs(pose->stamp - 12.5) < 1e-9);
}

void TestRosbridgeMessage::detection()
{
    const QByteArray frame = R"({"op":"publish","topic":"/musb/detections","msg":{"data":"{\"resident\":\"r03\",\"region\":\"games\",\"time\":\"13:42:07\"}"}})";
    const ParseResult r = parseRosbridgeFrame(frame);
    QVERIFY2(r.ok(), qPrintable(r.error));
    const auto *d = std::get_if<DetectionReport>(&r.message->payload);
    QVERIFY(d);
    QCOMPARE(d->resident, QStringLiteral("r03"));
    QCOMPARE(d->region, QStringLiteral("games"));
    QCOMPARE(d->time, 13 * 3600.0 + 42 * 60 + 7);
}

void TestRosbridgeMessage::status()
{
    const QByteArray frame = R"({"op":"publish","topic":"/musb/status","msg":{"data":"{\"plan_id\":\"p-2\",\"step\":17,\"state\":\"cancelled\"}"}})";
    const ParseResult r = parseRosbridgeFrame(frame);
    QVERIFY2(r.ok(), qPrintable(r.error));
    const auto *s = std::get_if<PlanStatus>(&r.message->payload);
    QVERIFY(s);
    QCOMPARE(s->planId, QStringLiteral("p-2"));
    QCOMPARE(s->step, 17);
    QCOMPARE(s->state, PlanStatus::State::Cancelled);
}

void TestRosbridgeMessage::plan()
{
    PlanMessage p{QStringLiteral("plan-7"), QJsonObject{{QStringLiteral("dt"), 10}}};
    const ParseResult r = parseRosbridgeFrame(toFrame(makePublish(QLatin1String(topic::plan), encodePlan(p))));
    QVERIFY2(r.ok(), qPrintable(r.error));
    const auto *back = std::get_if<PlanMessage>(&r.message->payload);
    QVERIFY(back);
    QCOMPARE(back->planId, QStringLiteral("plan-7"));
    QCOMPARE(back->plan.value(QStringLiteral("dt")).toInt(), 10);
}

void TestRosbridgeMessage::path()
{
    PathMessage p{QStringLiteral("map"), {{0, 0, 0}, {1, 2, M_PI}, {-3, 4, -M_PI / 4}}};
    const ParseResult r = parseRosbridgeFrame(toFrame(makePublish(QLatin1String(topic::planPath), encodePath(p))));
    QVERIFY2(r.ok(), qPrintable(r.error));
    const auto *back = std::get_if<PathMessage>(&r.message->payload);
    QVERIFY(back);
    QCOMPARE(back->frame, QStringLiteral("map"));
    QCOMPARE(back->poses.size(), size_t(3));
    QVERIFY(std::abs(back->poses[1].x - 1) < 1e-12 && std::abs(back->poses[1].y - 2) < 1e-12);
    // π and −π are the same heading.
    QVERIFY(std::abs(std::abs(back->poses[1].yaw) - M_PI) < 1e-9);
    QVERIFY(std::abs(back->poses[2].yaw + M_PI / 4) < 1e-9);
}

void TestRosbridgeMessage::actions()
{
    const QJsonObject goal{{QStringLiteral("poses"), QJsonArray{}}};
    ParseResult r = parseRosbridgeFrame(toFrame(makeSendActionGoal(QStringLiteral("g1"), goal)));
    QVERIFY2(r.ok(), qPrintable(r.error));
    QCOMPARE(r.message->op, Op::SendActionGoal);
    QCOMPARE(r.message->id, QStringLiteral("g1"));
    QVERIFY(r.message->feedback);
    QVERIFY(r.message->args.value(QStringLiteral("poses")).isArray());

    // The protocol text's list form of args.
    r = parseRosbridgeFrame(R"({"op":"send_action_goal","action":"navigate_through_poses","action_type":"nav2_msgs/action/NavigateThroughPoses","args":[{"poses":[]}]})");
    QVERIFY2(r.ok(), qPrintable(r.error));
    QVERIFY(r.message->args.contains(QStringLiteral("poses")));

    r = parseRosbridgeFrame(toFrame(makeActionFeedback(QStringLiteral("g1"), {{QStringLiteral("number_of_poses_remaining"), 3}})));
    QVERIFY2(r.ok(), qPrintable(r.error));
    QCOMPARE(r.message->values.toObject().value(QStringLiteral("number_of_poses_remaining")).toInt(), 3);

    r = parseRosbridgeFrame(toFrame(makeActionResult(QStringLiteral("g1"), 5, true)));
    QVERIFY2(r.ok(), qPrintable(r.error));
    QCOMPARE(r.message->goalStatus, 5);
    QVERIFY(r.message->result);

    // rosbridge's failure: result false, values the exception's text — any JSON type is read.
    r = parseRosbridgeFrame(R"({"op":"action_result","id":"g1","action":"/navigate_through_poses","values":"Action goal was rejected","status":0,"result":false})");
    QVERIFY2(r.ok(), qPrintable(r.error));
    QCOMPARE(r.message->values.toString(), QStringLiteral("Action goal was rejected"));
    QVERIFY(!r.message->result);

    // The ROS 1 style spelling of the action type is the same type, as rosbridge takes it.
    r = parseRosbridgeFrame(R"({"op":"send_action_goal","id":"g2","action":"/navigate_through_poses","action_type":"nav2_msgs/NavigateThroughPoses","args":{"poses":[]}})");
    QVERIFY2(r.ok(), qPrintable(r.error));

    // call_service and service_response, as roslibjs and rosbridge send them.
    r = parseRosbridgeFrame(R"({"op":"call_service","id":"call_service:/rosapi/topics:1","service":"/rosapi/topics","args":{}})");
    QVERIFY2(r.ok(), qPrintable(r.error));
    QCOMPARE(r.message->op, Op::CallService);
    QCOMPARE(r.message->service, QStringLiteral("/rosapi/topics"));
    r = parseRosbridgeFrame(R"({"op":"service_response","service":"/x","values":"Service /x does not exist","result":false})");
    QVERIFY2(r.ok(), qPrintable(r.error));
    QCOMPARE(r.message->op, Op::ServiceResponse);
    QVERIFY(r.message->values.isString());
}

void TestRosbridgeMessage::roundTrip()
{
    const DetectionReport d{QStringLiteral("r01"), QStringLiteral("dining"), 8 * 3600 + 59};
    ParseResult r = parseRosbridgeFrame(toFrame(makePublish(QLatin1String(topic::detections), encodeDetection(d))));
    QVERIFY2(r.ok(), qPrintable(r.error));
    const auto *back = std::get_if<DetectionReport>(&r.message->payload);
    QVERIFY(back);
    QCOMPARE(back->resident, d.resident);
    QCOMPARE(back->time, d.time);

    const RobotPose pose{{1.5, 2.5, -1.0}, QStringLiteral("map"), 1700000000.25};
    r = parseRosbridgeFrame(toFrame(makePublish(QLatin1String(topic::pose), encodePose(pose))));
    QVERIFY2(r.ok(), qPrintable(r.error));
    const auto *p = std::get_if<RobotPose>(&r.message->payload);
    QVERIFY(p);
    QVERIFY(std::abs(p->pose.yaw + 1.0) < 1e-9);
    QVERIFY(std::abs(p->stamp - pose.stamp) < 1e-6);

    for (const char *t : {topic::plan, topic::planPath, topic::cancel, topic::pose, topic::detections, topic::status}) {
        r = parseRosbridgeFrame(toFrame(makeAdvertise(QLatin1String(t))));
        QVERIFY2(r.ok(), qPrintable(r.error));
        r = parseRosbridgeFrame(toFrame(makeSubscribe(QLatin1String(t), QStringLiteral("x"))));
        QVERIFY2(r.ok(), qPrintable(r.error));
        QCOMPARE(r.message->id, QStringLiteral("x"));
    }
    r = parseRosbridgeFrame(toFrame(makeStatus(QStringLiteral("warning"), QStringLiteral("careful"), QStringLiteral("7"))));
    QVERIFY2(r.ok(), qPrintable(r.error));
    QCOMPARE(r.message->text, QStringLiteral("careful"));
}

void TestRosbridgeMessage::tooBig()
{
    // A well-formed frame of 1 MiB + 1 byte is refused before parsing; one of exactly 1 MiB is not.
    const QByteArray head = R"({"op":"status","level":"info","msg":")";
    const QByteArray tail = R"("})";
    QByteArray frame = head + QByteArray(kMaxFrameBytes - head.size() - tail.size(), 'a') + tail;
    QCOMPARE(frame.size(), kMaxFrameBytes);
    QVERIFY(parseRosbridgeFrame(frame).ok());
    frame.insert(head.size(), 'a');
    const ParseResult r = parseRosbridgeFrame(frame);
    QVERIFY(!r.ok());
    QVERIFY(r.tooBig);
    QVERIFY(r.error.contains(QStringLiteral("1 MiB")));
}

void TestRosbridgeMessage::idEchoed()
{
    const ParseResult r = parseRosbridgeFrame(R"({"op":"subscribe","id":"sub-9","topic":"/nowhere"})");
    QVERIFY(!r.ok());
    QCOMPARE(r.id, QStringLiteral("sub-9"));
    QVERIFY(r.error.startsWith(QStringLiteral("subscribe: ")));
}

void TestRosbridgeMessage::fuzz()
{
    // Every prefix, and random byte flips, insertions and deletions of good frames: the parser
    // returns (a message or an error), never crashes, and the same bytes give the same answer.
    const QList<QByteArray> seeds = {
        toFrame(makePublish(QLatin1String(topic::pose), encodePose({{1, 2, 0.5}, QStringLiteral("map"), 3}))),
        toFrame(makePublish(QLatin1String(topic::detections), encodeDetection({QStringLiteral("r1"), QStringLiteral("g"), 600}))),
        toFrame(makePublish(QLatin1String(topic::status), encodeStatus({QStringLiteral("p"), 3, PlanStatus::State::Done}))),
        toFrame(makePublish(QLatin1String(topic::planPath), encodePath({QStringLiteral("map"), {{0, 0, 0}, {1, 1, 1}}}))),
        toFrame(makeActionResult(QStringLiteral("g"), 4, true)),
        toFrame(makeSubscribe(QLatin1String(topic::pose))),
    };
    int errors = 0;
    for (const QByteArray &seed : seeds)
        for (qsizetype n = 0; n < seed.size(); ++n)
            errors += parseRosbridgeFrame(seed.left(n)).ok() ? 0 : 1;
    QVERIFY(errors > 0);

    QRandomGenerator rng(20240607);
    const char alphabet[] = "{}[]\":,0123456789.-eE \\tfnaul/xyz";
    for (int i = 0; i < 20000; ++i) {
        QByteArray frame = seeds.at(i % seeds.size());
        const int edits = 1 + int(rng.bounded(4));
        for (int e = 0; e < edits && !frame.isEmpty(); ++e) {
            const qsizetype at = qsizetype(rng.bounded(quint32(frame.size())));
            const char c = alphabet[rng.bounded(quint32(sizeof alphabet - 1))];
            switch (rng.bounded(3)) {
            case 0: frame[at] = c; break;
            case 1: frame.insert(at, c); break;
            default: frame.remove(at, 1); break;
            }
        }
        const ParseResult a = parseRosbridgeFrame(frame);
        const ParseResult b = parseRosbridgeFrame(frame);
        QCOMPARE(a.ok(), b.ok());
        QCOMPARE(a.error, b.error);
        QVERIFY(a.ok() || !a.error.isEmpty());
    }
}

QTEST_GUILESS_MAIN(TestRosbridgeMessage)
#include "tst_rosbridgemessage.moc"
