#pragma once
// The app's side of the robot link (SPEC §11): a rosbridge v2 client over Qt WebSockets with an
// explicit connection state machine, reconnection with exponential back-off, pings to notice a
// dead peer, a bounded send queue, a bearer token and wss:// with a CA file or a pinned certificate.

#include "rosbridgemessage.h"

#include <QByteArray>
#include <QElapsedTimer>
#include <QJsonObject>
#include <QObject>
#include <QString>
#include <QTimer>
#include <QUrl>

#include <deque>
#include <optional>

class QWebSocket;
class QSslError;

namespace musb::robot {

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
    QString lastError() const { return m_lastError; }
    /// The delay before the next attempt while Disconnected and retrying (0 otherwise).
    int retryDelayMs() const { return m_retryDelayMs; }
    /// The back-off: firstMs · 2^attempt, capped at maxMs.
    static int backoffMs(int attempt, int firstMs, int maxMs);

    const Stats &stats() const { return m_stats; }
    int queuedFrames() const { return static_cast<int>(m_queue.size()); }
    bool hasPose() const { return m_hasPose; }
    const RobotPose &latestPose() const { return m_pose; }

    /// Publishes a plan on /musb/plan and its path on /musb/plan_path and, when goal is not empty,
    /// sends it as the navigate_through_poses goal with id "musb-goal-<plan id>".
    /// Queued while not Ready (a later plan replaces an earlier queued one). False if too big.
    bool dispatch(const PlanMessage &plan, const PathMessage &path, const QJsonObject &goal = {});
    /// Publishes the plan id on /musb/cancel and cancels its nav2 goal if one was sent.
    void cancel(const QString &planId);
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
    void resultReceived(const QString &goalId, int goalStatus, bool success, const QJsonObject &values);
    /// A rosbridge status op from the robot (e.g. its complaint about our message).
    void robotStatus(const QString &level, const QString &text);
    void log(musb::robot::LogLevel level, const QString &line);

private:
    struct Queued final
    {
        QByteArray frame;
        QString key; ///< a later frame with the same key replaces this one
    };

    void connectNow();
    void onConnected();
    void onDisconnected();
    void onSocketError();
    void onSslErrors(const QList<QSslError> &errors);
    void onText(const QString &text);
    void handle(const RosbridgeMessage &message);
    void handlePayload(const RosbridgeMessage &message);
    void onPose(const RobotPose &pose);
    void emitPose();
    void onPingTimer();
    void fail(const QString &why);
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
    QString m_lastError;
    QString m_failure;              ///< why the current connection is failing, once known
    bool m_wanted = false;          ///< open() was called and close() not since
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
    RobotPose m_pose;
    bool m_hasPose = false;
    Stats m_stats;
};

} // namespace musb::robot
