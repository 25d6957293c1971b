// The frames M-USB sends: the frame of a message, the builders of each op, the topics' encoders.

#include "rosbridgemessage.h"

#include "model/date.h"

#include <QJsonArray>
#include <QJsonDocument>

#include <algorithm>
#include <cmath>

namespace musb::robot {

// ---- building frames ----

QByteArray toFrame(const RosbridgeMessage &m)
{
    QJsonObject o{{QStringLiteral("op"), opName(m.op)}};
    if (!m.id.isEmpty())
        o.insert(QStringLiteral("id"), m.id);
    switch (m.op) {
    case Op::Advertise:
        o.insert(QStringLiteral("topic"), m.topic);
        o.insert(QStringLiteral("type"), m.type.isEmpty() ? topicType(m.topic) : m.type);
        break;
    case Op::Subscribe:
        o.insert(QStringLiteral("topic"), m.topic);
        o.insert(QStringLiteral("type"), m.type.isEmpty() ? topicType(m.topic) : m.type);
        if (m.throttleRate > 0)
            o.insert(QStringLiteral("throttle_rate"), m.throttleRate);
        if (m.queueLength > 0)
            o.insert(QStringLiteral("queue_length"), m.queueLength);
        break;
    case Op::Unadvertise:
    case Op::Unsubscribe:
        o.insert(QStringLiteral("topic"), m.topic);
        break;
    case Op::Publish:
        o.insert(QStringLiteral("topic"), m.topic);
        o.insert(QStringLiteral("msg"), m.msg);
        break;
    case Op::Status:
        o.insert(QStringLiteral("level"), m.level);
        o.insert(QStringLiteral("msg"), m.text);
        break;
    case Op::SendActionGoal:
        o.insert(QStringLiteral("action"), m.action);
        o.insert(QStringLiteral("action_type"), m.actionType);
        o.insert(QStringLiteral("args"), m.args);
        o.insert(QStringLiteral("feedback"), m.feedback);
        break;
    case Op::CancelActionGoal:
        o.insert(QStringLiteral("action"), m.action);
        break;
    case Op::ActionFeedback:
        o.insert(QStringLiteral("action"), m.action);
        o.insert(QStringLiteral("values"), m.values);
        break;
    case Op::ActionResult:
        o.insert(QStringLiteral("action"), m.action);
        o.insert(QStringLiteral("values"), m.values);
        o.insert(QStringLiteral("status"), m.goalStatus);
        o.insert(QStringLiteral("result"), m.result);
        break;
    case Op::CallService:
        o.insert(QStringLiteral("service"), m.service);
        if (!m.serviceType.isEmpty())
            o.insert(QStringLiteral("type"), m.serviceType);
        o.insert(QStringLiteral("args"), m.args);
        break;
    case Op::ServiceResponse:
        o.insert(QStringLiteral("service"), m.service);
        o.insert(QStringLiteral("values"), m.values);
        o.insert(QStringLiteral("result"), m.result);
        break;
    }
    return QJsonDocument(o).toJson(QJsonDocument::Compact);
}

RosbridgeMessage makeAdvertise(const QString &topicName)
{
    RosbridgeMessage m;
    m.op = Op::Advertise;
    m.topic = topicName;
    m.type = topicType(topicName);
    return m;
}

RosbridgeMessage makeSubscribe(const QString &topicName, const QString &id)
{
    RosbridgeMessage m = makeAdvertise(topicName);
    m.op = Op::Subscribe;
    m.id = id;
    return m;
}

RosbridgeMessage makeUnsubscribe(const QString &topicName, const QString &id)
{
    RosbridgeMessage m;
    m.op = Op::Unsubscribe;
    m.topic = topicName;
    m.id = id;
    return m;
}

RosbridgeMessage makePublish(const QString &topicName, const QJsonObject &msg)
{
    RosbridgeMessage m;
    m.op = Op::Publish;
    m.topic = topicName;
    m.msg = msg;
    return m;
}

RosbridgeMessage makeStatus(const QString &level, const QString &text, const QString &id)
{
    RosbridgeMessage m;
    m.op = Op::Status;
    m.level = level;
    m.text = text;
    m.id = id;
    return m;
}

RosbridgeMessage makeSendActionGoal(const QString &goalId, const QJsonObject &goal)
{
    RosbridgeMessage m;
    m.op = Op::SendActionGoal;
    m.id = goalId;
    m.action = QLatin1String(topic::navigateAction);
    m.actionType = QLatin1String(topic::navigateActionType);
    m.args = goal;
    m.feedback = true;
    return m;
}

RosbridgeMessage makeCancelActionGoal(const QString &goalId)
{
    RosbridgeMessage m;
    m.op = Op::CancelActionGoal;
    m.id = goalId;
    m.action = QLatin1String(topic::navigateAction);
    return m;
}

RosbridgeMessage makeActionFeedback(const QString &goalId, const QJsonObject &values)
{
    RosbridgeMessage m = makeCancelActionGoal(goalId);
    m.op = Op::ActionFeedback;
    m.values = values;
    return m;
}

RosbridgeMessage makeActionResult(const QString &goalId, int goalStatus, bool success,
                                  const QJsonValue &values)
{
    RosbridgeMessage m = makeCancelActionGoal(goalId);
    m.op = Op::ActionResult;
    m.goalStatus = goalStatus;
    m.result = success;
    m.values = values;
    return m;
}

RosbridgeMessage makeCallService(const QString &service, const QJsonObject &args, const QString &id,
                                 const QString &type)
{
    RosbridgeMessage m;
    m.op = Op::CallService;
    m.service = service;
    m.serviceType = type;
    m.args = args;
    m.id = id;
    return m;
}

RosbridgeMessage makeServiceResponse(const QString &service, bool success, const QJsonValue &values,
                                     const QString &id)
{
    RosbridgeMessage m;
    m.op = Op::ServiceResponse;
    m.service = service;
    m.result = success;
    m.values = values;
    m.id = id;
    return m;
}

// ---- encoders ----

QJsonObject encodeString(const QString &data)
{
    return {{QStringLiteral("data"), data}};
}

namespace {

QString compactJson(const QJsonObject &o)
{
    return QString::fromUtf8(QJsonDocument(o).toJson(QJsonDocument::Compact));
}

// builtin_interfaces/msg/Time: int32 sec, uint32 nanosec — JSON integers, or rosbridge refuses it.
QJsonObject encodeTime(double t)
{
    const double s = std::isfinite(t) ? std::clamp(t, 0.0, 2147483647.0) : 0.0;
    const double sec = std::floor(s);
    return {{QStringLiteral("sec"), qint64(sec)},
            {QStringLiteral("nanosec"), qint64(std::min(std::round((s - sec) * 1e9), 999999999.0))}};
}

QJsonObject encodeHeader(const QString &frame, double stamp)
{
    return {{QStringLiteral("stamp"), encodeTime(stamp)}, {QStringLiteral("frame_id"), frame}};
}

QJsonObject encodePlanarPose(const PlanarPose &p)
{
    return {{QStringLiteral("position"),
             QJsonObject{{QStringLiteral("x"), p.x}, {QStringLiteral("y"), p.y}, {QStringLiteral("z"), 0.0}}},
            {QStringLiteral("orientation"),
             QJsonObject{{QStringLiteral("x"), 0.0},
                         {QStringLiteral("y"), 0.0},
                         {QStringLiteral("z"), std::sin(p.yaw / 2)},
                         {QStringLiteral("w"), std::cos(p.yaw / 2)}}}};
}

} // namespace

QJsonObject encodePlan(const PlanMessage &plan)
{
    if (plan.plan.value(QLatin1String("plan_id")).toString() == plan.planId)
        return encodeString(compactJson(plan.plan)); // no copy of a large plan
    QJsonObject data = plan.plan;
    data.insert(QStringLiteral("plan_id"), plan.planId);
    return encodeString(compactJson(data));
}

QJsonObject encodeCancel(const CancelMessage &cancel)
{
    return encodeString(cancel.planId);
}

QJsonObject encodePose(const RobotPose &pose)
{
    QJsonArray covariance;
    for (int i = 0; i < 36; ++i)
        covariance.append(0.0);
    return {{QStringLiteral("header"), encodeHeader(pose.frame, pose.stamp)},
            {QStringLiteral("pose"),
             QJsonObject{{QStringLiteral("pose"), encodePlanarPose(pose.pose)},
                         {QStringLiteral("covariance"), covariance}}}};
}

QJsonObject encodePoseStamped(const PlanarPose &pose, const QString &frame, double stamp)
{
    return {{QStringLiteral("header"), encodeHeader(frame, stamp)},
            {QStringLiteral("pose"), encodePlanarPose(pose)}};
}

QJsonObject encodePath(const PathMessage &path)
{
    QJsonArray poses;
    for (const PlanarPose &p : path.poses)
        poses.append(encodePoseStamped(p, path.frame));
    return {{QStringLiteral("header"), encodeHeader(path.frame, 0)}, {QStringLiteral("poses"), poses}};
}

QJsonObject encodeDetection(const DetectionReport &d)
{
    return encodeString(compactJson({{QStringLiteral("resident"), d.resident},
                                     {QStringLiteral("region"), d.region},
                                     {QStringLiteral("time"), QString::fromStdString(formatTimeOfDay(d.time))}}));
}

QJsonObject encodeStatus(const PlanStatus &s)
{
    return encodeString(compactJson({{QStringLiteral("plan_id"), s.planId},
                                     {QStringLiteral("step"), s.step},
                                     {QStringLiteral("state"), planStateName(s.state)}}));
}

QJsonObject encodeLiftRequest(const LiftRequest &r)
{
    return {{QStringLiteral("lift_name"), r.liftName},
            {QStringLiteral("request_time"), encodeTime(r.requestTime)},
            {QStringLiteral("session_id"), r.sessionId},
            {QStringLiteral("request_type"), r.requestType},
            {QStringLiteral("destination_floor"), r.destinationFloor},
            {QStringLiteral("door_state"), r.doorState}};
}

QJsonObject encodeLiftState(const LiftState &s)
{
    // uint8[] goes as rosbridge sends it: base64.
    QByteArray modes;
    for (int m : s.availableModes)
        modes.append(char(m));
    return {{QStringLiteral("lift_time"), encodeTime(s.liftTime)},
            {QStringLiteral("lift_name"), s.liftName},
            {QStringLiteral("available_floors"), QJsonArray::fromStringList(s.availableFloors)},
            {QStringLiteral("current_floor"), s.currentFloor},
            {QStringLiteral("destination_floor"), s.destinationFloor},
            {QStringLiteral("door_state"), s.doorState},
            {QStringLiteral("motion_state"), s.motionState},
            {QStringLiteral("available_modes"), QString::fromLatin1(modes.toBase64())},
            {QStringLiteral("current_mode"), s.currentMode},
            {QStringLiteral("session_id"), s.sessionId}};
}

QJsonObject encodeInitialPose(const RobotPose &pose)
{
    QJsonObject o = encodePose(pose);
    // RViz's 2D Pose Estimate: 0.5 m standard deviation in x and y, π/12 in yaw.
    QJsonArray covariance;
    for (int i = 0; i < 36; ++i)
        covariance.append(i == 0 || i == 7 ? 0.25 : i == 35 ? 0.06853891945200942 : 0.0);
    QJsonObject withCovariance = o.value(QStringLiteral("pose")).toObject();
    withCovariance.insert(QStringLiteral("covariance"), covariance);
    o.insert(QStringLiteral("pose"), withCovariance);
    return o;
}

} // namespace musb::robot
