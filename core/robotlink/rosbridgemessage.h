#pragma once
// One rosbridge v2 frame as typed data (SPEC §11): the ops and topics M-USB speaks, parsed from
// bytes by a pure function that turns every malformed input into a clear error (it is fuzzed), and
// built back into compact JSON frames.

#include "model/types.h"

#include <QByteArray>
#include <QJsonObject>
#include <QJsonValue>
#include <QString>
#include <QStringList>

#include <optional>
#include <variant>
#include <vector>

namespace musb::robot {

/// Frames above 1 MiB are refused; a WebSocket peer closes with 1009 (SPEC §11).
constexpr qsizetype kMaxFrameBytes = 1024 * 1024;

enum class Op {
    Advertise,
    Unadvertise,
    Publish,
    Subscribe,
    Unsubscribe,
    Status,
    SendActionGoal,
    CancelActionGoal,
    ActionFeedback,
    ActionResult,
    CallService,
    ServiceResponse,
};

/// The topics and the nav2 action of SPEC §11, with their ROS 2 types.
namespace topic {
inline constexpr const char *plan = "/musb/plan";
inline constexpr const char *planPath = "/musb/plan_path";
inline constexpr const char *cancel = "/musb/cancel";
inline constexpr const char *pose = "/amcl_pose";
inline constexpr const char *detections = "/musb/detections";
inline constexpr const char *status = "/musb/status";
inline constexpr const char *navigateAction = "/navigate_through_poses";
inline constexpr const char *navigateActionType = "nav2_msgs/action/NavigateThroughPoses";
inline constexpr const char *rosapiTopics = "/rosapi/topics"; ///< rosapi_msgs/srv/Topics
/// SPEC §14: a lift adapter's topics (rmf_lift_msgs). Any topic whose last name is lift_requests
/// or adapter_lift_requests carries LiftRequest, and lift_states LiftState, so that a deployment
/// may put them under a namespace or use Open-RMF's /adapter_lift_requests.
inline constexpr const char *liftRequests = "/lift_requests";
inline constexpr const char *adapterLiftRequests = "/adapter_lift_requests";
inline constexpr const char *liftStates = "/lift_states";
inline constexpr const char *initialPose = "/initialpose";     ///< geometry_msgs/msg/PoseWithCovarianceStamped
inline constexpr const char *loadMap = "/map_server/load_map"; ///< nav2_msgs/srv/LoadMap
inline constexpr const char *loadMapType = "nav2_msgs/srv/LoadMap";
} // namespace topic

/// The constants of rmf_lift_msgs/msg/LiftRequest and LiftState, and nav2_msgs/srv/LoadMap.
namespace lift {
inline constexpr int requestEndSession = 0;
inline constexpr int requestAgvMode = 1;
inline constexpr int requestHumanMode = 2;
inline constexpr int doorClosed = 0;
inline constexpr int doorMoving = 1;
inline constexpr int doorOpen = 2;
inline constexpr int motionStopped = 0;
inline constexpr int motionUp = 1;
inline constexpr int motionDown = 2;
inline constexpr int motionUnknown = 3;
inline constexpr int modeHuman = 1;
inline constexpr int modeAgv = 2;
inline constexpr int modeOffline = 4;
inline constexpr int loadMapSuccess = 0;          ///< LoadMap.Response.RESULT_SUCCESS
inline constexpr int loadMapDoesNotExist = 1;     ///< RESULT_MAP_DOES_NOT_EXIST
inline constexpr int loadMapUndefinedFailure = 255;
} // namespace lift

/// action_msgs/msg/GoalStatus, as rosbridge's action_result carries it.
namespace goal_status {
inline constexpr int unknown = 0;
inline constexpr int succeeded = 4;
inline constexpr int canceled = 5;
inline constexpr int aborted = 6;
} // namespace goal_status

/// The ROS 2 type of a known topic ("std_msgs/msg/String", …), or an empty string.
QString topicType(const QString &topicName);
/// Whether a topic carries LiftRequest (its last name lift_requests or adapter_lift_requests) or
/// LiftState (lift_states).
bool isLiftRequestTopic(const QString &topicName);
bool isLiftStateTopic(const QString &topicName);
/// What is wrong with a pair of lift topics given on a command line or in settings ("" if
/// nothing), naming the option: "--lift-requests must be a topic whose last name is …".
QString liftTopicsProblem(const QString &requests, const QString &states);
/// Whether two spellings name the same interface: "std_msgs/String" (ROS 1 style, which rosbridge
/// still accepts) is "std_msgs/msg/String", "nav2_msgs/NavigateThroughPoses" is
/// "nav2_msgs/action/NavigateThroughPoses".
bool sameInterfaceType(const QString &given, const QString &expected);

/// A planar pose in a frame: what /amcl_pose, /musb/plan_path and nav2 goals carry.
struct PlanarPose final
{
    double x = 0;
    double y = 0;
    double yaw = 0; ///< radians, counter-clockwise from +x
};

/// /amcl_pose (geometry_msgs/msg/PoseWithCovarianceStamped), reduced to the plane.
struct RobotPose final
{
    PlanarPose pose;
    QString frame;
    double stamp = 0; ///< header stamp, seconds
};

/// /musb/detections: a resident seen in a region at a time of day.
struct DetectionReport final
{
    QString resident;
    QString region;
    Seconds time = 0;
};

/// /musb/status: how far the robot got with a plan.
struct PlanStatus final
{
    enum class State { Running, Done, Cancelled, Aborted };
    QString planId;
    int step = 0;
    State state = State::Running;
};

/// /musb/plan: the plan JSON of SPEC §10 with its plan_id.
struct PlanMessage final
{
    QString planId;
    QJsonObject plan;
};

/// /musb/plan_path (nav_msgs/msg/Path).
struct PathMessage final
{
    QString frame;
    std::vector<PlanarPose> poses;
};

/// /musb/cancel: the id of the plan to stop.
struct CancelMessage final
{
    QString planId;
};

/// rmf_lift_msgs/msg/LiftRequest: a requester asking a lift for a session, a floor, or the end.
struct LiftRequest final
{
    QString liftName;
    double requestTime = 0; ///< builtin_interfaces/Time, seconds
    QString sessionId;
    int requestType = lift::requestAgvMode;
    QString destinationFloor;
    int doorState = lift::doorOpen;
};

/// rmf_lift_msgs/msg/LiftState: where a lift's cabin is, its door, and whose session it serves.
struct LiftState final
{
    double liftTime = 0; ///< when the state was generated (the lift's clock), seconds
    QString liftName;
    QStringList availableFloors;
    QString currentFloor;
    QString destinationFloor;
    int doorState = lift::doorClosed;
    int motionState = lift::motionStopped;
    std::vector<int> availableModes;
    int currentMode = lift::modeAgv;
    QString sessionId;
};

/// /initialpose: where the robot is told it stands after a ride (a PoseWithCovarianceStamped).
struct InitialPose final
{
    RobotPose pose;
};

/// A publish's message, typed by its topic.
using TopicPayload = std::variant<std::monostate, PlanMessage, PathMessage, CancelMessage,
                                  RobotPose, DetectionReport, PlanStatus, LiftRequest, LiftState,
                                  InitialPose>;

/// One rosbridge operation; which members are meaningful depends on op.
struct RosbridgeMessage final
{
    Op op = Op::Status;
    QString id;            ///< optional on most ops (an integer id is kept as its decimal text)
    QString topic;         ///< advertise, unadvertise, publish, subscribe, unsubscribe
    QString type;          ///< advertise, subscribe: the topic's type
    QJsonObject msg;       ///< publish: the message as sent
    TopicPayload payload;  ///< publish: the same, typed
    int throttleRate = 0;  ///< subscribe, ms
    int queueLength = 0;   ///< subscribe
    QString level;         ///< status: "info", "warning", "error" or "none"
    QString text;          ///< status: its msg
    QString action;        ///< action ops
    QString actionType;    ///< send_action_goal
    QString service;       ///< call_service, service_response
    QString serviceType;   ///< call_service: the service's type, if given
    QJsonObject args;      ///< send_action_goal: the goal; call_service: the request
    bool feedback = false; ///< send_action_goal: whether feedback is wanted
    /// action_feedback: the feedback object; action_result, service_response: any JSON — the
    /// result object when `result` is true, rosbridge's error text (a string) when it is false.
    QJsonValue values;
    int goalStatus = 0;    ///< action_result: action_msgs/msg/GoalStatus (4 succeeded, 5 canceled, 6 aborted)
    bool result = false;   ///< action_result, service_response: whether rosbridge got an answer
};

/// What parsing one frame gave: a message, or why not (and the frame's id, to echo in a reply).
struct ParseResult final
{
    std::optional<RosbridgeMessage> message;
    QString error;
    QString id;
    bool tooBig = false;
    bool ok() const { return message.has_value(); }
};

/// Parses and validates one text frame. Pure: the same bytes always give the same result.
ParseResult parseRosbridgeFrame(const QByteArray &bytes);

/// The frame of a message, compact JSON. Publish sends msg (fill it with the encoders below).
QByteArray toFrame(const RosbridgeMessage &message);

/// The op's name on the wire ("publish", "send_action_goal", …).
QString opName(Op op);

// Builders of the frames the two sides send.
RosbridgeMessage makeAdvertise(const QString &topicName);
RosbridgeMessage makeSubscribe(const QString &topicName, const QString &id = {});
RosbridgeMessage makeUnsubscribe(const QString &topicName, const QString &id = {});
RosbridgeMessage makePublish(const QString &topicName, const QJsonObject &msg);
RosbridgeMessage makeStatus(const QString &level, const QString &text, const QString &id = {});
RosbridgeMessage makeSendActionGoal(const QString &goalId, const QJsonObject &goal);
RosbridgeMessage makeCancelActionGoal(const QString &goalId);
RosbridgeMessage makeActionFeedback(const QString &goalId, const QJsonObject &values);
RosbridgeMessage makeActionResult(const QString &goalId, int goalStatus, bool success,
                                  const QJsonValue &values = QJsonObject());
RosbridgeMessage makeCallService(const QString &service, const QJsonObject &args = {}, const QString &id = {},
                                 const QString &type = {});
RosbridgeMessage makeServiceResponse(const QString &service, bool success, const QJsonValue &values,
                                     const QString &id = {});

// Message encoders, the inverse of what the parser reads.
QJsonObject encodeString(const QString &data);                       ///< std_msgs/msg/String
QJsonObject encodePlan(const PlanMessage &plan);                     ///< data = plan JSON + plan_id
QJsonObject encodeCancel(const CancelMessage &cancel);
QJsonObject encodePose(const RobotPose &pose);                       ///< PoseWithCovarianceStamped
QJsonObject encodePoseStamped(const PlanarPose &pose, const QString &frame, double stamp = 0);
QJsonObject encodePath(const PathMessage &path);                     ///< nav_msgs/msg/Path
QJsonObject encodeDetection(const DetectionReport &detection);
QJsonObject encodeStatus(const PlanStatus &status);
QJsonObject encodeLiftRequest(const LiftRequest &request);           ///< rmf_lift_msgs/msg/LiftRequest
QJsonObject encodeLiftState(const LiftState &state);                 ///< rmf_lift_msgs/msg/LiftState
/// The robot told where it stands: the pose with RViz's "2D Pose Estimate" covariance.
QJsonObject encodeInitialPose(const RobotPose &pose);
QString planStateName(PlanStatus::State state);

} // namespace musb::robot
