// The rosbridge client against the rosbridge server on loopback, real sockets: subscriptions, the
// bearer token (HTTP 401), wss:// with a CA file and a pinned certificate, back-off, a dead peer,
// the bounded queue, a flood of poses. The frames and ops themselves: tst_rosbridgeprotocol.

#include "robotlink/rosbridgeclient.h"
#include "robotlink/rosbridgeserver.h"

#include "../processmemory.h"
#include "../rosbridgetesthelpers.h"

#include <QCryptographicHash>
#include <QElapsedTimer>
#include <QFile>
#include <QProcess>
#include <QSemaphore>
#include <QSignalSpy>
#include <QSslCertificate>
#include <QSslKey>
#include <QStandardPaths>
#include <QTcpServer>
#include <QTcpSocket>
#include <QTemporaryDir>
#include <QTest>
#include <QThread>

#include <algorithm>
#include <atomic>
#include <memory>

using namespace musb::robot;
using State = RosbridgeClient::State;
using musb::test::anyPort;
using musb::test::residentKiB;
using musb::test::settingsFor;

namespace {

/// A RosbridgeServer living in its own thread, so that its event loop can be frozen or flooded
/// while the client's thread is measured.
class ServerThread final : public QThread
{
public:
    RosbridgeServer *server = nullptr;
    std::atomic<quint16> port{0};

    void startAndWait()
    {
        start();
        m_ready.acquire();
    }
    /// Runs f in the server's thread and waits for it.
    template <typename F>
    void call(F f)
    {
        QMetaObject::invokeMethod(server, f, Qt::BlockingQueuedConnection);
    }
    /// Runs f in the server's thread without waiting.
    template <typename F>
    void post(F f)
    {
        QMetaObject::invokeMethod(server, f, Qt::QueuedConnection);
    }
    void stopAndWait()
    {
        quit();
        wait();
    }

protected:
    void run() override
    {
        RosbridgeServer s;
        RosbridgeServer::Options o;
        o.port = 0;
        s.listen(o);
        server = &s;
        port = s.port();
        m_ready.release();
        exec();
        s.close();
        server = nullptr;
    }

private:
    QSemaphore m_ready;
};

QString run(const QString &program, const QStringList &args, const QString &dir)
{
    QProcess p;
    p.setWorkingDirectory(dir);
    p.start(program, args);
    p.waitForFinished(30000);
    return p.exitCode() == 0 ? QString() : QString::fromLocal8Bit(p.readAllStandardError());
}

} // namespace

class TestRosbridgeLink : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void backoff_data();
    void backoff();
    void connectsAndSubscribes();
    void bearerToken_data();
    void bearerToken();
    void http401OnUpgrade();
    void wss_data();
    void wss();
    void reconnectsWithBackoff();
    void deadPeerNoticed();
    void boundedQueue();
    void poseFlood();

private:
    QSslConfiguration serverTls(const QString &name) const;
    QTemporaryDir m_dir;
    bool m_haveCerts = false;
};

void TestRosbridgeLink::initTestCase()
{
    // Test certificates made now (nothing secret is committed): a CA and a server certificate it
    // signed, and a self-signed one to pin; all for 127.0.0.1.
    const QString openssl = QStandardPaths::findExecutable(QStringLiteral("openssl"));
    if (openssl.isEmpty())
        return;
    const QString d = m_dir.path();
    QFile ext(d + QStringLiteral("/ext.cnf"));
    QVERIFY(ext.open(QIODevice::WriteOnly));
    ext.write("subjectAltName=IP:127.0.0.1,DNS:localhost\n");
    ext.close();
    const QStringList ec = {QStringLiteral("-newkey"), QStringLiteral("ec"), QStringLiteral("-pkeyopt"),
                            QStringLiteral("ec_paramgen_curve:prime256v1"), QStringLiteral("-nodes")};
    QString err = run(openssl, QStringList{"req", "-x509"} + ec + QStringList{"-keyout", "ca.key", "-out", "ca.pem", "-days", "2", "-subj", "/CN=musb test CA"}, d);
    QVERIFY2(err.isEmpty(), qPrintable(err));
    err = run(openssl, QStringList{"req"} + ec + QStringList{"-keyout", "server.key", "-out", "server.csr", "-subj", "/CN=localhost"}, d);
    QVERIFY2(err.isEmpty(), qPrintable(err));
    err = run(openssl, {"x509", "-req", "-in", "server.csr", "-CA", "ca.pem", "-CAkey", "ca.key", "-CAcreateserial",
                        "-out", "server.pem", "-days", "2", "-extfile", "ext.cnf"}, d);
    QVERIFY2(err.isEmpty(), qPrintable(err));
    err = run(openssl, QStringList{"req", "-x509"} + ec + QStringList{"-keyout", "self.key", "-out", "self.pem", "-days", "2", "-subj", "/CN=robot",
                        "-addext", "subjectAltName=IP:127.0.0.1"}, d);
    QVERIFY2(err.isEmpty(), qPrintable(err));
    m_haveCerts = true;
}

