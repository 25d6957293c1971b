#pragma once
// The robot side of the link as a transport: a rosbridge v2 WebSocket server for the topics of
// SPEC §11 that checks the bearer token on the upgrade (HTTP 401), speaks wss:// when given a
// certificate, and behaves as ROS 2's rosbridge_server does (read from its ros2 branch): each
// connection's frames are handled one at a time, and a send_action_goal holds its connection
// until the goal's action_result unless goalsInNewThread (send_action_goals_in_new_thread);
// subscriptions are kept per id with throttle_rate; call_service gets a service_response (result
// false for a service that does not exist); bad frames are only logged, as rosbridge logs them,
// unless statusOps; a frame over 1 MiB gets the 1009 close frame and the rest is drained, so that
// the sender reads 1009 rather than a reset connection.

#include "rosbridgemessage.h"

#include <QByteArray>
#include <QElapsedTimer>
#include <QList>
#include <QHash>
#include <QHostAddress>
#include <QObject>
#include <QSet>
#include <QSslConfiguration>

#include <optional>

class QTcpServer;
class QTcpSocket;
class QWebSocket;
class QWebSocketServer;

namespace musb::robot {

/// A rosbridge server: relays publishes to subscribers and hands the robot's own ops to its owner.
class RosbridgeServer final : public QObject
{
    Q_OBJECT

public:
    using ClientId = quint64;

    struct Options final
    {
        QHostAddress address = QHostAddress::LocalHost; ///< loopback unless told otherwise
        quint16 port = 9090;                             ///< 0: any free port
        QByteArray token;                                ///< required bearer token; empty: none
        std::optional<QSslConfiguration> tls;            ///< wss:// with this local certificate
        /// Answer bad frames with a status op of level error (ROS 2's rosbridge only logs them).
        bool statusOps = false;
        /// rosbridge's send_action_goals_in_new_thread: false (its default) holds a connection's
        /// later frames while a goal it sent runs.
        bool goalsInNewThread = false;
    };

    explicit RosbridgeServer(QObject *parent = nullptr);
    ~RosbridgeServer() override;

    /// Starts listening; false with *error set when the address cannot be bound.
    bool listen(const Options &options, QString *error = nullptr);
    void close();
    bool isListening() const;
    quint16 port() const;
    QHostAddress address() const;
    int clientCount() const { return static_cast<int>(m_clients.size()); }

    /// Services the owner answers itself: a call_service to one is received() and answered with
    /// send(client, makeServiceResponse(…)); any other but rosapi's is rosbridge's "does not exist".
    void serve(const QString &service) { m_served.insert(service); }
    /// Publishes msg on a topic to every client subscribed to it.
    void publish(const QString &topicName, const QJsonObject &msg);
    /// Sends one message to one client (action feedback and results go to the goal's sender). An
    /// action_result for the goal that holds the client's connection lets its next frames in.
    void send(ClientId client, const RosbridgeMessage &message);
    /// Whether a client's connection is held by a running goal (frames wait behind it).
    bool isHeld(ClientId client) const;
    /// Topics for /rosapi/topics: the robot's and those the clients advertised, with their types.
    QList<std::pair<QString, QString>> topics() const;
    /// Sends raw bytes as a text frame to every client (tests send malformed frames this way).
    void broadcastRaw(const QByteArray &frame);
    /// Frames dropped because a slow client had over 4 MiB unsent.
    quint64 droppedFrames() const { return m_dropped; }

signals:
    /// A client's publish, send_action_goal or cancel_action_goal that the robot handles.
    void received(musb::robot::RosbridgeServer::ClientId client, const musb::robot::RosbridgeMessage &message);
    void clientConnected(musb::robot::RosbridgeServer::ClientId client);
    void log(const QString &line);

private:
    /// One topic's subscriptions on one connection, as rosbridge's Subscription keeps them.
    struct Subscription final
    {
        QHash<QString, int> throttleMs; ///< per subscription id ("" for none): throttle_rate
        qint64 lastSentMs = -1;         ///< when a message last went out, for the throttle
        int throttle() const;           ///< the lowest of them, as rosbridge picks
    };

    struct Client final
    {
        QWebSocket *socket = nullptr;
        QHash<QString, Subscription> subscriptions;
        qint64 unsent = 0;      ///< bytes handed to the socket and not yet written (approximate)
        QString heldBy;         ///< the goal holding this connection, or ""
        bool holding = false;
        QList<QString> waiting; ///< frames that arrived while held, in order
    };

    void onPendingConnection();
    void readUpgrade(QTcpSocket *socket);
    bool authorised(const QByteArray &header) const;
    void refuse(QTcpSocket *socket, const QByteArray &status);
    void onWebSocket();
    void onText(ClientId client, const QString &text);
    void process(ClientId client, const QString &text);
    void release(ClientId client);
    void handle(ClientId client, const RosbridgeMessage &message);
    void callService(ClientId client, const RosbridgeMessage &message);
    void drainAfterClose(QWebSocket *socket);
    void replyError(ClientId client, const QString &why, const QString &id);
    void sendFrame(Client &client, const QByteArray &frame, bool droppable);

    QTcpServer *m_tcp = nullptr;
    QWebSocketServer *m_ws = nullptr;
    QByteArray m_token;
    bool m_statusOps = false;
    bool m_goalsInNewThread = false;
    QHash<ClientId, Client> m_clients;
    QHash<QString, int> m_descriptors; ///< "address:port" → the TCP socket's descriptor, for draining
    QSet<QString> m_advertised;        ///< topics the clients advertised
    QSet<QString> m_served;            ///< services the owner answers
    QElapsedTimer m_clock;
    ClientId m_nextId = 1;
    quint64 m_dropped = 0;
};

} // namespace musb::robot
