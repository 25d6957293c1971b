#include "rosbridgeclient.h"

#include <QCryptographicHash>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QNetworkRequest>
#include <QSslCertificate>
#include <QSslConfiguration>
#include <QSslError>
#include <QWebSocket>

#include <algorithm>

namespace musb::robot {

namespace {

constexpr qint64 kMaxUnsentBytes = 1024 * 1024;

QByteArray normalisedFingerprint(QByteArray hex)
{
    hex = hex.trimmed().toLower();
    hex.replace(':', "");
    if (hex.startsWith("sha256/"))
        hex = hex.mid(7);
    return hex;
}

QString fingerprintText(const QSslCertificate &cert)
{
    return QString::fromLatin1(cert.digest(QCryptographicHash::Sha256).toHex(':').toUpper());
}

QNetworkRequest upgradeRequest(const RosbridgeClient::Settings &settings)
{
    QNetworkRequest request(settings.url);
    if (!settings.token.isEmpty())
        request.setRawHeader("Authorization", "Bearer " + settings.token);
    return request;
}

QString hostPort(const QUrl &url)
{
    return QStringLiteral("%1:%2").arg(url.host()).arg(url.port(url.scheme() == u"wss" ? 443 : 80));
}

// nav2's result (Jazzy+: error_code, error_msg) in words, or "" (Humble's result is empty).
QString nav2Error(const QJsonValue &values)
{
    const QJsonObject o = values.toObject();
    const int code = o.value(QStringLiteral("error_code")).toInt();
    const QString msg = o.value(QStringLiteral("error_msg")).toString();
    if (code == 0 && msg.isEmpty())
        return {};
    return msg.isEmpty() ? QStringLiteral("error %1").arg(code) : QStringLiteral("error %1: %2").arg(code).arg(msg);
}

} // namespace

/// One goal's own WebSocket: opened for the goal, closed when it ends.
struct RosbridgeClient::GoalChannel final
{
    QString goalId;
    QByteArray frame;       ///< the send_action_goal, written once connected
    QWebSocket *socket = nullptr;
    QTimer silence;         ///< restarted by every word about the goal
    QTimer retire;          ///< a cancelled goal's connection is closed after this at the latest
    LinkFailure failure;    ///< e.g. an untrusted certificate on this socket
    bool cancelled = false; ///< superseded or cancelled by us: its end is no news
    bool sent = false;
};

GoalOutcome GoalOutcome::fromResult(const QString &goalId, int status, bool result, const QJsonValue &values)
{
    GoalOutcome o;
    o.goalId = goalId;
    o.status = status;
    if (!result) {
        // rosbridge could not send the goal (a field it cannot convert, an unknown action type):
        // values is the exception's text.
        o.kind = Kind::Refused;
        const QString text = values.isString() ? values.toString() : QString::fromUtf8(QJsonDocument(QJsonArray{values}).toJson(QJsonDocument::Compact));
        o.why = QStringLiteral("rosbridge could not send the goal: %1").arg(text);
        // The goal's layout is the other release's: say which nav2 setting fits the robot.
        if (text.contains(QLatin1String("nav_msgs/Goals")))
            o.why += QStringLiteral(" — the robot's nav2 is Kilted or later: set nav2 to kilted");
        else if (text.contains(QLatin1String("sequence<geometry_msgs/PoseStamped>")))
            o.why += QStringLiteral(" — the robot's nav2 is Humble or Jazzy: set nav2 to humble");
        return o;
    }
    const QString error = nav2Error(values);
    switch (status) {
    case goal_status::succeeded:
        o.kind = Kind::Succeeded;
        o.why = QStringLiteral("nav2 reached the goal's last pose");
        break;
    case goal_status::canceled:
        o.kind = Kind::Canceled;
        o.why = error.isEmpty() ? QStringLiteral("the goal was cancelled") : QStringLiteral("the goal was cancelled (%1)").arg(error);
        break;
    case goal_status::aborted:
        o.kind = Kind::Aborted;
        o.why = error.isEmpty() ? QStringLiteral("nav2 aborted the goal") : QStringLiteral("nav2 aborted the goal (%1)").arg(error);
        break;
    default:
        o.kind = Kind::Aborted;
        o.why = QStringLiteral("the goal ended with status %1%2").arg(status).arg(error.isEmpty() ? QString() : QStringLiteral(" (%1)").arg(error));
        break;
    }
    return o;
}

QString RosbridgeClient::goalIdFor(const QString &planId)
{
    return QStringLiteral("musb-goal-") + planId;
}

QString nav2LayoutName(Nav2Layout layout)
{
    switch (layout) {
    case Nav2Layout::Off: return QStringLiteral("off");
    case Nav2Layout::Humble: return QStringLiteral("humble");
    case Nav2Layout::Kilted: return QStringLiteral("kilted");
    }
    return {};
}

std::optional<Nav2Layout> parseNav2Layout(const QString &name)
{
    for (Nav2Layout l : {Nav2Layout::Off, Nav2Layout::Humble, Nav2Layout::Kilted})
        if (name == nav2LayoutName(l))
            return l;
    return std::nullopt;
}

RosbridgeClient::RosbridgeClient(QObject *parent)
    : QObject(parent)
{
    m_retryTimer.setSingleShot(true);
    m_connectTimer.setSingleShot(true);
    m_poseTimer.setSingleShot(true);
    connect(&m_retryTimer, &QTimer::timeout, this, &RosbridgeClient::connectNow);
    connect(&m_connectTimer, &QTimer::timeout, this, [this] {
        fail({LinkFailure::Kind::Timeout,
              QStringLiteral("no answer from %1 within %2 s").arg(hostPort(m_settings.url)).arg(m_settings.connectTimeoutMs / 1000.0),
              {}});
    });
    connect(&m_pingTimer, &QTimer::timeout, this, &RosbridgeClient::onPingTimer);
    connect(&m_poseTimer, &QTimer::timeout, this, &RosbridgeClient::emitPose);
}

RosbridgeClient::~RosbridgeClient()
{
    m_wanted = false;
    dropGoals();
    dropSocket();
}

void RosbridgeClient::setSettings(const Settings &settings)
{
    m_settings = settings;
}

int RosbridgeClient::backoffMs(int attempt, int firstMs, int maxMs)
{
    // Doubling from firstMs; the shift is bounded so that a long outage cannot overflow it.
    const qint64 delay = qint64(firstMs) << std::clamp(attempt, 0, 30);
    return int(std::min<qint64>(delay, maxMs));
}

void RosbridgeClient::open()
{
    m_wanted = true;
    m_attempt = 0;
    if (m_state == State::Disconnected)
        connectNow();
}

void RosbridgeClient::close()
{
    m_wanted = false;
    m_retryTimer.stop();
    m_retryDelayMs = 0;
    dropGoals();
    dropSocket();
    setState(State::Disconnected);
}

void RosbridgeClient::setState(State state)
{
    if (m_state == state)
        return;
    m_state = state;
    emit stateChanged(state);
}

void RosbridgeClient::dropSocket()
{
    m_connectTimer.stop();
    m_pingTimer.stop();
    if (!m_socket)
        return;
    QWebSocket *socket = m_socket;
    m_socket = nullptr;
    socket->disconnect(this);
    socket->abort();
    socket->deleteLater();
    m_unsent = 0;
}

QWebSocket *RosbridgeClient::newSocket(QString *failure)
{
    auto *socket = new QWebSocket(QString(), QWebSocketProtocol::VersionLatest, this);
    socket->setMaxAllowedIncomingMessageSize(kMaxFrameBytes);
    socket->setMaxAllowedIncomingFrameSize(kMaxFrameBytes);
    if (m_settings.url.scheme() == u"wss") {
        QSslConfiguration tls = QSslConfiguration::defaultConfiguration();
        if (!m_settings.caFile.isEmpty()) {
            const QList<QSslCertificate> cas = QSslCertificate::fromPath(m_settings.caFile);
            if (cas.isEmpty()) {
                *failure = QStringLiteral("cannot read a CA certificate from %1").arg(m_settings.caFile);
                delete socket;
                return nullptr;
            }
            tls.setCaCertificates(cas);
        } else if (!m_settings.pinnedSha256.isEmpty()) {
            // With a pin, no CA vouches: every certificate goes through onSslErrors and the pin.
            tls.setCaCertificates({});
        }
        socket->setSslConfiguration(tls);
    }
    return socket;
}

void RosbridgeClient::connectNow()
{
    if (!m_wanted)
        return;
    dropSocket();
    m_retryDelayMs = 0;
    m_failure = {};
    const QUrl &url = m_settings.url;
    const auto badSettings = [this](const QString &why) {
        m_lastFailure = {LinkFailure::Kind::BadSettings, why, {}};
        m_wanted = false;
        say(LogLevel::Error, why);
        setState(State::Disconnected);
    };
    if (!url.isValid() || (url.scheme() != u"ws" && url.scheme() != u"wss") || url.host().isEmpty()) {
        badSettings(QStringLiteral("the robot URL must be ws://HOST:PORT or wss://HOST:PORT"));
        return;
    }
    QString problem;
    m_socket = newSocket(&problem);
    if (!m_socket) {
        badSettings(problem);
        return;
    }
    connect(m_socket, &QWebSocket::connected, this, &RosbridgeClient::onConnected);
    connect(m_socket, &QWebSocket::disconnected, this, &RosbridgeClient::onDisconnected);
    connect(m_socket, qOverload<QAbstractSocket::SocketError>(&QWebSocket::error), this, &RosbridgeClient::onSocketError);
    connect(m_socket, &QWebSocket::textMessageReceived, this, &RosbridgeClient::onText);
    connect(m_socket, &QWebSocket::binaryMessageReceived, this, [this](const QByteArray &) {
        ++m_stats.malformedDropped;
        say(LogLevel::Warning, QStringLiteral("dropped a binary frame from the robot (CBOR is not used)"));
    });
    connect(m_socket, &QWebSocket::pong, this, [this] { m_lastHeard.restart(); });
    connect(m_socket, &QWebSocket::bytesWritten, this, [this](qint64 n) {
        m_unsent = std::max<qint64>(0, m_unsent - n);
        if (m_state == State::Ready)
            flush();
    });
    if (url.scheme() == u"wss") {
        QWebSocket *socket = m_socket;
        connect(m_socket, &QWebSocket::sslErrors, this, [this, socket](const QList<QSslError> &errors) {
            onSslErrors(socket, errors, &m_failure);
        });
    }
    setState(State::Connecting);
    say(LogLevel::Info, QStringLiteral("connecting to %1").arg(url.toDisplayString()));
    m_connectTimer.start(m_settings.connectTimeoutMs);
    m_socket->open(upgradeRequest(m_settings));
}

void RosbridgeClient::onSslErrors(QWebSocket *socket, const QList<QSslError> &errors, LinkFailure *into)
{
    const QSslCertificate cert = socket->sslConfiguration().peerCertificate();
    const QByteArray pin = normalisedFingerprint(m_settings.pinnedSha256);
    if (!pin.isEmpty() && !cert.isNull() && cert.digest(QCryptographicHash::Sha256).toHex() == pin) {
        socket->ignoreSslErrors();
        return;
    }
    QStringList why;
    for (const QSslError &e : errors)
        why << e.errorString();
    const QString fingerprint = cert.isNull() ? QString() : fingerprintText(cert);
    *into = {LinkFailure::Kind::Untrusted,
             QStringLiteral("TLS: the robot's certificate is not trusted (%1); its SHA-256 fingerprint is %2")
                 .arg(why.join(QStringLiteral("; ")), fingerprint.isEmpty() ? QStringLiteral("unknown") : fingerprint),
             fingerprint.toLatin1()};
}

LinkFailure RosbridgeClient::describeSocketError(QWebSocket *socket) const
{
    const QString where = hostPort(m_settings.url);
    const QString qt = socket->errorString();
    // Qt reports a refused upgrade as "Unhandled http status code: 401 (Unauthorized)", with the
    // error code of a refused connection: the text is all there is to tell them apart.
    if (qt.contains(QLatin1String("401")))
        return {LinkFailure::Kind::Unauthorized, QStringLiteral("the robot refused the token (HTTP 401)"), {}};
    switch (socket->error()) {
    case QAbstractSocket::ConnectionRefusedError:
        return {LinkFailure::Kind::Refused,
                QStringLiteral("connection refused by %1: nothing listens there (is rosbridge running?)").arg(where), {}};
    case QAbstractSocket::HostNotFoundError:
        return {LinkFailure::Kind::HostNotFound, QStringLiteral("host not found: %1").arg(m_settings.url.host()), {}};
    case QAbstractSocket::SocketTimeoutError:
        return {LinkFailure::Kind::Timeout, QStringLiteral("no answer from %1").arg(where), {}};
    case QAbstractSocket::SslHandshakeFailedError:
    case QAbstractSocket::SslInternalError:
    case QAbstractSocket::SslInvalidUserDataError:
        return {LinkFailure::Kind::Tls, QStringLiteral("TLS: %1").arg(qt), {}};
    case QAbstractSocket::RemoteHostClosedError:
        return {LinkFailure::Kind::Closed, QStringLiteral("%1 closed the connection").arg(where), {}};
    case QAbstractSocket::NetworkError:
        return {LinkFailure::Kind::Network, QStringLiteral("network error reaching %1: %2").arg(where, qt), {}};
    default:
        return {LinkFailure::Kind::Network, qt, {}};
    }
}

void RosbridgeClient::onConnected()
{
    m_connectTimer.stop();
    m_attempt = 0;
    m_lastHeard.start();
    m_pingTimer.start(m_settings.pingIntervalMs);
    for (const char *t : {topic::plan, topic::planPath, topic::cancel})
        sendNow(toFrame(makeAdvertise(QLatin1String(t))));
    for (const char *t : {topic::pose, topic::detections, topic::status})
        sendNow(toFrame(makeSubscribe(QLatin1String(t), QStringLiteral("musb:") + QLatin1String(t))));
    if (m_settings.lifts || m_liftsEnabled)
        sendLiftTopics();
    say(LogLevel::Info, QStringLiteral("connected to %1").arg(m_settings.url.toDisplayString()));
    setState(State::Ready);
    flush();
    if (!m_pendingGoal.isEmpty() && !m_goalId.isEmpty())
        openGoal(m_goalId, std::exchange(m_pendingGoal, {}));
    emit ready();
}

void RosbridgeClient::sendLiftTopics()
{
    for (const QString &t : {m_settings.liftRequestsTopic, QString::fromLatin1(topic::initialPose)})
        sendNow(toFrame(makeAdvertise(t)));
    sendNow(toFrame(makeSubscribe(m_settings.liftStatesTopic, QStringLiteral("musb:") + m_settings.liftStatesTopic)));
}

void RosbridgeClient::enableLifts()
{
    const bool before = m_settings.lifts || m_liftsEnabled;
    m_liftsEnabled = true;
    if (!before && m_state == State::Ready)
        sendLiftTopics();
}

void RosbridgeClient::onSocketError()
{
    if (!m_socket)
        return;
    if (m_failure.kind == LinkFailure::Kind::None)
        m_failure = describeSocketError(m_socket);
    else if (m_failure.kind != LinkFailure::Kind::Untrusted) {
        const LinkFailure described = describeSocketError(m_socket);
        if (described.kind == LinkFailure::Kind::Unauthorized)
            m_failure = described;
    }
    // A connection that never came up may not report disconnected(): give up on it now.
    if (m_state == State::Connecting)
        fail(m_failure);
}

void RosbridgeClient::onDisconnected()
{
    if (!m_socket)
        return;
    const auto code = m_socket->closeCode();
    if (code == QWebSocketProtocol::CloseCodeTooMuchData)
        m_failure = {LinkFailure::Kind::TooBig, QStringLiteral("a frame over 1 MiB: the link was closed with 1009"), {}};
    else if (m_failure.kind == LinkFailure::Kind::None && m_state == State::Connecting
             && m_socket->error() != QAbstractSocket::UnknownSocketError)
        m_failure = describeSocketError(m_socket); // e.g. refused: disconnected() before the error
    else if (m_failure.kind == LinkFailure::Kind::None)
        m_failure = {LinkFailure::Kind::Closed,
                     m_state == State::Connecting
                         ? QStringLiteral("%1 closed the connection before the WebSocket upgrade").arg(hostPort(m_settings.url))
                         : QStringLiteral("the robot closed the connection (code %1)").arg(int(code)),
                     {}};
    fail(m_failure);
}

void RosbridgeClient::fail(LinkFailure failure)
{
    m_lastFailure = std::move(failure);
    dropSocket();
    // The goals' connections go with the link: the follower sends its plan again when it is back.
    dropGoals();
    say(m_state == State::Ready ? LogLevel::Warning : LogLevel::Error,
        QStringLiteral("disconnected: %1").arg(m_lastFailure.text));
    scheduleRetry(); // first, so that listeners of stateChanged see the delay
    setState(State::Disconnected);
}

void RosbridgeClient::scheduleRetry()
{
    if (!m_wanted)
        return;
    m_retryDelayMs = backoffMs(m_attempt++, m_settings.firstRetryMs, m_settings.maxRetryMs);
    ++m_stats.reconnects;
    say(LogLevel::Info, QStringLiteral("retrying in %1 s").arg(m_retryDelayMs / 1000.0));
    m_retryTimer.start(m_retryDelayMs);
}

void RosbridgeClient::onPingTimer()
{
    if (!m_socket || m_state != State::Ready)
        return;
    if (m_lastHeard.elapsed() > m_settings.deadAfterMs) {
        fail({LinkFailure::Kind::Silent, QStringLiteral("the robot did not answer for %1 s").arg(m_lastHeard.elapsed() / 1000), {}});
        return;
    }
    m_socket->ping();
}

void RosbridgeClient::onText(const QString &text)
{
    m_lastHeard.restart();
    const ParseResult parsed = parseRosbridgeFrame(text.toUtf8());
    if (!parsed.ok()) {
        ++m_stats.malformedDropped;
        say(LogLevel::Warning, QStringLiteral("dropped a message from the robot: %1").arg(parsed.error));
        return;
    }
    handle(*parsed.message);
}

void RosbridgeClient::handle(const RosbridgeMessage &m)
{
    switch (m.op) {
    case Op::Publish:
        handlePayload(m);
        break;
    case Op::Status:
        say(m.level == u"error" ? LogLevel::Error : m.level == u"warning" ? LogLevel::Warning : LogLevel::Info,
            QStringLiteral("robot: %1").arg(m.text));
        emit robotStatus(m.level, m.text);
        break;
    case Op::ActionFeedback:
    case Op::ActionResult: {
        // With send_action_goals_in_new_thread a server may answer on any connection.
        const auto it = std::find_if(m_goals.begin(), m_goals.end(), [&](const auto &c) { return c->goalId == m.id; });
        if (it != m_goals.end()) {
            onGoalMessage(it->get(), m);
        } else if (m.op == Op::ActionFeedback) {
            emit feedbackReceived(m.id, m.values.toObject());
        } else {
            emit resultReceived(m.id, m.goalStatus, m.result, m.values);
            if (m.id == m_goalId) {
                m_goalId.clear();
                emit goalEnded(GoalOutcome::fromResult(m.id, m.goalStatus, m.result, m.values));
            }
        }
        break;
    }
    case Op::ServiceResponse:
        emit serviceResponded(m.id, m.service, m.result, m.values);
        break;
    default:
        ++m_stats.malformedDropped;
        say(LogLevel::Warning, QStringLiteral("dropped a %1 from the robot: the app does not serve it").arg(opName(m.op)));
        break;
    }
}

void RosbridgeClient::handlePayload(const RosbridgeMessage &m)
{
    if (const auto *pose = std::get_if<RobotPose>(&m.payload))
        onPose(*pose);
    else if (const auto *d = std::get_if<DetectionReport>(&m.payload))
        emit detectionReceived(*d);
    else if (const auto *s = std::get_if<PlanStatus>(&m.payload))
        emit planStatusReceived(*s);
    else if (const auto *l = std::get_if<LiftState>(&m.payload); l && m.topic == m_settings.liftStatesTopic)
        emit liftStateReceived(*l);
    // The app's own topics come back only to other subscribers; nothing to do with them here.
}

void RosbridgeClient::onPose(const RobotPose &pose)
{
    // A flood of poses costs one assignment each; listeners hear at most one per poseIntervalMs.
    ++m_stats.posesReceived;
    m_pose = pose;
    m_hasPose = true;
    if (m_poseTimer.isActive())
        return;
    if (!m_lastPoseEmit.isValid() || m_lastPoseEmit.elapsed() >= m_settings.poseIntervalMs)
        emitPose();
    else
        m_poseTimer.start(int(m_settings.poseIntervalMs - m_lastPoseEmit.elapsed()));
}

void RosbridgeClient::emitPose()
{
    m_lastPoseEmit.start();
    emit poseChanged(m_pose);
}

bool RosbridgeClient::send(const RosbridgeMessage &message, const QString &replaceKey)
{
    QByteArray frame = toFrame(message);
    if (frame.size() > kMaxFrameBytes) {
        say(LogLevel::Error, QStringLiteral("not sent: a %1 of %2 bytes is over the 1 MiB limit")
                                 .arg(opName(message.op)).arg(frame.size()));
        return false;
    }
    enqueue(std::move(frame), replaceKey);
    return true;
}

void RosbridgeClient::enqueue(QByteArray frame, const QString &replaceKey)
{
    if (!replaceKey.isEmpty())
        std::erase_if(m_queue, [&](const Queued &q) { return q.key == replaceKey; });
    m_queue.push_back({std::move(frame), replaceKey});
    while (int(m_queue.size()) > m_settings.maxQueuedFrames) {
        m_queue.pop_front();
        ++m_stats.queueDropped;
        say(LogLevel::Warning, QStringLiteral("the send queue is full: dropped the oldest message"));
    }
    if (m_state == State::Ready)
        flush();
}

void RosbridgeClient::flush()
{
    while (!m_queue.empty() && m_state == State::Ready && m_unsent < kMaxUnsentBytes) {
        Queued q = std::move(m_queue.front());
        m_queue.pop_front();
        sendNow(q.frame);
    }
}

void RosbridgeClient::sendNow(const QByteArray &frame)
{
    m_unsent += frame.size();
    ++m_stats.framesSent;
    m_socket->sendTextMessage(QString::fromUtf8(frame));
}

bool RosbridgeClient::dispatch(const PlanMessage &plan, const PathMessage &path, const QJsonObject &goal)
{
    // Each frame is serialised once: a replan's time to the robot is mostly this (SPEC: ≤ 50 ms).
    QByteArray planFrame = toFrame(makePublish(QLatin1String(topic::plan), encodePlan(plan)));
    QByteArray pathFrame = toFrame(makePublish(QLatin1String(topic::planPath), encodePath(path)));
    QByteArray goalFrame;
    const QString goalId = goalIdFor(plan.planId);
    if (!goal.isEmpty())
        goalFrame = toFrame(makeSendActionGoal(goalId, goal));
    if (planFrame.size() > kMaxFrameBytes || pathFrame.size() > kMaxFrameBytes || goalFrame.size() > kMaxFrameBytes) {
        say(LogLevel::Error, QStringLiteral("plan %1 is over the 1 MiB limit: not sent").arg(plan.planId));
        return false;
    }
    if (!m_goalId.isEmpty() && m_goalId != goalId)
        retireGoal(m_goalId); // cancelled on the main connection, before the new plan
    enqueue(std::move(planFrame), QStringLiteral("plan"));
    enqueue(std::move(pathFrame), QStringLiteral("path"));
    if (!goalFrame.isEmpty()) {
        // The same goal again (after a reconnect) replaces its old connection.
        const auto same = std::find_if(m_goals.begin(), m_goals.end(), [&](const auto &c) { return c->goalId == goalId; });
        if (same != m_goals.end())
            dropGoal(same->get());
        m_goalId = goalId;
        if (m_state == State::Ready)
            openGoal(goalId, goalFrame);
        else
            m_pendingGoal = std::move(goalFrame);
    }
    say(LogLevel::Info, QStringLiteral("dispatched plan %1").arg(plan.planId));
    return true;
}

void RosbridgeClient::cancel(const QString &planId)
{
    send(makePublish(QLatin1String(topic::cancel), encodeCancel({planId})));
    if (m_goalId == goalIdFor(planId))
        retireGoal(m_goalId);
}

// ---- goals on connections of their own ----

void RosbridgeClient::openGoal(const QString &goalId, const QByteArray &frame)
{
    QString problem;
    QWebSocket *socket = newSocket(&problem);
    if (!socket) {
        endGoal(nullptr, {goalId, GoalOutcome::Kind::Refused, 0, problem});
        return;
    }
    auto channel = std::make_unique<GoalChannel>();
    GoalChannel *c = channel.get();
    c->goalId = goalId;
    c->frame = frame;
    c->socket = socket;
    c->silence.setSingleShot(true);
    c->retire.setSingleShot(true);
    connect(&c->silence, &QTimer::timeout, this, [this, c] {
        const double s = m_settings.goalSilenceMs / 1000.0;
        endGoal(c, {c->goalId, GoalOutcome::Kind::Refused, 0,
                    c->sent ? QStringLiteral("no feedback or result for %1 s: the robot did not take the goal "
                                             "(rosbridge says nothing when nav2 rejects one)").arg(s)
                            : QStringLiteral("the goal's connection did not come up within %1 s").arg(s)});
    });
    connect(&c->retire, &QTimer::timeout, this, [this, c] { dropGoal(c); });
    connect(socket, &QWebSocket::connected, this, [this, c] {
        c->socket->sendTextMessage(QString::fromUtf8(c->frame));
        c->sent = true;
        ++m_stats.framesSent;
        c->silence.start(m_settings.goalSilenceMs);
        emit goalSent(c->goalId);
    });
    connect(socket, &QWebSocket::textMessageReceived, this, [this, c](const QString &text) {
        const ParseResult parsed = parseRosbridgeFrame(text.toUtf8());
        if (parsed.ok()) {
            onGoalMessage(c, *parsed.message);
            return;
        }
        ++m_stats.malformedDropped;
        say(LogLevel::Warning, QStringLiteral("dropped a message from the robot: %1").arg(parsed.error));
    });
    const auto lost = [this, c] {
        if (c->cancelled) {
            dropGoal(c);
            return;
        }
        LinkFailure f = c->failure.kind != LinkFailure::Kind::None ? c->failure : describeSocketError(c->socket);
        if (c->socket->closeCode() == QWebSocketProtocol::CloseCodeTooMuchData)
            f.text = QStringLiteral("a frame over 1 MiB: closed with 1009");
        // The main link down too: the follower dispatches again once it is back.
        if (m_state != State::Ready) {
            dropGoal(c);
            return;
        }
        endGoal(c, {c->goalId, GoalOutcome::Kind::Refused, 0, QStringLiteral("the goal's connection failed: %1").arg(f.text)});
    };
    connect(socket, &QWebSocket::disconnected, this, lost);
    connect(socket, qOverload<QAbstractSocket::SocketError>(&QWebSocket::error), this, [c, lost] {
        if (c->socket->state() != QAbstractSocket::ConnectedState)
            lost();
    });
    if (m_settings.url.scheme() == u"wss")
        connect(socket, &QWebSocket::sslErrors, this, [this, c](const QList<QSslError> &errors) {
            onSslErrors(c->socket, errors, &c->failure);
        });
    m_goals.push_back(std::move(channel));
    c->silence.start(m_settings.goalSilenceMs); // the connection itself, until the goal is sent
    socket->open(upgradeRequest(m_settings));
}

void RosbridgeClient::onGoalMessage(GoalChannel *c, const RosbridgeMessage &m)
{
    if (m.op == Op::ActionFeedback && m.id == c->goalId) {
        if (!c->cancelled)
            c->silence.start(m_settings.goalSilenceMs);
        emit feedbackReceived(m.id, m.values.toObject());
    } else if (m.op == Op::ActionResult && m.id == c->goalId) {
        emit resultReceived(m.id, m.goalStatus, m.result, m.values);
        endGoal(c, GoalOutcome::fromResult(m.id, m.goalStatus, m.result, m.values));
    } else if (m.op == Op::Status) {
        say(LogLevel::Warning, QStringLiteral("robot, about goal %1: %2").arg(c->goalId, m.text));
    }
}

void RosbridgeClient::endGoal(GoalChannel *c, const GoalOutcome &outcome)
{
    const bool news = !c || !c->cancelled;
    if (c)
        dropGoal(c);
    if (outcome.goalId == m_goalId)
        m_goalId.clear();
    if (!news)
        return; // a goal we cancelled or replaced: its end was asked for
    say(outcome.failed() ? LogLevel::Warning : LogLevel::Info,
        QStringLiteral("goal %1: %2").arg(outcome.goalId, outcome.why));
    emit goalEnded(outcome);
}

void RosbridgeClient::retireGoal(const QString &goalId)
{
    // The cancel goes on the main connection: the goal's own may be held by the running goal.
    send(makeCancelActionGoal(goalId));
    if (m_goalId == goalId) {
        m_goalId.clear();
        m_pendingGoal.clear();
    }
    for (const auto &c : m_goals)
        if (c->goalId == goalId && !c->cancelled) {
            c->cancelled = true;
            c->silence.stop();
            c->retire.start(std::max(1000, m_settings.goalSilenceMs)); // its action_result, or give up
        }
}

void RosbridgeClient::dropGoal(GoalChannel *c)
{
    const auto it = std::find_if(m_goals.begin(), m_goals.end(), [c](const auto &p) { return p.get() == c; });
    if (it == m_goals.end())
        return;
    std::unique_ptr<GoalChannel> owned = std::move(*it);
    m_goals.erase(it);
    owned->silence.stop();
    owned->retire.stop();
    owned->socket->disconnect(this);
    owned->socket->abort();
    owned->socket->deleteLater();
    // Deleted later too: this may run inside one of the channel's own timers or sockets' signals.
    QTimer::singleShot(0, this, [keep = std::shared_ptr<GoalChannel>(std::move(owned))] {});
}

void RosbridgeClient::dropGoals()
{
    while (!m_goals.empty())
        dropGoal(m_goals.back().get());
}

} // namespace musb::robot