QSslConfiguration TestRosbridgeLink::serverTls(const QString &name) const
{
    QSslConfiguration tls = QSslConfiguration::defaultConfiguration();
    QFile key(m_dir.filePath(name + QStringLiteral(".key")));
    key.open(QIODevice::ReadOnly);
    tls.setPrivateKey(QSslKey(key.readAll(), QSsl::Ec));
    tls.setLocalCertificate(QSslCertificate::fromPath(m_dir.filePath(name + QStringLiteral(".pem"))).value(0));
    tls.setPeerVerifyMode(QSslSocket::VerifyNone);
    return tls;
}

void TestRosbridgeLink::backoff_data()
{
    QTest::addColumn<int>("attempt");
    QTest::addColumn<int>("delay");
    // 500 ms doubling, capped at 30 s.
    QTest::newRow("0") << 0 << 500;
    QTest::newRow("1") << 1 << 1000;
    QTest::newRow("2") << 2 << 2000;
    QTest::newRow("5") << 5 << 16000;
    QTest::newRow("6") << 6 << 30000;
    QTest::newRow("40") << 40 << 30000;
}

void TestRosbridgeLink::backoff()
{
    QFETCH(int, attempt);
    QFETCH(int, delay);
    QCOMPARE(RosbridgeClient::backoffMs(attempt, 500, 30000), delay);
}

void TestRosbridgeLink::connectsAndSubscribes()
{
    RosbridgeServer server;
    QVERIFY(server.listen(anyPort()));
    QCOMPARE(server.address(), QHostAddress(QHostAddress::LocalHost)); // loopback by default

    RosbridgeClient client;
    client.setSettings(settingsFor(server.port()));
    QSignalSpy ready(&client, &RosbridgeClient::ready);
    QSignalSpy poses(&client, &RosbridgeClient::poseChanged);
    QSignalSpy detections(&client, &RosbridgeClient::detectionReceived);
    QSignalSpy received(&server, &RosbridgeServer::received);
    client.open();
    QCOMPARE(client.state(), State::Connecting);
    QTRY_COMPARE_WITH_TIMEOUT(client.state(), State::Ready, 20000);
    QCOMPARE(ready.count(), 1);

    // The subscriptions reach the server before anything it publishes after them.
    QTRY_VERIFY_WITH_TIMEOUT((server.publish(QLatin1String(topic::pose),
                                             encodePose({{2, 3, 0}, QStringLiteral("map"), 0})),
                              poses.count() > 0), 5000);
    QCOMPARE(poses.last().at(0).value<RobotPose>().pose.x, 2.0);
    server.publish(QLatin1String(topic::detections), encodeDetection({QStringLiteral("r1"), QStringLiteral("games"), 3600}));
    QTRY_COMPARE_WITH_TIMEOUT(detections.count(), 1, 20000);

    PlanMessage plan{QStringLiteral("p1"), QJsonObject{{QStringLiteral("dt"), 10}}};
    QVERIFY(client.dispatch(plan, PathMessage{QStringLiteral("map"), {{0, 0, 0}}}));
    QTRY_COMPARE_WITH_TIMEOUT(received.count(), 2, 20000); // plan and path
    const auto first = received.at(0).at(1).value<RosbridgeMessage>();
    QCOMPARE(first.topic, QLatin1String(topic::plan));
    QCOMPARE(std::get<PlanMessage>(first.payload).planId, QStringLiteral("p1"));
    client.close();
    QCOMPARE(client.state(), State::Disconnected);
}

