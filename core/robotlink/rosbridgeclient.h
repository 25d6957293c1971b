#pragma once
// The app's side of the robot link (SPEC §11): a rosbridge v2 client over Qt WebSockets with an
// explicit connection state machine, reconnection with exponential back-off, pings to notice a
// dead peer, a bounded send queue, a bearer token and wss:// with a CA file or a pinned certificate.
//
// nav2 goals go on connections of their own, one per goal. rosbridge_server handles one
// connection's frames one at a time, and with its default send_action_goals_in_new_thread:=false
// a send_action_goal holds its connection until the goal ends; so on one shared connection the
// replan's cancel, the new plan and the new goal would wait for the whole first sweep. Cancels go
// on the main connection (rosbridge finds a goal by its id whichever connection sent it), and a
// goal that nav2 rejects (rosbridge then never answers) cannot block anything but its own socket.

#include "rosbridgemessage.h"

#include <QByteArray>
#include <QElapsedTimer>
#include <QJsonObject>
#include <QJsonValue>
#include <QObject>
#include <QString>
#include <QTimer>
#include <QUrl>

#include <deque>
#include <memory>
#include <optional>
#include <vector>

class QWebSocket;
class QSslError;

namespace musb::robot {

/// Why the link is down, typed, for a front-end to act on without reading the text.
struct LinkFailure final
{
    enum class Kind {
        None,
        BadSettings,  ///< the URL or the CA file: nothing to retry
        Refused,      ///< TCP connection refused: nothing listens there
        HostNotFound,
        Timeout,      ///< no answer to the connection or the upgrade in time
        Unauthorized, ///< HTTP 401 on the upgrade: the token
        Untrusted,    ///< TLS: the certificate is not trusted (fingerprint set)
        Tls,          ///< TLS: another handshake failure
        TooBig,       ///< closed with 1009
        Silent,       ///< no pong or message for deadAfterMs
        Closed,       ///< the robot closed the connection
        Network,      ///< any other socket error
    };
    Kind kind = Kind::None;
    QString text;            ///< one line for the user: "connection refused by 10.0.0.5:9090", …
    QByteArray fingerprint;  ///< Untrusted: the certificate's SHA-256, colon-separated hex
    /// Whether retrying can help without the user changing something.
    bool retryable() const
    {
        return kind != Kind::BadSettings && kind != Kind::Unauthorized && kind != Kind::Untrusted;
    }
};

/// How a nav2 goal ended, judged from rosbridge's action_result (status and result) or its silence.
struct GoalOutcome final
{
    enum class Kind {
        Succeeded, ///< status 4
        Canceled,  ///< status 5
        Aborted,   ///< status 6 (or any other final status): nav2 gave up on it
        Refused,   ///< result false (rosbridge could not send it) or no word at all for a while
    };
    QString goalId;
    Kind kind = Kind::Refused;
    int status = 0;
    QString why; ///< "nav2 aborted the goal: error 9103 …", "no feedback or result for 10 s …"
    bool failed() const { return kind == Kind::Aborted || kind == Kind::Refused; }
    /// Judges one action_result as rosbridge sends it.
    static GoalOutcome fromResult(const QString &goalId, int status, bool result, const QJsonValue &values);
};

/// How a log line of the link matters to the user.
enum class LogLevel { Info, Warning, Error };

/// Which nav2 release's NavigateThroughPoses goal layout to send, if any (SPEC §11).
enum class Nav2Layout { Off, Humble, Kilted };

/// "off", "humble", "kilted"; parseNav2Layout gives nullopt for anything else.
QString nav2LayoutName(Nav2Layout layout);
std::optional<Nav2Layout> parseNav2Layout(const QString &name);

/// Talks to one robot's rosbridge: connects, keeps the link up, publishes plans, reports what the
/// robot says. Never blocks; every network wait is a signal.
class RosbridgeClient final : public QObject
{
    Q_OBJECT

public:
    enum class State { Disconnected, Connecting, Ready };
    Q_ENUM(State)

