#include "rosbridgeclient.h"

#include <QCryptographicHash>
#include <QFile>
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

QString goalIdFor(const QString &planId)
{
    return QStringLiteral("musb-goal-") + planId;
}

} // namespace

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
        fail(QStringLiteral("the robot did not answer within %1 s").arg(m_settings.connectTimeoutMs / 1000.0));
    });
    connect(&m_pingTimer, &QTimer::timeout, this, &RosbridgeClient::onPingTimer);
    connect(&m_poseTimer, &QTimer::timeout, this, &RosbridgeClient::emitPose);
}

RosbridgeClient::~RosbridgeClient()
{
    m_wanted = false;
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

void RosbridgeClient::connectNow()
{
    if (!m_wanted)
        return;
    dropSocket();
    m_retryDelayMs = 0;
    m_failure.clear();
    const QUrl &url = m_settings.url;
    if (!url.isValid() || (url.scheme() != u"ws" && url.scheme() != u"wss")) {
        m_lastError = QStringLiteral("the robot URL must be ws://HOST:PORT or wss://HOST:PORT");
        m_wanted = false;
        say(LogLevel::Error, m_lastError);
        setState(State::Disconnected);
        return;
    }
    m_socket = new QWebSocket(QString(), QWebSocketProtocol::VersionLatest, this);
    m_socket->setMaxAllowedIncomingMessageSize(kMaxFrameBytes);
    m_socket->setMaxAllowedIncomingFrameSize(kMaxFrameBytes);
    connect(m_socket, &QWebSocket::connected, this, &RosbridgeClient::onConnected);
    connect(m_socket, &QWebSocket::disconnected, this, &RosbridgeClient::onDisconnected);
    connect(m_socket, qOverload<QAbstractSocket::SocketError>(&QWebSocket::error), this,
            &RosbridgeClient::onSocketError);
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

    QNetworkRequest request(url);
    if (!m_settings.token.isEmpty())
        request.setRawHeader("Authorization", "Bearer " + m_settings.token);
    if (url.scheme() == u"wss") {
        QSslConfiguration tls = QSslConfiguration::defaultConfiguration();
        if (!m_settings.caFile.isEmpty()) {
            const QList<QSslCertificate> cas = QSslCertificate::fromPath(m_settings.caFile);
            if (cas.isEmpty()) {
                m_wanted = false;
                m_lastError = QStringLiteral("cannot read a CA certificate from %1").arg(m_settings.caFile);
                say(LogLevel::Error, m_lastError);
                dropSocket();
                return;
            }
            tls.setCaCertificates(cas);
        } else if (!m_settings.pinnedSha256.isEmpty()) {
            // With a pin, no CA vouches: every certificate goes through onSslErrors and the pin.
            tls.setCaCertificates({});
        }
        m_socket->setSslConfiguration(tls);
        connect(m_socket, &QWebSocket::sslErrors, this, &RosbridgeClient::onSslErrors);
    }
    setState(State::Connecting);
    say(LogLevel::Info, QStringLiteral("connecting to %1").arg(url.toDisplayString()));
    m_connectTimer.start(m_settings.connectTimeoutMs);
    m_socket->open(request);
}

void RosbridgeClient::onSslErrors(const QList<QSslError> &errors)
{
    const QSslCertificate cert = m_socket->sslConfiguration().peerCertificate();
    const QByteArray pin = normalisedFingerprint(m_settings.pinnedSha256);
    if (!pin.isEmpty() && !cert.isNull() && cert.digest(QCryptographicHash::Sha256).toHex() == pin) {
        m_socket->ignoreSslErrors();
        return;
    }
    QStringList why;
    for (const QSslError &e : errors)
        why << e.errorString();
    m_failure = QStringLiteral("the robot's certificate is not trusted (%1); its SHA-256 fingerprint is %2")
                      .arg(why.join(QStringLiteral("; ")), cert.isNull() ? QStringLiteral("unknown")
                                                                         : fingerprintText(cert));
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
    say(LogLevel::Info, QStringLiteral("connected to %1").arg(m_settings.url.toDisplayString()));
    setState(State::Ready);
    flush();
    emit ready();
}

void RosbridgeClient::onSocketError()
{
    if (!m_socket)
        return;
    const QString text = m_socket->errorString();
    // Qt reports a refused upgrade as "Unhandled http status code: 401 (Unauthorized)".
    if (text.contains(QLatin1String("401")))
        m_failure = QStringLiteral("the robot refused the token (HTTP 401)");
    else if (m_failure.isEmpty())
        m_failure = text;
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
        m_failure = QStringLiteral("a frame over 1 MiB: the link was closed with 1009");
    else if (m_failure.isEmpty())
        m_failure = QStringLiteral("the robot closed the connection (code %1)").arg(int(code));
    fail(m_failure);
}

void RosbridgeClient::fail(const QString &why)
{
    m_lastError = why;
    dropSocket();
    say(m_state == State::Ready ? LogLevel::Warning : LogLevel::Error,
        QStringLiteral("disconnected: %1").arg(why));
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
        fail(QStringLiteral("the robot did not answer for %1 s").arg(m_lastHeard.elapsed() / 1000));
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
        emit feedbackReceived(m.id, m.values);
        break;
    case Op::ActionResult:
        if (m.id == m_goalId)
            m_goalId.clear();
        emit resultReceived(m.id, m.goalStatus, m.result, m.values);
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
    if (planFrame.size() > kMaxFrameBytes || pathFrame.size() > kMaxFrameBytes) {
        say(LogLevel::Error, QStringLiteral("plan %1 is over the 1 MiB limit: not sent").arg(plan.planId));
        return false;
    }
    enqueue(std::move(planFrame), QStringLiteral("plan"));
    enqueue(std::move(pathFrame), QStringLiteral("path"));
    if (!goal.isEmpty()) {
        m_goalId = goalIdFor(plan.planId);
        send(makeSendActionGoal(m_goalId, goal), QStringLiteral("goal"));
    }
    say(LogLevel::Info, QStringLiteral("dispatched plan %1").arg(plan.planId));
    return true;
}

void RosbridgeClient::cancel(const QString &planId)
{
    send(makePublish(QLatin1String(topic::cancel), encodeCancel({planId})));
    if (m_goalId == goalIdFor(planId)) {
        send(makeCancelActionGoal(m_goalId));
        m_goalId.clear();
    }
}

} // namespace musb::robot