void TestRosbridgeLink::bearerToken_data()
{
    QTest::addColumn<QByteArray>("token");
    QTest::addColumn<bool>("accepted");
    QTest::newRow("right") << QByteArray("s3cret-token") << true;
    QTest::newRow("wrong") << QByteArray("guess") << false;
    QTest::newRow("prefix") << QByteArray("s3cret") << false;
    QTest::newRow("missing") << QByteArray() << false;
}

void TestRosbridgeLink::bearerToken()
{
    QFETCH(QByteArray, token);
    QFETCH(bool, accepted);
    RosbridgeServer server;
    RosbridgeServer::Options o = anyPort();
    o.token = "s3cret-token";
    QVERIFY(server.listen(o));
    RosbridgeClient client;
    RosbridgeClient::Settings s = settingsFor(server.port());
    s.token = token;
    client.setSettings(s);
    QSignalSpy states(&client, &RosbridgeClient::stateChanged);
    client.open();
    if (accepted) {
        QTRY_COMPARE_WITH_TIMEOUT(client.state(), State::Ready, 20000);
        QCOMPARE(server.clientCount(), 1);
        return;
    }
    QTRY_VERIFY_WITH_TIMEOUT(!client.lastError().isEmpty(), 20000);
    QCOMPARE(client.lastError(), QStringLiteral("the robot refused the token (HTTP 401)"));
    QCOMPARE(client.state(), State::Disconnected);
    QVERIFY(client.retryDelayMs() > 0); // it keeps trying, with back-off
    QCOMPARE(server.clientCount(), 0);
}

void TestRosbridgeLink::http401OnUpgrade()
{
    // What the client sees, at the HTTP level: 401 on the upgrade, then the connection closes.
    RosbridgeServer server;
    RosbridgeServer::Options o = anyPort();
    o.token = "t";
    QVERIFY(server.listen(o));
    QTcpSocket raw;
    raw.connectToHost(QHostAddress::LocalHost, server.port());
    QVERIFY(raw.waitForConnected(5000));
    raw.write("GET / HTTP/1.1\r\nHost: 127.0.0.1\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
              "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n"
              "Authorization: Bearer nope\r\n\r\n");
    QByteArray reply;
    QTRY_VERIFY_WITH_TIMEOUT((reply += raw.readAll(), reply.contains("\r\n\r\n")), 20000);
    QVERIFY2(reply.startsWith("HTTP/1.1 401 Unauthorized\r\n"), reply.constData());
    QVERIFY(reply.contains("WWW-Authenticate: Bearer"));
    QTRY_COMPARE_WITH_TIMEOUT(raw.state(), QAbstractSocket::UnconnectedState, 20000);
}

void TestRosbridgeLink::wss_data()
{
    QTest::addColumn<QString>("certificate"); // the server's
    QTest::addColumn<bool>("useCa");
    QTest::addColumn<QString>("pin");         // "right", "wrong" or ""
    QTest::addColumn<bool>("accepted");
    QTest::newRow("CA file") << "server" << true << "" << true;
    QTest::newRow("CA-signed, no CA file") << "server" << false << "" << false;
    QTest::newRow("pinned self-signed") << "self" << false << "right" << true;
    QTest::newRow("self-signed, wrong pin") << "self" << false << "wrong" << false;
    QTest::newRow("self-signed, not pinned") << "self" << false << "" << false;
    QTest::newRow("self-signed, other CA") << "self" << true << "" << false;
}