    struct Settings final
    {
        QUrl url;                   ///< ws://HOST:PORT or wss://HOST:PORT; the only address contacted
        QByteArray token;           ///< sent as "Authorization: Bearer …" on the upgrade; empty: none
        QString caFile;             ///< wss: trust the CAs of this PEM file (instead of the system's)
        QByteArray pinnedSha256;    ///< wss: accept exactly the certificate with this SHA-256 (hex)
        Nav2Layout nav2 = Nav2Layout::Off;
        int pingIntervalMs = 2000;
        int deadAfterMs = 6000;     ///< no pong or message for this long: the robot is gone
        int connectTimeoutMs = 10000;
        int firstRetryMs = 500;
        int maxRetryMs = 30000;     ///< back-off cap
        int maxQueuedFrames = 256;  ///< oldest dropped beyond this
        int poseIntervalMs = 50;    ///< poseChanged at most this often (a flood is coalesced)
        /// A goal with neither feedback nor result for this long counts as refused: rosbridge
        /// never answers a goal that nav2 rejects, and nav2 sends feedback many times a second.
        int goalSilenceMs = 10000;
        /// SPEC §14: the app rides lifts over this link: it advertises the lift requests' topic
        /// and /initialpose and subscribes to the lift states' (a building's robot only).
        bool lifts = false;
        QString liftRequestsTopic = QString::fromLatin1(topic::liftRequests);
        QString liftStatesTopic = QString::fromLatin1(topic::liftStates);
    };

    /// Counters for the user and the tests.
    struct Stats final
    {
        quint64 posesReceived = 0;
        quint64 malformedDropped = 0; ///< frames from the robot that did not parse
        quint64 framesSent = 0;
        quint64 queueDropped = 0;     ///< frames dropped because the queue was full
        int reconnects = 0;
    };

    explicit RosbridgeClient(QObject *parent = nullptr);
    ~RosbridgeClient() override;

    void setSettings(const Settings &settings);
    const Settings &settings() const { return m_settings; }

    /// Starts connecting; keeps reconnecting with back-off until close().
    void open();
    /// Disconnects and stops reconnecting; queued frames are kept for the next open().
    void close();

    State state() const { return m_state; }
    /// Why the link last failed ("" if it never did): shown beside the status light.
    QString lastError() const { return m_lastFailure.text; }
    const LinkFailure &lastFailure() const { return m_lastFailure; }
    /// The delay before the next attempt while Disconnected and retrying (0 otherwise).
    int retryDelayMs() const { return m_retryDelayMs; }
    /// The back-off: firstMs · 2^attempt, capped at maxMs.
    static int backoffMs(int attempt, int firstMs, int maxMs);

    const Stats &stats() const { return m_stats; }
    int queuedFrames() const { return static_cast<int>(m_queue.size()); }
    bool hasPose() const { return m_hasPose; }
    const RobotPose &latestPose() const { return m_pose; }

