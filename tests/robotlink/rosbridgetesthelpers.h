#pragma once
// What the rosbridge link's tests share: a server on a port the system picks, a client's settings.

#include "robotlink/rosbridgeclient.h"
#include "robotlink/rosbridgeserver.h"

#include <QUrl>

namespace musb::test {

/// A server's options on a port the system picks (0).
inline robot::RosbridgeServer::Options anyPort()
{
    robot::RosbridgeServer::Options o;
    o.port = 0;
    return o;
}

/// A client's settings for the server on port, with short retries.
inline robot::RosbridgeClient::Settings settingsFor(quint16 port, const QString &scheme = QStringLiteral("ws"))
{
    robot::RosbridgeClient::Settings s;
    s.url = QUrl(QStringLiteral("%1://127.0.0.1:%2").arg(scheme).arg(port));
    s.firstRetryMs = 100;
    s.maxRetryMs = 400;
    s.connectTimeoutMs = 5000;
    return s;
}

} // namespace musb::test