void TestRosbridgeLink::wss()
{
    if (!m_haveCerts)
        QSKIP("openssl is not installed: no test certificates");
    QFETCH(QString, certificate);
    QFETCH(bool, useCa);
    QFETCH(QString, pin);
    QFETCH(bool, accepted);
    RosbridgeServer server;
    RosbridgeServer::Options o = anyPort();
    o.tls = serverTls(certificate);
    QVERIFY(server.listen(o));

    RosbridgeClient client;
    RosbridgeClient::Settings s = settingsFor(server.port(), QStringLiteral("wss"));
    if (useCa)
        s.caFile = m_dir.filePath(QStringLiteral("ca.pem"));
    const QSslCertificate cert = QSslCertificate::fromPath(m_dir.filePath(certificate + QStringLiteral(".pem"))).value(0);
    // As the user would paste it: upper case with colons.
    const QByteArray fingerprint = cert.digest(QCryptographicHash::Sha256).toHex(':').toUpper();
    if (pin == u"right")
        s.pinnedSha256 = fingerprint;
    else if (pin == u"wrong")
        s.pinnedSha256 = QByteArray(64, 'a');
    client.setSettings(s);
    client.open();
    if (accepted) {
        QTRY_COMPARE_WITH_TIMEOUT(client.state(), State::Ready, 40000);
        QSignalSpy poses(&client, &RosbridgeClient::poseChanged);
        QTRY_VERIFY_WITH_TIMEOUT((server.publish(QLatin1String(topic::pose),
                                                 encodePose({{1, 1, 0}, QStringLiteral("map"), 0})),
                                  poses.count() > 0), 5000);
        return;
    }
    QTRY_VERIFY_WITH_TIMEOUT(client.lastError().contains(QStringLiteral("not trusted")), 40000);
    // The message shows the certificate's fingerprint so that a user can decide to pin it.
    QVERIFY2(client.lastError().contains(QString::fromLatin1(fingerprint)), qPrintable(client.lastError()));
    QVERIFY(client.state() != State::Ready);
}

void TestRosbridgeLink::reconnectsWithBackoff()
{
    // Nothing listens yet: the client retries with growing delays; then the robot appears.
    QTcpServer probe;
    QVERIFY(probe.listen(QHostAddress::LocalHost, 0));
    const quint16 port = probe.serverPort();
    probe.close();

    RosbridgeClient client;
    RosbridgeClient::Settings s = settingsFor(port);
    s.firstRetryMs = 50;
    s.maxRetryMs = 200;
    client.setSettings(s);
    QList<int> delays;
    connect(&client, &RosbridgeClient::stateChanged, this, [&](State st) {
        if (st == State::Disconnected)
            delays << client.retryDelayMs();
    });
    client.open();
    QTRY_VERIFY_WITH_TIMEOUT(delays.size() >= 4, 40000);
    QCOMPARE(delays.mid(0, 4), (QList<int>{50, 100, 200, 200}));
    QVERIFY(!client.lastError().isEmpty());

    RosbridgeServer server;
    RosbridgeServer::Options o;
    o.port = port;
    QVERIFY(server.listen(o));
    QTRY_COMPARE_WITH_TIMEOUT(client.state(), State::Ready, 20000);
}

void TestRosbridgeLink::deadPeerNoticed()
{
    // The robot's process hangs (its event loop is blocked, TCP still up): no pong comes back.
    ServerThread robot;
    robot.startAndWait();
    RosbridgeClient client;
    RosbridgeClient::Settings s = settingsFor(robot.port);
    s.pingIntervalMs = 100;
    s.deadAfterMs = 600;
    s.firstRetryMs = 5000; // no reconnect while we look
    client.setSettings(s);
    client.open();
    QTRY_COMPARE_WITH_TIMEOUT(client.state(), State::Ready, 20000);
    QTest::qWait(800); // pongs keep it alive meanwhile
    QCOMPARE(client.state(), State::Ready);
    QElapsedTimer hang;
    hang.start();
    robot.post([] { QThread::msleep(2500); });
    QTRY_COMPARE_WITH_TIMEOUT(client.state(), State::Disconnected, 10000);
    QVERIFY2(hang.elapsed() < 2000, qPrintable(QString::number(hang.elapsed())));
    QVERIFY2(client.lastError().contains(QStringLiteral("did not answer")), qPrintable(client.lastError()));
    client.close();
    robot.stopAndWait();
}

void TestRosbridgeLink::boundedQueue()
{
    RosbridgeClient client;
    RosbridgeClient::Settings s;
    s.maxQueuedFrames = 100;
    client.setSettings(s);
    for (int i = 0; i < 1000; ++i)
        client.send(makePublish(QLatin1String(topic::cancel), encodeCancel({QString::number(i)})));
    QCOMPARE(client.queuedFrames(), 100);
    QCOMPARE(client.stats().queueDropped, quint64(900));
    // A later plan replaces the queued one: plan + path, however many plans were dispatched.
    RosbridgeClient fresh;
    for (int i = 0; i < 50; ++i)
        fresh.dispatch({QString::number(i), {}}, {QStringLiteral("map"), {}});
    QCOMPARE(fresh.queuedFrames(), 2);
    // Over 1 MiB is refused, not queued.
    QVERIFY(!fresh.send(makeStatus(QStringLiteral("info"), QString(int(kMaxFrameBytes), u'z'))));
    QCOMPARE(fresh.queuedFrames(), 2);
}