    /// Publishes a plan on /musb/plan and its path on /musb/plan_path and, when goal is not empty,
    /// sends it as the navigate_through_poses goal with id goalIdFor(plan id), on a connection of
    /// its own; a goal still running is cancelled first. Queued while not Ready (a later plan
    /// replaces an earlier queued one). False if too big.
    bool dispatch(const PlanMessage &plan, const PathMessage &path, const QJsonObject &goal = {});
    /// Publishes the plan id on /musb/cancel and cancels its nav2 goal if one was sent.
    void cancel(const QString &planId);
    /// The nav2 goal of a plan: "musb-goal-<plan id>".
    static QString goalIdFor(const QString &planId);
    /// The goal under way (sent and not ended), or "".
    QString currentGoal() const { return m_goalId; }
    /// Goal connections open (the current goal's and those of cancelled goals not yet ended).
    int goalConnections() const { return static_cast<int>(m_goals.size()); }
    /// Rides lifts over this link from now on, as Settings::lifts does from the start, and keeps
    /// doing so whatever settings come after: advertises and subscribes the lift topics at once
    /// if the link is up, and on every connection after.
    void enableLifts();
    /// Sends any message (queued while not Ready); false if its frame is over 1 MiB.
    bool send(const RosbridgeMessage &message, const QString &replaceKey = {});

signals:
    void stateChanged(musb::robot::RosbridgeClient::State state);
    /// Connected, topics advertised and subscribed: re-dispatch the current plan now.
    void ready();
    void poseChanged(const musb::robot::RobotPose &pose);
    void detectionReceived(const musb::robot::DetectionReport &detection);
    void planStatusReceived(const musb::robot::PlanStatus &status);
    void feedbackReceived(const QString &goalId, const QJsonObject &values);
    /// An action_result as rosbridge sent it: status, result and values of any JSON type.
    void resultReceived(const QString &goalId, int goalStatus, bool success, const QJsonValue &values);
    /// A goal's send_action_goal was written on its own connection.
    void goalSent(const QString &goalId);
    /// A goal ended: its action_result judged, or its silence taken as a refusal.
    void goalEnded(const musb::robot::GoalOutcome &outcome);
    void liftStateReceived(const musb::robot::LiftState &state);
    /// A service_response: its id (as the call gave it), whether rosbridge got an answer, values.
    void serviceResponded(const QString &id, const QString &service, bool result, const QJsonValue &values);
    /// A rosbridge status op from the robot (e.g. its complaint about our message).
    void robotStatus(const QString &level, const QString &text);
    void log(musb::robot::LogLevel level, const QString &line);

private:
    struct Queued final
    {
        QByteArray frame;
        QString key; ///< a later frame with the same key replaces this one
    };

    struct GoalChannel; // one goal's own connection

    void connectNow();
    QWebSocket *newSocket(QString *failure);
    void onConnected();
    void sendLiftTopics();
    void onDisconnected();
    void onSocketError();
    void onSslErrors(QWebSocket *socket, const QList<QSslError> &errors, LinkFailure *into);
    LinkFailure describeSocketError(QWebSocket *socket) const;
    void openGoal(const QString &goalId, const QByteArray &frame);
    void onGoalMessage(GoalChannel *channel, const RosbridgeMessage &message);
    void endGoal(GoalChannel *channel, const GoalOutcome &outcome);
    void retireGoal(const QString &goalId);
    void dropGoal(GoalChannel *channel);
    void dropGoals();
    void onText(const QString &text);
    void handle(const RosbridgeMessage &message);
    void handlePayload(const RosbridgeMessage &message);
    void onPose(const RobotPose &pose);
    void emitPose();
    void onPingTimer();
    void fail(LinkFailure failure);
    void setState(State state);
    void scheduleRetry();
    void enqueue(QByteArray frame, const QString &replaceKey);
    void flush();
    void sendNow(const QByteArray &frame);
    void dropSocket();
    void say(LogLevel level, const QString &line) { emit log(level, line); }

    Settings m_settings;
    QWebSocket *m_socket = nullptr;
    State m_state = State::Disconnected;
    LinkFailure m_lastFailure;
    LinkFailure m_failure;          ///< why the current connection is failing, once known
    bool m_wanted = false;          ///< open() was called and close() not since
    bool m_liftsEnabled = false;    ///< enableLifts() was called: a building's search rides lifts
    int m_attempt = 0;              ///< failed attempts since the link was last Ready
    int m_retryDelayMs = 0;
    QTimer m_retryTimer;
    QTimer m_connectTimer;
    QTimer m_pingTimer;
    QTimer m_poseTimer;
    QElapsedTimer m_lastHeard;      ///< since the last pong or message from the robot
    QElapsedTimer m_lastPoseEmit;
    std::deque<Queued> m_queue;
    qint64 m_unsent = 0;            ///< bytes handed to the socket and not yet written (approximate)
    QString m_goalId;               ///< the nav2 goal in flight, if any
    QByteArray m_pendingGoal;       ///< its send_action_goal frame while the link is not Ready
    std::vector<std::unique_ptr<GoalChannel>> m_goals;
    RobotPose m_pose;
    bool m_hasPose = false;
    Stats m_stats;
};

} // namespace musb::robot
