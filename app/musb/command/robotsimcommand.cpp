// `musb robot-sim HOME --listen HOST:PORT [--speedup N] [--seed S] [--token T] [--cert F --key F]
// [--nav2 any|humble|jazzy|kilted] [--goals-in-new-thread] [--status-ops] [--goal-fault F]
// [--lift-fault none|never|stale|door|map] [--lift-requests TOPIC] [--lift-states TOPIC]`
// (SPEC §10–§11, §14): a simulated robot speaking rosbridge v2 as ROS 2's rosbridge_server and
// nav2 do, in a building with the lifts a lift adapter serves over rmf_lift_msgs, until Ctrl-C.

#include "command/context.h"
#include "command/signalquit.h"

#include "robotlink/robotsimserver.h"

#include <QCoreApplication>
#include <QDateTime>
#include <QFile>
#include <QSslCertificate>
#include <QSslKey>

namespace musb::command {

namespace {

void declareOptions(Context &ctx)
{
    ctx.addHomeOptions();
    ctx.addDateOption();
    ctx.addValueOption(QStringLiteral("listen"), QStringLiteral("HOST:PORT"),
                       QStringLiteral("where to serve rosbridge; loopback unless told otherwise; port 0: any free one"),
                       QStringLiteral("127.0.0.1:9090"));
    ctx.addValueOption(QStringLiteral("speedup"), QStringLiteral("N"),
                       QStringLiteral("simulated seconds per real second"), QStringLiteral("1"));
    ctx.addValueOption(QStringLiteral("seed"), QStringLiteral("S"), QStringLiteral("random seed of the simulation"),
                       QStringLiteral("1"));
    ctx.addValueOption(QStringLiteral("token"), QStringLiteral("T"),
                       QStringLiteral("require this bearer token on the WebSocket upgrade (else HTTP 401)"));
    ctx.addValueOption(QStringLiteral("cert"), QStringLiteral("FILE"), QStringLiteral("serve wss:// with this PEM certificate"));
    ctx.addValueOption(QStringLiteral("key"), QStringLiteral("FILE"), QStringLiteral("the certificate's PEM private key"));
    ctx.addValueOption(QStringLiteral("nav2"), QStringLiteral("any|humble|jazzy|kilted"),
                       QStringLiteral("answer nav2 goals as this release (its goal layout, result and feedback); any: either layout"),
                       QStringLiteral("any"));
    ctx.addFlag(QStringLiteral("goals-in-new-thread"),
                QStringLiteral("as rosbridge's send_action_goals_in_new_thread:=true; by default a goal holds its connection until it ends"));
    ctx.addFlag(QStringLiteral("status-ops"),
                QStringLiteral("answer bad frames with a status op (ROS 2's rosbridge only logs them)"));
    ctx.addValueOption(QStringLiteral("goal-fault"), QStringLiteral("none|reject|abort:SECONDS"),
                       QStringLiteral("play a failing nav2: reject every goal (no answer), or abort each after SECONDS of simulated time"),
                       QStringLiteral("none"));
    ctx.addValueOption(QStringLiteral("lift-fault"), QStringLiteral("none|never|stale|door|map"),
                       QStringLiteral("play a failing lift: it never comes, its states stop, its door shuts before the robot is in, or nav2's map does not load"),
                       QStringLiteral("none"));
    ctx.addValueOption(QStringLiteral("lift-requests"), QStringLiteral("TOPIC"), QStringLiteral("where the lifts read requests"),
                       QString::fromLatin1(robot::topic::liftRequests));
    ctx.addValueOption(QStringLiteral("lift-states"), QStringLiteral("TOPIC"), QStringLiteral("where the lifts publish their states"),
                       QString::fromLatin1(robot::topic::liftStates));
}

void liftOptions(const Context &ctx, robot::RobotSimServer::Options &options)
{
    const auto fault = robot::parseLiftFault(ctx.value(QStringLiteral("lift-fault")));
    if (!fault)
        throw CommandExit::usage(QStringLiteral("--lift-fault must be none, never, stale, door or map"));
    options.liftFault = *fault;
    options.liftRequestsTopic = ctx.value(QStringLiteral("lift-requests"));
    options.liftStatesTopic = ctx.value(QStringLiteral("lift-states"));
    if (const QString problem = robot::liftTopicsProblem(options.liftRequestsTopic, options.liftStatesTopic); !problem.isEmpty())
        throw CommandExit::usage(problem);
}

void goalFault(const Context &ctx, robot::RobotSimServer::Options &options)
{
    using Fault = robot::RobotSimServer::GoalFault;
    const QString text = ctx.value(QStringLiteral("goal-fault"));
    if (text == u"none")
        return;
    if (text == u"reject") {
        options.fault = Fault::Reject;
        return;
    }
    bool ok = false;
    const double after = text.startsWith(QLatin1String("abort:")) ? text.mid(6).toDouble(&ok) : 0;
    if (!ok || !(after >= 0 && after <= 86400))
        throw CommandExit::usage(QStringLiteral("--goal-fault must be none, reject or abort:SECONDS, not '%1'").arg(text));
    options.fault = Fault::Abort;
    options.faultAfter = after;
}

/// "HOST:PORT", "[v6]:PORT".
std::pair<QHostAddress, quint16> listenAddress(const Context &ctx)
{
    const QString text = ctx.value(QStringLiteral("listen"));
    const qsizetype colon = text.lastIndexOf(u':');
    bool ok = false;
    const uint port = colon > 0 ? text.mid(colon + 1).toUInt(&ok) : 0;
    QString host = text.left(colon);
    if (host.startsWith(u'[') && host.endsWith(u']'))
        host = host.mid(1, host.size() - 2);
    if (host == u"localhost")
        host = QStringLiteral("127.0.0.1");
    const QHostAddress address(host);
    if (!ok || port > 65535 || address.isNull())
        throw CommandExit::usage(QStringLiteral("--listen '%1' is not HOST:PORT (an IP address and a port)").arg(text));
    return {address, quint16(port)};
}

QSslConfiguration tlsConfiguration(const QString &certFile, const QString &keyFile)
{
    const QList<QSslCertificate> chain = QSslCertificate::fromPath(certFile);
    if (chain.isEmpty())
        throw CommandExit::input(certFile + QStringLiteral(": no PEM certificate in it"));
    QFile file(keyFile);
    if (!file.open(QIODevice::ReadOnly))
        throw CommandExit::input(keyFile + QStringLiteral(": ") + file.errorString());
    const QByteArray pem = file.readAll();
    QSslKey key(pem, QSsl::Rsa);
    if (key.isNull())
        key = QSslKey(pem, QSsl::Ec);
    if (key.isNull())
        throw CommandExit::input(keyFile + QStringLiteral(": no RSA or EC private key in it"));
    QSslConfiguration tls = QSslConfiguration::defaultConfiguration();
    tls.setLocalCertificateChain(chain);
    tls.setPrivateKey(key);
    tls.setPeerVerifyMode(QSslSocket::VerifyNone);
    return tls;
}

} // namespace

int robotSimCommand(Context &ctx)
{
    declareOptions(ctx);
    ctx.parse();
    const Date date = ctx.date();
    robot::RobotSimServer::Options options;
    std::tie(options.server.address, options.server.port) = listenAddress(ctx);
    options.speedup = ctx.number(QStringLiteral("speedup"), 1);
    if (!(options.speedup > 0 && options.speedup <= 10000))
        throw CommandExit::usage(QStringLiteral("--speedup must be a number in (0, 10000]"));
    options.seed = ctx.seed(QStringLiteral("seed"), 1);
    options.server.token = ctx.value(QStringLiteral("token")).toUtf8();
    options.server.statusOps = ctx.isSet(QStringLiteral("status-ops"));
    options.server.goalsInNewThread = ctx.isSet(QStringLiteral("goals-in-new-thread"));
    const auto release = robot::parseNav2Release(ctx.value(QStringLiteral("nav2")));
    if (!release)
        throw CommandExit::usage(QStringLiteral("--nav2 must be any, humble, jazzy or kilted"));
    options.nav2 = *release;
    goalFault(ctx, options);
    liftOptions(ctx, options);
    options.date = date;
    if (ctx.isSet(QStringLiteral("cert")) != ctx.isSet(QStringLiteral("key")))
        throw CommandExit::usage(QStringLiteral("--cert and --key go together"));
    if (ctx.isSet(QStringLiteral("cert")))
        options.server.tls = tlsConfiguration(ctx.value(QStringLiteral("cert")), ctx.value(QStringLiteral("key")));
    LoadedHome loaded = ctx.loadHome(date);
    // Reachable from other machines and open to anyone on them: say so, as a robot's own
    // rosbridge behind no token would be a door left open.
    if (!options.server.address.isLoopback() && options.server.token.isEmpty())
        ctx.err() << "musb robot-sim: warning: --listen " << options.server.address.toString()
                  << " accepts connections from other machines without a token; anyone who reaches the port may"
                     " drive the simulated robot (add --token T, or listen on 127.0.0.1)"
                  << Qt::endl;

    robot::RobotSimServer sim(loaded.document.home);
    QTextStream &err = ctx.err();
    QObject::connect(&sim, &robot::RobotSimServer::log, &sim, [&err](const QString &line) {
        err << QDateTime::currentDateTime().toString(QStringLiteral("HH:mm:ss.zzz")) << ' ' << line << Qt::endl;
    });
    QString error;
    if (!sim.start(options, &error))
        throw CommandExit::input(error);
    const QString scheme = options.server.tls ? QStringLiteral("wss") : QStringLiteral("ws");
    const QHostAddress bound = sim.server().address();
    const QString host = bound.protocol() == QAbstractSocket::IPv6Protocol ? u'[' + bound.toString() + u']' : bound.toString();
    ctx.out() << "musb robot-sim: listening on " << scheme << "://" << host << ':' << sim.server().port()
              << " (speedup " << options.speedup << ", seed " << options.seed
              << (options.server.token.isEmpty() ? "" : ", bearer token required")
              << (options.server.goalsInNewThread ? ", goals in new threads" : ", a goal holds its connection")
              << ')' << Qt::endl;
    onTerminationSignal(&sim, [] { QCoreApplication::quit(); });
    QCoreApplication::exec();
    sim.stop();
    ctx.out() << "musb robot-sim: stopped" << Qt::endl;
    return ExitOk;
}

} // namespace musb::command
