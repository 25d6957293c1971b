#include "rosbridgeserver.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QSslServer>
#include <QSslSocket>
#include <QTcpServer>
#include <QTcpSocket>
#include <QTimer>
#include <QWebSocket>
#include <QSocketNotifier>
#include <QWebSocketServer>

#include <algorithm>
#include <cerrno>
#include <limits>

#ifdef Q_OS_UNIX
#include <sys/socket.h>
#include <unistd.h>
#endif

namespace musb::robot {

namespace {

constexpr qsizetype kMaxUpgradeHeader = 16 * 1024;
constexpr int kUpgradeTimeoutMs = 10000;
constexpr qint64 kMaxUnsentBytes = 4 * 1024 * 1024;

bool isRobotTopic(const QString &name)
{
    return name == QLatin1String(topic::pose) || name == QLatin1String(topic::detections)
           || name == QLatin1String(topic::status);
}

// Compares without an early exit, so that the time taken does not tell how much of a guess matched.
bool sameSecret(const QByteArray &a, const QByteArray &b)
{
    if (a.size() != b.size())
        return false;
    unsigned char diff = 0;
    for (qsizetype i = 0; i < a.size(); ++i)
        diff |= static_cast<unsigned char>(a[i] ^ b[i]);
    return diff == 0;
}

QString peerKey(const QHostAddress &address, quint16 port)
{
    return address.toString() + u'#' + QString::number(port);
}

constexpr int kDrainTimeoutMs = 10000;

} // namespace

int RosbridgeServer::Subscription::throttle() const
{
    int lowest = std::numeric_limits<int>::max();
    for (int ms : throttleMs)
        lowest = std::min(lowest, ms);
    return throttleMs.isEmpty() ? 0 : lowest;
}

RosbridgeServer::RosbridgeServer(QObject *parent)
    : QObject(parent)
    , m_ws(new QWebSocketServer(QStringLiteral("musb robot-sim"), QWebSocketServer::NonSecureMode, this))
{
    connect(m_ws, &QWebSocketServer::newConnection, this, &RosbridgeServer::onWebSocket);
}

RosbridgeServer::~RosbridgeServer()
{
    close();
}

bool RosbridgeServer::listen(const Options &options, QString *error)
{
    close();
    delete m_tcp;
    m_token = options.token;
    m_statusOps = options.statusOps;
    m_goalsInNewThread = options.goalsInNewThread;
    m_clock.start();
    if (options.tls) {
        auto *ssl = new QSslServer(this);
        ssl->setSslConfiguration(*options.tls);
        connect(ssl, &QSslServer::errorOccurred, this, [this](QSslSocket *, QAbstractSocket::SocketError) {
            emit log(QStringLiteral("a TLS handshake failed"));
        });
        m_tcp = ssl;
    } else {
        m_tcp = new QTcpServer(this);
    }
    // The token is checked on the HTTP upgrade before QWebSocketServer sees the connection, which
    // lets us answer 401 (QWebSocketServer itself can only drop a request it does not like).
    connect(m_tcp, &QTcpServer::pendingConnectionAvailable, this, &RosbridgeServer::onPendingConnection);
    if (!m_tcp->listen(options.address, options.port)) {
        if (error)
            *error = QStringLiteral("cannot listen on %1:%2: %3")
                         .arg(options.address.toString())
                         .arg(options.port)
                         .arg(m_tcp->errorString());
        return false;
    }
    return true;
}

void RosbridgeServer::close()
{
    if (m_tcp)
        m_tcp->close();
    const auto clients = m_clients;
    m_clients.clear();
    for (const Client &c : clients) {
        c.socket->disconnect(this);
        c.socket->abort();
        c.socket->deleteLater();
    }
}

bool RosbridgeServer::isListening() const
{
    return m_tcp && m_tcp->isListening();
}

quint16 RosbridgeServer::port() const
{
    return m_tcp ? m_tcp->serverPort() : 0;
}

QHostAddress RosbridgeServer::address() const
{
    return m_tcp ? m_tcp->serverAddress() : QHostAddress();
}

void RosbridgeServer::onPendingConnection()
{
    while (m_tcp->hasPendingConnections()) {
        QTcpSocket *socket = m_tcp->nextPendingConnection();
        auto *timeout = new QTimer(socket);
        timeout->setObjectName(QStringLiteral("musbUpgradeTimeout"));
        timeout->setSingleShot(true);
        connect(timeout, &QTimer::timeout, socket, &QTcpSocket::abort);
        timeout->start(kUpgradeTimeoutMs);
        // Connected with this as context, so that handing the socket over drops it: from then on
        // QWebSocketServer owns the socket.
        connect(socket, &QTcpSocket::disconnected, this, [socket] { socket->deleteLater(); });
        connect(socket, &QTcpSocket::readyRead, this, [this, socket] { readUpgrade(socket); });
        if (socket->bytesAvailable() > 0)
            readUpgrade(socket);
    }
}

void RosbridgeServer::readUpgrade(QTcpSocket *socket)
{
    // peek, not read: QWebSocketServer reads the same request again.
    const QByteArray head = socket->peek(kMaxUpgradeHeader + 4);
    const qsizetype end = head.indexOf("\r\n\r\n");
    if (end < 0) {
        if (head.size() > kMaxUpgradeHeader)
            refuse(socket, "431 Request Header Fields Too Large");
        return;
    }
    socket->disconnect(this);
    if (!m_token.isEmpty() && !authorised(head.left(end))) {
        emit log(QStringLiteral("refused a connection from %1: wrong or missing bearer token")
                     .arg(socket->peerAddress().toString()));
        refuse(socket, "401 Unauthorized");
        return;
    }
    delete socket->findChild<QTimer *>(QStringLiteral("musbUpgradeTimeout"));
    m_descriptors.insert(peerKey(socket->peerAddress(), socket->peerPort()), int(socket->socketDescriptor()));
    m_ws->handleConnection(socket);
}

bool RosbridgeServer::authorised(const QByteArray &header) const
{
    for (const QByteArray &line : header.split('\n')) {
        const qsizetype colon = line.indexOf(':');
        if (colon < 0 || line.left(colon).trimmed().toLower() != "authorization")
            continue;
        const QByteArray value = line.mid(colon + 1).trimmed();
        if (value.size() < 7 || value.left(7).toLower() != "bearer ")
            return false;
        return sameSecret(value.mid(7).trimmed(), m_token);
    }
    return false;
}

void RosbridgeServer::refuse(QTcpSocket *socket, const QByteArray &status)
{
    QByteArray reply = "HTTP/1.1 " + status + "\r\n";
    if (status.startsWith("401"))
        reply += "WWW-Authenticate: Bearer realm=\"musb\"\r\n";
    reply += "Content-Length: 0\r\nConnection: close\r\n\r\n";
    socket->disconnect(this);
    connect(socket, &QTcpSocket::disconnected, socket, &QObject::deleteLater);
    socket->write(reply);
    socket->disconnectFromHost(); // after the reply is written
}

void RosbridgeServer::onWebSocket()
{
    while (QWebSocket *socket = m_ws->nextPendingConnection()) {
        socket->setParent(this);
        socket->setMaxAllowedIncomingMessageSize(kMaxFrameBytes);
        socket->setMaxAllowedIncomingFrameSize(kMaxFrameBytes);
        const ClientId id = m_nextId++;
        Client client;
        client.socket = socket;
        m_clients.insert(id, client);
        // Qt sends the close frame and closes the TCP socket at once; data still arriving (the
        // rest of the oversize frame) then makes the kernel reset the connection, and the sender
        // reads 1006 instead of our 1009. Keep the socket open and drain it instead.
        connect(socket, &QWebSocket::aboutToClose, this, [this, socket] {
            if (socket->closeCode() == QWebSocketProtocol::CloseCodeTooMuchData)
                drainAfterClose(socket);
        });
        connect(socket, &QWebSocket::textMessageReceived, this,
                [this, id](const QString &text) { onText(id, text); });
        connect(socket, &QWebSocket::binaryMessageReceived, this, [this, id](const QByteArray &) {
            replyError(id, QStringLiteral("binary frames (CBOR) are not supported"), {});
        });
        connect(socket, &QWebSocket::bytesWritten, this, [this, id](qint64 n) {
            auto it = m_clients.find(id);
            if (it != m_clients.end())
                it->unsent = std::max<qint64>(0, it->unsent - n);
        });
        connect(socket, &QWebSocket::disconnected, this, [this, id, socket] {
            m_descriptors.remove(peerKey(socket->peerAddress(), socket->peerPort()));
            if (!m_clients.remove(id))
                return;
            emit log(QStringLiteral("client %1 disconnected (close code %2%3)")
                         .arg(id)
                         .arg(int(socket->closeCode()))
                         .arg(socket->closeReason().isEmpty() ? QString() : u' ' + socket->closeReason()));
            socket->deleteLater();
        });
        emit log(QStringLiteral("client %1 connected from %2").arg(id).arg(socket->peerAddress().toString()));
        emit clientConnected(id);
    }
}

void RosbridgeServer::drainAfterClose(QWebSocket *socket)
{
#ifdef Q_OS_UNIX
    const int fd = m_descriptors.value(peerKey(socket->peerAddress(), socket->peerPort()), -1);
    const int kept = fd >= 0 ? ::dup(fd) : -1; // the socket outlives Qt's close of its descriptor
    if (kept < 0)
        return;
    ::shutdown(kept, SHUT_WR); // after the close frame, which Qt has flushed
    auto *notifier = new QSocketNotifier(qintptr(kept), QSocketNotifier::Read, this);
    auto *timeout = new QTimer(notifier);
    timeout->setSingleShot(true);
    const auto done = [notifier, kept] {
        notifier->setEnabled(false);
        ::close(kept);
        notifier->deleteLater();
    };
    connect(timeout, &QTimer::timeout, notifier, done);
    connect(notifier, &QSocketNotifier::activated, notifier, [kept, done] {
        char buffer[65536];
        const ssize_t n = ::read(kept, buffer, sizeof buffer);
        if (n == 0 || (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR))
            done(); // the peer closed its side: everything was read, no reset
    });
    timeout->start(kDrainTimeoutMs);
#else
    Q_UNUSED(socket);
#endif
}

void RosbridgeServer::onText(ClientId client, const QString &text)
{
    auto it = m_clients.find(client);
    if (it == m_clients.end())
        return;
    // rosbridge: one frame at a time per connection; while a goal holds it, the rest waits.
    if (it->holding) {
        it->waiting.append(text);
        return;
    }
    process(client, text);
}

void RosbridgeServer::process(ClientId client, const QString &text)
{
    const ParseResult parsed = parseRosbridgeFrame(text.toUtf8());
    if (!parsed.ok()) {
        replyError(client, parsed.error, parsed.id);
        // A goal rosbridge cannot send (unknown type, fields that do not convert) still gets its
        // action_result: result false, values the exception's text.
        const QJsonObject o = QJsonDocument::fromJson(text.toUtf8()).object();
        if (o.value(QLatin1String("op")).toString() == QLatin1String("send_action_goal")
            && o.value(QLatin1String("action")).isString() && o.value(QLatin1String("action_type")).isString()) {
            RosbridgeMessage result = makeActionResult(parsed.id, goal_status::unknown, false, parsed.error);
            result.action = o.value(QLatin1String("action")).toString();
            if (auto it = m_clients.find(client); it != m_clients.end())
                sendFrame(*it, toFrame(result), false);
        }
        return;
    }
    handle(client, *parsed.message);
}

void RosbridgeServer::release(ClientId client)
{
    auto it = m_clients.find(client);
    if (it == m_clients.end())
        return;
    it->holding = false;
    it->heldBy.clear();
    while (true) {
        it = m_clients.find(client);
        if (it == m_clients.end() || it->holding || it->waiting.isEmpty())
            return;
        const QString next = it->waiting.takeFirst();
        process(client, next);
    }
}

bool RosbridgeServer::isHeld(ClientId client) const
{
    const auto it = m_clients.find(client);
    return it != m_clients.end() && it->holding;
}

QList<std::pair<QString, QString>> RosbridgeServer::topics() const
{
    QList<std::pair<QString, QString>> list;
    for (const char *t : {topic::pose, topic::detections, topic::status})
        list.append({QLatin1String(t), topicType(QLatin1String(t))});
    QStringList advertised(m_advertised.begin(), m_advertised.end());
    advertised.sort();
    for (const QString &t : advertised)
        list.append({t, topicType(t)});
    return list;
}

void RosbridgeServer::callService(ClientId client, const RosbridgeMessage &m)
{
    auto it = m_clients.find(client);
    if (it == m_clients.end())
        return;
    if (m_served.contains(m.service)) {
        emit received(client, m);
        return;
    }
    RosbridgeMessage reply;
    if (m.service == QLatin1String(topic::rosapiTopics)) {
        QJsonArray names, types;
        for (const auto &[name, type] : topics()) {
            names.append(name);
            types.append(type);
        }
        reply = makeServiceResponse(m.service, true, QJsonObject{{QStringLiteral("topics"), names}, {QStringLiteral("types"), types}}, m.id);
    } else {
        // rosbridge's InvalidServiceException, as its call_service sends it.
        const QString why = QStringLiteral("Service %1 does not exist").arg(m.service);
        emit log(QStringLiteral("client %1: call_service InvalidServiceException: %2").arg(client).arg(why));
        reply = makeServiceResponse(m.service, false, why, m.id);
    }
    sendFrame(*it, toFrame(reply), false);
}

void RosbridgeServer::handle(ClientId client, const RosbridgeMessage &m)
{
    auto it = m_clients.find(client);
    if (it == m_clients.end())
        return;
    switch (m.op) {
    case Op::Subscribe:
        it->subscriptions[m.topic].throttleMs.insert(m.id, m.throttleRate);
        break;
    case Op::Unsubscribe: {
        // rosbridge: an id drops that subscription only; no id drops them all.
        auto sub = it->subscriptions.find(m.topic);
        if (sub == it->subscriptions.end())
            break;
        if (m.id.isEmpty())
            sub->throttleMs.clear();
        else
            sub->throttleMs.remove(m.id);
        if (sub->throttleMs.isEmpty())
            it->subscriptions.erase(sub);
        break;
    }
    case Op::Advertise:
        if (isRobotTopic(m.topic))
            replyError(client, QStringLiteral("advertise: %1 is published by the robot").arg(m.topic), m.id);
        else
            m_advertised.insert(m.topic);
        break;
    case Op::Unadvertise:
        break;
    case Op::Publish:
        if (isRobotTopic(m.topic)) {
            replyError(client, QStringLiteral("publish: %1 is published by the robot").arg(m.topic), m.id);
            break;
        }
        publish(m.topic, m.msg); // rosbridge relays to every subscriber
        emit received(client, m);
        break;
    case Op::SendActionGoal:
        if (!m_goalsInNewThread) {
            it->holding = true;
            it->heldBy = m.id;
        }
        emit received(client, m);
        break;
    case Op::CancelActionGoal:
        emit received(client, m);
        break;
    case Op::CallService:
        callService(client, m);
        break;
    case Op::ActionFeedback:
    case Op::ActionResult:
    case Op::ServiceResponse:
        replyError(client, QStringLiteral("%1: the robot's action and service servers send these").arg(opName(m.op)), m.id);
        break;
    case Op::Status:
        emit log(QStringLiteral("client %1 says (%2): %3").arg(client).arg(m.level, m.text));
        break;
    }
}

void RosbridgeServer::replyError(ClientId client, const QString &why, const QString &id)
{
    emit log(QStringLiteral("client %1: dropped a message: %2").arg(client).arg(why));
    if (!m_statusOps)
        return; // ROS 2's rosbridge writes this to its own log only
    auto it = m_clients.find(client);
    if (it != m_clients.end())
        sendFrame(*it, toFrame(makeStatus(QStringLiteral("error"), why, id)), true);
}

void RosbridgeServer::publish(const QString &topicName, const QJsonObject &msg)
{
    const QByteArray frame = toFrame(makePublish(topicName, msg));
    const qint64 now = m_clock.elapsed();
    for (Client &c : m_clients) {
        auto sub = c.subscriptions.find(topicName);
        if (sub == c.subscriptions.end())
            continue;
        // rosbridge's ThrottleMessageHandler: a message within throttle_rate of the last is dropped.
        const int throttle = sub->throttle();
        if (throttle > 0 && sub->lastSentMs >= 0 && now - sub->lastSentMs < throttle)
            continue;
        sub->lastSentMs = now;
        sendFrame(c, frame, true);
    }
}

void RosbridgeServer::send(ClientId client, const RosbridgeMessage &message)
{
    auto it = m_clients.find(client);
    if (it == m_clients.end())
        return;
    sendFrame(*it, toFrame(message), false);
    if (message.op == Op::ActionResult && it->holding && it->heldBy == message.id)
        QTimer::singleShot(0, this, [this, client] { release(client); }); // not inside the owner's handler
}

void RosbridgeServer::broadcastRaw(const QByteArray &frame)
{
    for (Client &c : m_clients)
        sendFrame(c, frame, false);
}

void RosbridgeServer::sendFrame(Client &client, const QByteArray &frame, bool droppable)
{
    // A client that does not read must not make the robot's memory grow: drop what can be dropped.
    if (droppable && client.unsent > kMaxUnsentBytes) {
        ++m_dropped;
        return;
    }
    client.unsent += frame.size();
    client.socket->sendTextMessage(QString::fromUtf8(frame));
}

} // namespace musb::robot
