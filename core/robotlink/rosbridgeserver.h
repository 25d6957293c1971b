#pragma once
// The robot side of the link as a transport: a rosbridge v2 WebSocket server for the topics of
// SPEC §11 that checks the bearer token on the upgrade (HTTP 401), speaks wss:// when given a
// certificate, keeps each client's subscriptions, and answers every bad frame with a status error.

#include "rosbridgemessage.h"

#include <QByteArray>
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

    /// Publishes msg on a topic to every client subscribed to it.
    void publish(const QString &topicName, const QJsonObject &msg);
    /// Sends one message to one client (action feedback and results go to the goal's sender).
    void send(ClientId client, const RosbridgeMessage &message);
    /// Sends raw bytes as a text frame to every client (tests send malformed frames this way).
    void broadcastRaw(const QByteArray &frame);
    /// Frames dropped because a slow client had over 4 MiB unsent.
    quint64 droppedFrames() const { return m_dropped; }

signals:
    /// A client's publish, send_action_goal or cancel_action_goal that the robot handles.
    void received(musb::robot::RosbridgeServer::ClientId client, const musb::robot::RosbridgeMessage &message);
    void clientConnected(musb::robot::RosbridgeServer::ClientId client);
    void clientDisconnected(musb::robot::RosbridgeServer::ClientId client);
    void log(const QString &line);

private:
    struct Client final
    {
        QWebSocket *socket = nullptr;
        QSet<QString> subscriptions;
        qint64 unsent = 0; ///< bytes handed to the socket and not yet written (approximate)
    };

    void onPendingConnection();
    void readUpgrade(QTcpSocket *socket);
    bool authorised(const QByteArray &header) const;
    void refuse(QTcpSocket *socket, const QByteArray &status);
    void onWebSocket();
    void onText(ClientId client, const QString &text);
    void handle(ClientId client, const RosbridgeMessage &message);
    void replyError(ClientId client, const QString &why, const QString &id);
    void sendFrame(Client &client, const QByteArray &frame, bool droppable);

    QTcpServer *m_tcp = nullptr;
    QWebSocketServer *m_ws = nullptr;
    QByteArray m_token;
    QHash<ClientId, Client> m_clients;
    ClientId m_nextId = 1;
    quint64 m_dropped = 0;
};

} // namespace musb::robot
