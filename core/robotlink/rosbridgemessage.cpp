#include "rosbridgemessage.h"

#include "jsonfault.h"

#include "model/date.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonParseError>

#include <cmath>
#include <limits>

namespace musb::robot {

namespace {

// Thrown inside the parser only, caught in parseRosbridgeFrame: a frame is rejected at its first
// fault, named by the member's path.
using detail::JsonFault;
using detail::reject;

QString joinPath(const QString &path, const char *key)
{
    return path.isEmpty() ? QString::fromLatin1(key) : path + u'.' + QLatin1String(key);
}

const char *jsonTypeName(const QJsonValue &v)
{
    switch (v.type()) {
    case QJsonValue::Null: return "null";
    case QJsonValue::Bool: return "a boolean";
    case QJsonValue::Double: return "a number";
    case QJsonValue::String: return "a string";
    case QJsonValue::Array: return "an array";
    case QJsonValue::Object: return "an object";
    case QJsonValue::Undefined: break;
    }
    return "missing";
}

[[noreturn]] void wrongType(const QString &path, const char *wanted, const QJsonValue &got)
{
    reject(QStringLiteral("%1 must be %2, not %3").arg(path, QLatin1String(wanted),
                                                        QLatin1String(jsonTypeName(got))));
}

QJsonValue required(const QJsonObject &o, const char *key, const QString &path)
{
    const QJsonValue v = o.value(QLatin1String(key));
    if (v.isUndefined())
        reject(QStringLiteral("%1 is missing").arg(joinPath(path, key)));
    return v;
}

QString requiredString(const QJsonObject &o, const char *key, const QString &path = {})
{
    const QJsonValue v = required(o, key, path);
    if (!v.isString())
        wrongType(joinPath(path, key), "a string", v);
    return v.toString();
}

QString nonEmptyString(const QJsonObject &o, const char *key, const QString &path = {})
{
    QString s = requiredString(o, key, path);
    if (s.isEmpty())
        reject(QStringLiteral("%1 must not be empty").arg(joinPath(path, key)));
    return s;
}

QString optionalString(const QJsonObject &o, const char *key, const QString &path = {})
{
    const QJsonValue v = o.value(QLatin1String(key));
    if (v.isUndefined())
        return {};
    if (!v.isString())
        wrongType(joinPath(path, key), "a string", v);
    return v.toString();
}

QJsonObject requiredObject(const QJsonObject &o, const char *key, const QString &path = {})
{
    const QJsonValue v = required(o, key, path);
    if (!v.isObject())
        wrongType(joinPath(path, key), "an object", v);
    return v.toObject();
}

double requiredNumber(const QJsonObject &o, const char *key, const QString &path)
{
    const QJsonValue v = required(o, key, path);
    if (!v.isDouble())
        wrongType(joinPath(path, key), "a number", v);
    const double d = v.toDouble();
    if (!std::isfinite(d))
        reject(QStringLiteral("%1 must be finite").arg(joinPath(path, key)));
    return d;
}

double optionalNumber(const QJsonObject &o, const char *key, const QString &path, double fallback)
{
    return o.contains(QLatin1String(key)) ? requiredNumber(o, key, path) : fallback;
}

bool isIntegral(double d)
{
    return std::isfinite(d) && std::floor(d) == d && d >= std::numeric_limits<int>::min()
           && d <= std::numeric_limits<int>::max();
}

int optionalInt(const QJsonObject &o, const char *key, const QString &path, int fallback,
                int minimum = std::numeric_limits<int>::min())
{
    const QJsonValue v = o.value(QLatin1String(key));
    if (v.isUndefined())
        return fallback;
    if (!v.isDouble() || !isIntegral(v.toDouble()))
        wrongType(joinPath(path, key), "an integer", v);
    const int i = static_cast<int>(v.toDouble());
    if (i < minimum)
        reject(QStringLiteral("%1 must be at least %2").arg(joinPath(path, key)).arg(minimum));
    return i;
}

int requiredInt(const QJsonObject &o, const char *key, const QString &path = {}, int minimum = 0)
{
    required(o, key, path);
    return optionalInt(o, key, path, 0, minimum);
}

bool optionalBool(const QJsonObject &o, const char *key, bool fallback)
{
    const QJsonValue v = o.value(QLatin1String(key));
    if (v.isUndefined())
        return fallback;
    if (!v.isBool())
        wrongType(QString::fromLatin1(key), "a boolean", v);
    return v.toBool();
}

bool requiredBool(const QJsonObject &o, const char *key)
{
    required(o, key, {});
    return optionalBool(o, key, false);
}

// rosbridge allows a string or an integer id.
QString readId(const QJsonObject &o, bool isRequired)
{
    const QJsonValue v = o.value(QLatin1String("id"));
    if (v.isUndefined()) {
        if (isRequired)
            reject(QStringLiteral("id is missing"));
        return {};
    }
    if (v.isString()) {
        // A goal's feedback, result or cancel names the goal by it: an empty one names none (and
        // a frame built from the message would leave it out).
        if (isRequired && v.toString().isEmpty())
            reject(QStringLiteral("id is empty"));
        return v.toString();
    }
    if (v.isDouble() && isIntegral(v.toDouble()))
        return QString::number(static_cast<int>(v.toDouble()));
    wrongType(QStringLiteral("id"), "a string or an integer", v);
}

QString normaliseName(QString name)
{
    if (!name.startsWith(u'/'))
        name.prepend(u'/');
    return name;
}

QString knownTopic(const QJsonObject &o)
{
    const QString name = normaliseName(nonEmptyString(o, "topic"));
    if (topicType(name).isEmpty())
        reject(QStringLiteral("unknown topic %1").arg(name));
    return name;
}

QString checkedType(const QJsonObject &o, const QString &topicName)
{
    const QString type = optionalString(o, "type");
    const QString expected = topicType(topicName);
    if (!type.isEmpty() && !sameInterfaceType(type, expected))
        reject(QStringLiteral("topic %1 has type %2, not %3").arg(topicName, expected, type));
    return expected;
}

QString knownAction(const QJsonObject &o)
{
    const QString name = normaliseName(nonEmptyString(o, "action"));
    if (name != QLatin1String(topic::navigateAction))
        reject(QStringLiteral("unknown action %1").arg(name));
    return name;
}

// ---- typed messages of the known topics ----

QJsonObject embeddedJson(const QJsonObject &msg, const QString &topicName)
{
    const QString data = requiredString(msg, "data", QStringLiteral("msg"));
    QJsonParseError err;
    const QJsonDocument doc = QJsonDocument::fromJson(data.toUtf8(), &err);
    if (err.error != QJsonParseError::NoError)
        reject(QStringLiteral("msg.data of %1 is not JSON: %2 at offset %3")
                   .arg(topicName, err.errorString())
                   .arg(err.offset));
    if (!doc.isObject())
        reject(QStringLiteral("msg.data of %1 must be a JSON object").arg(topicName));
    return doc.object();
}

double readStamp(const QJsonObject &header, const QString &path)
{
    if (!header.contains(QLatin1String("stamp")))
        return 0;
    const QJsonObject stamp = requiredObject(header, "stamp", path);
    const QString sp = joinPath(path, "stamp");
    const bool ros1 = stamp.contains(QLatin1String("secs"));
    const double sec = optionalNumber(stamp, ros1 ? "secs" : "sec", sp, 0);
    const double nsec = optionalNumber(stamp, ros1 ? "nsecs" : "nanosec", sp, 0);
    return sec + nsec * 1e-9;
}

QString readFrame(const QJsonObject &msg, const QString &path, double *stamp)
{
    if (!msg.contains(QLatin1String("header"))) {
        *stamp = 0;
        return {};
    }
    const QJsonObject header = requiredObject(msg, "header", path);
    const QString hp = joinPath(path, "header");
    *stamp = readStamp(header, hp);
    return optionalString(header, "frame_id", hp);
}

// geometry_msgs/msg/Pose, reduced to x, y and the yaw of its quaternion.
PlanarPose readPose(const QJsonObject &pose, const QString &path)
{
    const QJsonObject position = requiredObject(pose, "position", path);
    const QString pp = joinPath(path, "position");
    PlanarPose p;
    p.x = requiredNumber(position, "x", pp);
    p.y = requiredNumber(position, "y", pp);
    if (pose.contains(QLatin1String("orientation"))) {
        const QJsonObject q = requiredObject(pose, "orientation", path);
        const QString qp = joinPath(path, "orientation");
        const double qx = optionalNumber(q, "x", qp, 0), qy = optionalNumber(q, "y", qp, 0);
        const double qz = optionalNumber(q, "z", qp, 0), qw = optionalNumber(q, "w", qp, 1);
        p.yaw = std::atan2(2 * (qw * qz + qx * qy), 1 - 2 * (qy * qy + qz * qz));
    }
    return p;
}

RobotPose readRobotPose(const QJsonObject &msg)
{
    RobotPose r;
    r.frame = readFrame(msg, QStringLiteral("msg"), &r.stamp);
    const QJsonObject withCovariance = requiredObject(msg, "pose", QStringLiteral("msg"));
    const QJsonObject pose = requiredObject(withCovariance, "pose", QStringLiteral("msg.pose"));
    r.pose = readPose(pose, QStringLiteral("msg.pose.pose"));
    return r;
}

PathMessage readPath(const QJsonObject &msg)
{
    PathMessage path;
    double stamp = 0;
    path.frame = readFrame(msg, QStringLiteral("msg"), &stamp);
    const QJsonValue poses = required(msg, "poses", QStringLiteral("msg"));
    if (!poses.isArray())
        wrongType(QStringLiteral("msg.poses"), "an array", poses);
    const QJsonArray array = poses.toArray();
    path.poses.reserve(static_cast<size_t>(array.size()));
    for (qsizetype i = 0; i < array.size(); ++i) {
        const QString ip = QStringLiteral("msg.poses[%1]").arg(i);
        if (!array.at(i).isObject())
            wrongType(ip, "an object", array.at(i));
        path.poses.push_back(readPose(requiredObject(array.at(i).toObject(), "pose", ip),
                                      joinPath(ip, "pose")));
    }
    return path;
}

DetectionReport readDetection(const QJsonObject &msg)
{
    const QJsonObject d = embeddedJson(msg, QLatin1String(topic::detections));
    const QString path = QStringLiteral("detection");
    DetectionReport r;
    r.resident = nonEmptyString(d, "resident", path);
    r.region = nonEmptyString(d, "region", path);
    const QString time = requiredString(d, "time", path);
    const std::optional<double> t = parseTimeOfDay(time.toStdString());
    if (!t)
        reject(QStringLiteral("detection.time \"%1\" is not HH:MM[:SS]").arg(time));
    r.time = *t;
    return r;
}

PlanStatus readStatus(const QJsonObject &msg)
{
    const QJsonObject s = embeddedJson(msg, QLatin1String(topic::status));
    const QString path = QStringLiteral("status");
    PlanStatus r;
    r.planId = nonEmptyString(s, "plan_id", path);
    r.step = requiredInt(s, "step", path, 0);
    const QString state = requiredString(s, "state", path);
    for (auto st : {PlanStatus::State::Running, PlanStatus::State::Done,
                    PlanStatus::State::Cancelled, PlanStatus::State::Aborted})
        if (state == planStateName(st)) {
            r.state = st;
            return r;
        }
    reject(QStringLiteral("status.state \"%1\" is not running, done, cancelled or aborted").arg(state));
}

PlanMessage readPlan(const QJsonObject &msg)
{
    PlanMessage p;
    p.plan = embeddedJson(msg, QLatin1String(topic::plan));
    p.planId = nonEmptyString(p.plan, "plan_id", QStringLiteral("plan"));
    return p;
}

// rmf_lift_msgs' uint8 fields.
int readByte(const QJsonObject &o, const char *key, const QString &path)
{
    const int v = requiredInt(o, key, path, 0);
    if (v > 255)
        reject(QStringLiteral("%1 must be at most 255 (a uint8)").arg(joinPath(path, key)));
    return v;
}

double readTime(const QJsonObject &o, const char *key, const QString &path)
{
    if (!o.contains(QLatin1String(key)))
        return 0;
    const QJsonObject t = requiredObject(o, key, path);
    const QString tp = joinPath(path, key);
    return optionalNumber(t, "sec", tp, 0) + optionalNumber(t, "nanosec", tp, 0) * 1e-9;
}

LiftRequest readLiftRequest(const QJsonObject &msg)
{
    const QString path = QStringLiteral("msg");
    LiftRequest r;
    r.liftName = nonEmptyString(msg, "lift_name", path);
    r.requestTime = readTime(msg, "request_time", path);
    r.sessionId = nonEmptyString(msg, "session_id", path);
    r.requestType = readByte(msg, "request_type", path);
    r.destinationFloor = optionalString(msg, "destination_floor", path);
    r.doorState = msg.contains(QLatin1String("door_state")) ? readByte(msg, "door_state", path) : lift::doorOpen;
    if (r.requestType != lift::requestEndSession && r.destinationFloor.isEmpty())
        reject(QStringLiteral("msg.destination_floor must name a floor unless the request ends the session"));
    return r;
}

LiftState readLiftState(const QJsonObject &msg)
{
    const QString path = QStringLiteral("msg");
    LiftState s;
    s.liftTime = readTime(msg, "lift_time", path);
    s.liftName = nonEmptyString(msg, "lift_name", path);
    const QJsonValue floors = msg.value(QLatin1String("available_floors"));
    if (!floors.isUndefined() && !floors.isArray())
        wrongType(QStringLiteral("msg.available_floors"), "an array of strings", floors);
    for (const QJsonValue &f : floors.toArray()) {
        if (!f.isString())
            wrongType(QStringLiteral("msg.available_floors[]"), "a string", f);
        s.availableFloors.push_back(f.toString());
    }
    s.currentFloor = requiredString(msg, "current_floor", path);
    s.destinationFloor = optionalString(msg, "destination_floor", path);
    s.doorState = readByte(msg, "door_state", path);
    s.motionState = msg.contains(QLatin1String("motion_state")) ? readByte(msg, "motion_state", path) : lift::motionUnknown;
    // uint8[]: a base64 string as rosbridge sends it, or a list of bytes.
    const QJsonValue modes = msg.value(QLatin1String("available_modes"));
    if (modes.isString())
        for (char m : QByteArray::fromBase64(modes.toString().toLatin1()))
            s.availableModes.push_back(static_cast<unsigned char>(m));
    for (const QJsonValue &m : modes.toArray())
        if (m.isDouble())
            s.availableModes.push_back(m.toInt());
    s.currentMode = msg.contains(QLatin1String("current_mode")) ? readByte(msg, "current_mode", path) : lift::modeAgv;
    s.sessionId = optionalString(msg, "session_id", path);
    return s;
}

TopicPayload readPayload(const QString &topicName, const QJsonObject &msg)
{
    if (isLiftRequestTopic(topicName))
        return readLiftRequest(msg);
    if (isLiftStateTopic(topicName))
        return readLiftState(msg);
    if (topicName == QLatin1String(topic::initialPose))
        return InitialPose{readRobotPose(msg)};
    if (topicName == QLatin1String(topic::plan))
        return readPlan(msg);
    if (topicName == QLatin1String(topic::planPath))
        return readPath(msg);
    if (topicName == QLatin1String(topic::cancel))
        return CancelMessage{nonEmptyString(msg, "data", QStringLiteral("msg"))};
    if (topicName == QLatin1String(topic::pose))
        return readRobotPose(msg);
    if (topicName == QLatin1String(topic::detections))
        return readDetection(msg);
    return readStatus(msg);
}

// ---- ops ----

void readTopicOp(const QJsonObject &o, RosbridgeMessage &m)
{
    m.topic = knownTopic(o);
    switch (m.op) {
    case Op::Advertise:
        required(o, "type", {});
        m.type = checkedType(o, m.topic);
        break;
    case Op::Subscribe: {
        m.type = checkedType(o, m.topic);
        m.throttleRate = optionalInt(o, "throttle_rate", {}, 0, 0);
        m.queueLength = optionalInt(o, "queue_length", {}, 0, 0);
        optionalInt(o, "fragment_size", {}, 0, 1);
        const QString compression = optionalString(o, "compression");
        if (!compression.isEmpty() && compression != QLatin1String("none"))
            reject(QStringLiteral("compression %1 is not supported").arg(compression));
        break;
    }
    case Op::Publish:
        m.msg = requiredObject(o, "msg");
        m.payload = readPayload(m.topic, m.msg);
        break;
    default:
        break;
    }
}

void readActionOp(const QJsonObject &o, RosbridgeMessage &m)
{
    m.action = knownAction(o);
    switch (m.op) {
    case Op::SendActionGoal: {
        m.actionType = nonEmptyString(o, "action_type");
        if (!sameInterfaceType(m.actionType, QLatin1String(topic::navigateActionType)))
            reject(QStringLiteral("action %1 has type %2, not %3")
                       .arg(m.action, QLatin1String(topic::navigateActionType), m.actionType));
        const QJsonValue args = o.value(QLatin1String("args"));
        // The protocol text says a list; rosbridge and roslibjs send the goal as an object.
        if (args.isObject())
            m.args = args.toObject();
        else if (args.isArray() && args.toArray().size() == 1 && args.toArray().at(0).isObject())
            m.args = args.toArray().at(0).toObject();
        else if (!args.isUndefined())
            wrongType(QStringLiteral("args"), "an object", args);
        m.feedback = optionalBool(o, "feedback", false);
        break;
    }
    case Op::ActionFeedback:
        m.values = requiredObject(o, "values");
        break;
    case Op::ActionResult:
        // rosbridge: the GetResult's result object on success, the exception's text on failure.
        m.values = o.value(QLatin1String("values"));
        m.goalStatus = requiredInt(o, "status", {}, 0);
        m.result = requiredBool(o, "result");
        break;
    default:
        break;
    }
}

void readServiceOp(const QJsonObject &o, RosbridgeMessage &m)
{
    m.service = normaliseName(nonEmptyString(o, "service"));
    if (m.op == Op::CallService) {
        m.serviceType = optionalString(o, "type");
        // rosbridge takes the request as an object, a list of field values, or nothing.
        const QJsonValue args = o.value(QLatin1String("args"));
        if (args.isObject())
            m.args = args.toObject();
        else if (!args.isUndefined() && !args.isArray() && !args.isNull())
            wrongType(QStringLiteral("args"), "an object or a list", args);
        return;
    }
    m.values = o.value(QLatin1String("values"));
    m.result = requiredBool(o, "result");
}

void readStatusOp(const QJsonObject &o, RosbridgeMessage &m)
{
    m.level = requiredString(o, "level");
    static const QStringList levels = {QStringLiteral("info"), QStringLiteral("warning"),
                                       QStringLiteral("error"), QStringLiteral("none")};
    if (!levels.contains(m.level))
        reject(QStringLiteral("status level \"%1\" is not info, warning, error or none").arg(m.level));
    m.text = requiredString(o, "msg");
}

struct OpName
{
    Op op;
    const char *name;
};

constexpr OpName kOps[] = {
    {Op::Advertise, "advertise"},
    {Op::Unadvertise, "unadvertise"},
    {Op::Publish, "publish"},
    {Op::Subscribe, "subscribe"},
    {Op::Unsubscribe, "unsubscribe"},
    {Op::Status, "status"},
    {Op::SendActionGoal, "send_action_goal"},
    {Op::CancelActionGoal, "cancel_action_goal"},
    {Op::ActionFeedback, "action_feedback"},
    {Op::ActionResult, "action_result"},
    {Op::CallService, "call_service"},
    {Op::ServiceResponse, "service_response"},
};

Op readOp(const QJsonObject &o)
{
    const QString name = requiredString(o, "op");
    for (const OpName &entry : kOps)
        if (name == QLatin1String(entry.name))
            return entry.op;
    reject(QStringLiteral("unknown op \"%1\"").arg(name));
}

RosbridgeMessage readMessage(const QJsonObject &o)
{
    RosbridgeMessage m;
    m.op = readOp(o);
    const bool idRequired = m.op == Op::CancelActionGoal || m.op == Op::ActionFeedback
                            || m.op == Op::ActionResult;
    m.id = readId(o, idRequired);
    switch (m.op) {
    case Op::Advertise:
    case Op::Unadvertise:
    case Op::Publish:
    case Op::Subscribe:
    case Op::Unsubscribe:
        readTopicOp(o, m);
        break;
    case Op::Status:
        readStatusOp(o, m);
        break;
    case Op::SendActionGoal:
    case Op::CancelActionGoal:
    case Op::ActionFeedback:
    case Op::ActionResult:
        readActionOp(o, m);
        break;
    case Op::CallService:
    case Op::ServiceResponse:
        readServiceOp(o, m);
        break;
    }
    return m;
}

} // namespace

QString topicType(const QString &topicName)
{
    static const std::pair<const char *, const char *> kTopics[] = {
        {topic::plan, "std_msgs/msg/String"},
        {topic::planPath, "nav_msgs/msg/Path"},
        {topic::cancel, "std_msgs/msg/String"},
        {topic::pose, "geometry_msgs/msg/PoseWithCovarianceStamped"},
        {topic::detections, "std_msgs/msg/String"},
        {topic::status, "std_msgs/msg/String"},
        {topic::initialPose, "geometry_msgs/msg/PoseWithCovarianceStamped"},
    };
    for (const auto &[name, type] : kTopics)
        if (topicName == QLatin1String(name))
            return QString::fromLatin1(type);
    if (isLiftRequestTopic(topicName))
        return QStringLiteral("rmf_lift_msgs/msg/LiftRequest");
    if (isLiftStateTopic(topicName))
        return QStringLiteral("rmf_lift_msgs/msg/LiftState");
    return {};
}

bool isLiftRequestTopic(const QString &topicName)
{
    const QStringView last = QStringView(topicName).mid(topicName.lastIndexOf(u'/') + 1);
    return topicName.startsWith(u'/') && (last == u"lift_requests" || last == u"adapter_lift_requests");
}

QString liftTopicsProblem(const QString &requests, const QString &states)
{
    if (!isLiftRequestTopic(requests))
        return QStringLiteral("--lift-requests must be a topic whose last name is lift_requests or adapter_lift_requests");
    if (!isLiftStateTopic(states))
        return QStringLiteral("--lift-states must be a topic whose last name is lift_states");
    return {};
}

bool isLiftStateTopic(const QString &topicName)
{
    return topicName.startsWith(u'/') && QStringView(topicName).mid(topicName.lastIndexOf(u'/') + 1) == u"lift_states";
}

bool sameInterfaceType(const QString &given, const QString &expected)
{
    if (given == expected)
        return true;
    // "pkg/Name" against "pkg/msg/Name", "pkg/action/Name", "pkg/srv/Name".
    const QStringList g = given.split(u'/');
    const QStringList e = expected.split(u'/');
    return g.size() == 2 && e.size() == 3 && g.at(0) == e.at(0) && g.at(1) == e.at(2);
}

QString opName(Op op)
{
    for (const OpName &entry : kOps)
        if (entry.op == op)
            return QString::fromLatin1(entry.name);
    return {};
}

QString planStateName(PlanStatus::State state)
{
    switch (state) {
    case PlanStatus::State::Running: return QStringLiteral("running");
    case PlanStatus::State::Done: return QStringLiteral("done");
    case PlanStatus::State::Cancelled: return QStringLiteral("cancelled");
    case PlanStatus::State::Aborted: return QStringLiteral("aborted");
    }
    return {};
}

ParseResult parseRosbridgeFrame(const QByteArray &bytes)
{
    ParseResult result;
    if (bytes.size() > kMaxFrameBytes) {
        result.tooBig = true;
        result.error = QStringLiteral("frame of %1 bytes is over the 1 MiB limit").arg(bytes.size());
        return result;
    }
    QJsonParseError err;
    const QJsonDocument doc = QJsonDocument::fromJson(bytes, &err);
    if (err.error != QJsonParseError::NoError) {
        result.error = QStringLiteral("not JSON: %1 at offset %2").arg(err.errorString()).arg(err.offset);
        return result;
    }
    if (!doc.isObject()) {
        result.error = QStringLiteral("a rosbridge message must be a JSON object");
        return result;
    }
    const QJsonObject o = doc.object();
    const QJsonValue id = o.value(QLatin1String("id"));
    if (id.isString())
        result.id = id.toString();
    try {
        result.message = readMessage(o);
    } catch (const JsonFault &bad) {
        const QString op = o.value(QLatin1String("op")).toString();
        result.error = op.isEmpty() ? bad.why : op + QStringLiteral(": ") + bad.why;
    }
    return result;
}

} // namespace musb::robot