void TestRosbridgeLink::poseFlood()
{
#ifdef MUSB_SANITIZED
    QSKIP("the flood measures event-loop latency and resident memory, which a sanitizer build changes");
#endif
    // 1,000 poses a second for 10 s from the robot's thread; the client's event loop is measured by
    // a 10 ms timer's lateness, its memory by VmRSS.
    ServerThread robot;
    robot.startAndWait();
    RosbridgeClient client;
    client.setSettings(settingsFor(robot.port));
    QSignalSpy poses(&client, &RosbridgeClient::poseChanged);
    client.open();
    QTRY_COMPARE_WITH_TIMEOUT(client.state(), State::Ready, 20000);
    QTRY_VERIFY_WITH_TIMEOUT((robot.call([&] { robot.server->publish(QLatin1String(topic::pose), encodePose({{0, 0, 0}, {}, 0})); }),
                              client.hasPose()), 5000);

    const qint64 rssBefore = residentKiB();
    std::atomic<bool> flooding{true};
    robot.call([&] {
        auto *timer = new QTimer(robot.server);
        auto *clock = new QElapsedTimer;
        clock->start();
        auto *sent = new qint64(0);
        QObject::connect(timer, &QTimer::timeout, robot.server, [&, timer, clock, sent] {
            // Catch up to 1 per ms of elapsed time, so the rate holds even if timers are late.
            const qint64 due = std::min<qint64>(clock->elapsed(), 10000);
            for (; *sent < due; ++*sent)
                robot.server->publish(QLatin1String(topic::pose), encodePose({{double(*sent), 1, 0}, QStringLiteral("map"), 0}));
            if (clock->elapsed() >= 10000) {
                timer->stop();
                flooding = false;
                delete clock;
                delete sent;
            }
        });
        timer->start(5);
    });

    QElapsedTimer wall;
    wall.start();
    qint64 last = 0;
    qint64 worst = 0;
    QTimer probe;
    connect(&probe, &QTimer::timeout, this, [&] {
        const qint64 now = wall.elapsed();
        worst = std::max(worst, now - last - 10);
        last = now;
    });
    probe.start(10);
    qint64 rssPeak = rssBefore;
    while (flooding || wall.elapsed() < 10500) {
        QTest::qWait(100);
        rssPeak = std::max(rssPeak, residentKiB());
        if (wall.elapsed() > 30000)
            break;
    }
    QTRY_VERIFY_WITH_TIMEOUT(client.stats().posesReceived >= 10000, 40000);
    probe.stop();
    const qint64 rssAfter = residentKiB();
    qInfo("flood: %llu poses received, %lld poseChanged signals, max event-loop latency %lld ms, "
          "RSS %lld -> peak %lld -> %lld KiB, %llu frames dropped by the server",
          static_cast<unsigned long long>(client.stats().posesReceived), static_cast<long long>(poses.count()),
          static_cast<long long>(worst), static_cast<long long>(rssBefore), static_cast<long long>(rssPeak),
          static_cast<long long>(rssAfter), static_cast<unsigned long long>(robot.server->droppedFrames()));
    QCOMPARE(client.state(), State::Ready);
    // Listeners hear at most one pose per 50 ms: about 200 in 10 s, not 10,000.
    QVERIFY2(poses.count() <= 260, qPrintable(QString::number(poses.count())));
    QVERIFY2(worst < 250, qPrintable(QStringLiteral("max event-loop latency %1 ms").arg(worst)));
    QVERIFY2(rssPeak - rssBefore < 64 * 1024, qPrintable(QStringLiteral("RSS grew by %1 KiB").arg(rssPeak - rssBefore)));
    client.close();
    robot.stopAndWait();
}

QTEST_GUILESS_MAIN(TestRosbridgeLink)
#include "tst_rosbridgelink.moc"
