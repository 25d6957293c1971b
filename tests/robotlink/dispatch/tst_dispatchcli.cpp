// `musb dispatch` against `musb robot-sim`, two real processes on loopback: a followed search to
// the end (with the database), the robot killed mid-plan and restarted, a wrong bearer token,
// wss:// with a CA file, and usage errors.

#include "store/store.h"

#include <QDir>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QStandardPaths>
#include <QTcpServer>
#include <QTemporaryDir>
#include <QWebSocket>
#include <QWebSocketServer>
#include <QElapsedTimer>
#include <QTest>

#include <QRegularExpression>

#include <memory>

namespace {

const QString kMusb = QStringLiteral(MUSB_BINARY_DIR "/app/musb/musb");
const QString kHome = QStringLiteral(MUSB_FLOORPLANS "/default-home.json");
const QString kDate = QStringLiteral("2024-03-12");

quint16 freePort()
{
    QTcpServer probe;
    probe.listen(QHostAddress::LocalHost, 0);
    return probe.serverPort();
}

/// A child process whose output is collected as it comes.
class Child final
{
public:
    explicit Child(const QStringList &arguments)
    {
        m_process.setProgram(kMusb);
        m_process.setArguments(arguments);
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
        m_process.setProcessEnvironment(env);
        m_process.start();
    }
    ~Child()
    {
        if (m_process.state() != QProcess::NotRunning) {
            m_process.kill();
            m_process.waitForFinished(5000);
        }
    }
    QString out()
    {
        m_out += QString::fromUtf8(m_process.readAllStandardOutput());
        return m_out;
    }
    QString err()
    {
        m_err += QString::fromUtf8(m_process.readAllStandardError());
        return m_err;
    }
    QProcess &process() { return m_process; }
    bool finished(int ms)
    {
        const bool done = m_process.state() == QProcess::NotRunning || m_process.waitForFinished(ms);
        out();
        err();
        return done;
    }

private:
    QProcess m_process;
    QString m_out;
    QString m_err;
};

std::unique_ptr<Child> robotSim(quint16 port, const QStringList &extra = {}, double speedup = 120)
{
    auto sim = std::make_unique<Child>(QStringList{QStringLiteral("robot-sim"), kHome, QStringLiteral("--listen"),
                                                   QStringLiteral("127.0.0.1:%1").arg(port), QStringLiteral("--speedup"),
                                                   QString::number(speedup), QStringLiteral("--seed"), QStringLiteral("7"),
                                                   QStringLiteral("--date"), kDate}
                                       + extra);
    return sim;
}

QStringList dispatchArgs(const QString &url, const QString &find, int minutes)
{
    return {QStringLiteral("dispatch"), kHome,
            QStringLiteral("--robot"), url,
            QStringLiteral("--find"), find,
            QStringLiteral("--at"), QStringLiteral("14:00"),
            QStringLiteral("--deadline"), QStringLiteral("+%1").arg(minutes),
            QStringLiteral("--date"), kDate};
}

} // namespace

class TestDispatchCli : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void followsToTheEnd();
    void ridesTheLiftInABuilding_data();
    void ridesTheLiftInABuilding();
    void robotKilledAndBack();
    void wrongToken();
    void rejectedGoalFails();
    void refusedConnectionSaysSo();
    void silentRobotIsNoContact();
    void wssWithCaFile();
    void usageErrors_data();
    void usageErrors();
};

void TestDispatchCli::initTestCase()
{
    QVERIFY2(QFile::exists(kMusb), qPrintable(kMusb));
}

void TestDispatchCli::followsToTheEnd()
{
    QTemporaryDir dir;
    const QString db = dir.filePath(QStringLiteral("musb.sqlite"));
    QProcess setup;
    setup.start(kMusb, {QStringLiteral("db"), QStringLiteral("init"), QStringLiteral("--db"), db});
    QVERIFY(setup.waitForFinished(30000));
    QCOMPARE(setup.exitCode(), 0);
    setup.start(kMusb, {QStringLiteral("db"), QStringLiteral("import"), QStringLiteral("--db"), db, kHome});
    QVERIFY(setup.waitForFinished(30000));
    QVERIFY2(setup.exitCode() == 0, setup.readAllStandardError().constData());
    QString homeName;
    {
        musb::store::Store store(db);
        QCOMPARE(store.homes().size(), size_t(1));
        homeName = store.homes().front().name;
        store.setRetentionDays(36500); // the test's fixed date would be purged as personal data otherwise
    }

    const quint16 port = freePort();
    auto sim = robotSim(port);
    QTRY_VERIFY_WITH_TIMEOUT(sim->out().contains(QStringLiteral("listening on ws://127.0.0.1:%1").arg(port)), 80000);

    QStringList args = dispatchArgs(QStringLiteral("ws://127.0.0.1:%1").arg(port), QStringLiteral("r24,r23,r17"), 45);
    args.removeAt(1); // HOME → the database's home
    args << QStringLiteral("--db") << db << QStringLiteral("--home") << homeName << QStringLiteral("--follow")
         << QStringLiteral("--json");
    Child dispatch(args);
    QVERIFY2(dispatch.finished(120000), qPrintable(dispatch.err()));
    QVERIFY2(dispatch.process().exitCode() == 0, qPrintable(dispatch.err()));
    qInfo("%s", qPrintable(dispatch.err()));

    QJsonParseError error;
    const QJsonObject report = QJsonDocument::fromJson(dispatch.out().toUtf8(), &error).object();
    QVERIFY2(error.error == QJsonParseError::NoError, qPrintable(dispatch.out()));
    QCOMPARE(report.value(QStringLiteral("reason")).toString(), QStringLiteral("everyone was found"));
    const QJsonArray found = report.value(QStringLiteral("found")).toArray();
    QCOMPARE(found.size(), 3);
    for (const QJsonValue &f : found) {
        QVERIFY(!f.toObject().value(QStringLiteral("name")).toString().isEmpty());
        QVERIFY(!f.toObject().value(QStringLiteral("region")).toString().isEmpty());
        QVERIFY(f.toObject().value(QStringLiteral("time")).toString() >= QStringLiteral("14:00:00"));
    }
    QVERIFY(report.value(QStringLiteral("not_found")).toArray().isEmpty());
    QCOMPARE(report.value(QStringLiteral("plans")).toInt(), 3);
    // A replan is stamped after the find that caused it (it was stamped with the clock before).
    QString lastFind;
    for (const QString &line : dispatch.err().split(u'\n')) {
        if (line.contains(QStringLiteral("  found ")))
            lastFind = line.left(8);
        if (line.contains(QStringLiteral("(replanned)")))
            QVERIFY2(!lastFind.isEmpty() && line.left(8) >= lastFind, qPrintable(line + QStringLiteral(" after ") + lastFind));
    }
    const QJsonArray replanMs = report.value(QStringLiteral("replan_ms")).toArray();
    const QJsonArray plannerMs = report.value(QStringLiteral("replan_planner_ms")).toArray();
    QCOMPARE(replanMs.size(), 2);
    QCOMPARE(plannerMs.size(), 2);
    // SPEC: detection to new plan sent ≤ 50 ms — reported for the benchmarks, not asserted.
    for (qsizetype i = 0; i < replanMs.size(); ++i) {
        QVERIFY(replanMs.at(i).toDouble() > 0 && plannerMs.at(i).toDouble() <= replanMs.at(i).toDouble());
        qInfo("replan %lld: %.1f ms, the planner %.1f ms", static_cast<long long>(i), replanMs.at(i).toDouble(),
              plannerMs.at(i).toDouble());
    }
    // Events went to stderr, the report alone to stdout.
    QVERIFY(dispatch.err().contains(QStringLiteral("found r24")));

    musb::store::Store store(db);
    const auto detections = store.detections(homeName, *musb::Date::parse(kDate.toStdString()));
    QVERIFY(detections.size() >= 3);
    QCOMPARE(store.plans(homeName).size(), size_t(3));
}

void TestDispatchCli::ridesTheLiftInABuilding_data()
{
    QTest::addColumn<QString>("nav2");
    QTest::newRow("plan followed by the robot") << "off";
    QTest::newRow("nav2 goals") << "humble";
}

void TestDispatchCli::ridesTheLiftInABuilding()
{
    // SPEC §14: the shipped three-floor home; r25 is upstairs in her room. The robot rides a lift
    // the way Open-RMF fleets do and every ride is in the report.
    QFETCH(QString, nav2);
    const QString building = QStringLiteral(MUSB_FLOORPLANS "/three-floors.json");
    const quint16 port = freePort();
    Child sim({QStringLiteral("robot-sim"), building, QStringLiteral("--listen"), QStringLiteral("127.0.0.1:%1").arg(port),
               QStringLiteral("--speedup"), QStringLiteral("120"), QStringLiteral("--seed"), QStringLiteral("2"),
               QStringLiteral("--date"), QStringLiteral("2024-03-04")});
    QTRY_VERIFY_WITH_TIMEOUT(sim.out().contains(QStringLiteral("listening on")), 80000);
    Child dispatch({QStringLiteral("dispatch"), building, QStringLiteral("--robot"), QStringLiteral("ws://127.0.0.1:%1").arg(port),
                    QStringLiteral("--find"), QStringLiteral("r25"), QStringLiteral("--at"), QStringLiteral("13:30"),
                    QStringLiteral("--deadline"), QStringLiteral("+40"), QStringLiteral("--date"), QStringLiteral("2024-03-04"),
                    QStringLiteral("--nav2"), nav2, QStringLiteral("--follow"), QStringLiteral("--json")});
    QVERIFY2(dispatch.finished(120000), qPrintable(dispatch.err()));
    QVERIFY2(dispatch.process().exitCode() == 0, qPrintable(dispatch.err()));
    const QJsonObject report = QJsonDocument::fromJson(dispatch.out().toUtf8()).object();
    QCOMPARE(report.value(QStringLiteral("reason")).toString(), QStringLiteral("everyone was found"));
    QCOMPARE(report.value(QStringLiteral("found")).toArray().first().toObject().value(QStringLiteral("region")).toString(),
             QStringLiteral("p25"));
    const QJsonArray rides = report.value(QStringLiteral("rides")).toArray();
    QVERIFY(!rides.isEmpty());
    for (const QJsonValue &r : rides) {
        QVERIFY(r.toObject().value(QStringLiteral("ok")).toBool());
        QVERIFY(r.toObject().value(QStringLiteral("lift")).toString().startsWith(u"Lift "));
        QVERIFY(r.toObject().value(QStringLiteral("to_level")).toString() != r.toObject().value(QStringLiteral("from_level")).toString());
    }
    // The events say what the lift did, and the robot's level.
    QVERIFY2(dispatch.err().contains(QStringLiteral("lift: waiting for Lift")), qPrintable(dispatch.err()));
    QVERIFY2(dispatch.err().contains(QStringLiteral("lift: riding Lift")), qPrintable(dispatch.err()));
    QVERIFY2(dispatch.err().contains(QStringLiteral("the robot is on Second floor")), qPrintable(dispatch.err()));
    QTRY_VERIFY2_WITH_TIMEOUT((sim.out() + sim.err()).contains(QStringLiteral("end of session")), qPrintable(sim.err()), 5000);
}

void TestDispatchCli::robotKilledAndBack()
{
    const quint16 port = freePort();
    auto sim = robotSim(port, {}, 10);
    QTRY_VERIFY_WITH_TIMEOUT(sim->out().contains(QStringLiteral("listening")), 80000);
    Child dispatch(dispatchArgs(QStringLiteral("ws://127.0.0.1:%1").arg(port), QStringLiteral("r13,r25"), 60)
                   << QStringLiteral("--follow"));
    QTRY_VERIFY_WITH_TIMEOUT(dispatch.out().contains(QStringLiteral("robot: connected")), 80000);
    QTRY_VERIFY_WITH_TIMEOUT(sim->err().contains(QStringLiteral("executing plan")), 40000);
    const QString line = dispatch.out().section(QStringLiteral("dispatched plan "), 1).section(u'\n', 0, 0);
    const QString planId = line.section(u' ', 0, 0);
    QVERIFY(!planId.isEmpty());

    sim->process().kill(); // SIGKILL mid-plan
    sim->finished(5000);
    QTRY_VERIFY_WITH_TIMEOUT(dispatch.out().contains(QStringLiteral("robot: disconnected")), 40000);
    QTest::qWait(1500);
    QCOMPARE(dispatch.process().state(), QProcess::Running);

    sim = robotSim(port, {}, 10);
    // The same plan, or a new one from the robot's clock: the restarted robot must not start
    // the old plan over from its own start time.
    QTRY_VERIFY_WITH_TIMEOUT(dispatch.out().contains(QStringLiteral("re-dispatched plan ")), 120000);
    const QString again = dispatch.out().section(QStringLiteral("re-dispatched plan "), 1).section(u' ', 0, 0);
    QVERIFY(!again.isEmpty());
    QTRY_VERIFY_WITH_TIMEOUT(sim->err().contains(QStringLiteral("executing plan ") + again), 40000);
    QCOMPARE(dispatch.out().count(QStringLiteral("robot: connected")), 2);

    dispatch.process().terminate(); // as Ctrl-C: the report, and exit 6 (stopped), not 0
    QVERIFY(dispatch.finished(10000));
    QCOMPARE(dispatch.process().exitCode(), 6);
    QVERIFY2(dispatch.out().contains(QStringLiteral("stopped by the user")), qPrintable(dispatch.out()));
    QVERIFY(dispatch.out().contains(QStringLiteral("Not found")));
    QTRY_VERIFY_WITH_TIMEOUT(sim->err().contains(QStringLiteral("cancelled")), 40000);
}

void TestDispatchCli::wrongToken()
{
    const quint16 port = freePort();
    auto sim = robotSim(port, {QStringLiteral("--token"), QStringLiteral("right-one")});
    QTRY_VERIFY_WITH_TIMEOUT(sim->out().contains(QStringLiteral("bearer token required")), 80000);
    Child dispatch(dispatchArgs(QStringLiteral("ws://127.0.0.1:%1").arg(port), QStringLiteral("r18"), 10)
                   << QStringLiteral("--token") << QStringLiteral("wrong-one") << QStringLiteral("--connect-timeout")
                   << QStringLiteral("3"));
    QVERIFY(dispatch.finished(30000));
    QCOMPARE(dispatch.process().exitCode(), 5); // refused: final
    QVERIFY2(dispatch.err().contains(QStringLiteral("the robot refused the token (HTTP 401)")), qPrintable(dispatch.err()));
    QTRY_VERIFY_WITH_TIMEOUT(sim->err().contains(QStringLiteral("wrong or missing bearer token")), 20000);
    // Following, a 401 ends the search at once (it was retried every 30 s for ever).
    QElapsedTimer clock;
    clock.start();
    Child following(dispatchArgs(QStringLiteral("ws://127.0.0.1:%1").arg(port), QStringLiteral("r18"), 30)
                    << QStringLiteral("--token") << QStringLiteral("wrong-one") << QStringLiteral("--follow"));
    QVERIFY(following.finished(30000));
    QCOMPARE(following.process().exitCode(), 5);
    QVERIFY2(clock.elapsed() < 20000, qPrintable(QString::number(clock.elapsed())));

    Child right(dispatchArgs(QStringLiteral("ws://127.0.0.1:%1").arg(port), QStringLiteral("r18"), 10)
                << QStringLiteral("--token") << QStringLiteral("right-one"));
    QVERIFY(right.finished(30000));
    QVERIFY2(right.process().exitCode() == 0, qPrintable(right.err()));
    QVERIFY(right.out().contains(QStringLiteral("sent; not following")));
}

void TestDispatchCli::rejectedGoalFails()
{
    // nav2 rejects every goal and rosbridge never answers: after one replan, refused again, the
    // search ends with a message saying so and exit 1.
    const quint16 port = freePort();
    auto sim = robotSim(port, {QStringLiteral("--goal-fault"), QStringLiteral("reject")}, 10);
    QTRY_VERIFY_WITH_TIMEOUT(sim->out().contains(QStringLiteral("listening")), 80000);
    QVERIFY(sim->out().contains(QStringLiteral("a goal holds its connection")));
    Child dispatch(dispatchArgs(QStringLiteral("ws://127.0.0.1:%1").arg(port), QStringLiteral("r13"), 30)
                   << QStringLiteral("--follow") << QStringLiteral("--nav2") << QStringLiteral("humble")
                   << QStringLiteral("--goal-silence") << QStringLiteral("1"));
    QVERIFY(dispatch.finished(120000));
    QCOMPARE(dispatch.process().exitCode(), 1);
    QVERIFY2(dispatch.err().contains(QStringLiteral("musb dispatch: the robot failed 4 goals in a row")), qPrintable(dispatch.err()));
    QVERIFY2(dispatch.err().contains(QStringLiteral("did not take the goal")), qPrintable(dispatch.err()));
    QVERIFY2(dispatch.out().contains(QStringLiteral("The robot's goals that failed (4)")), qPrintable(dispatch.out()));
    QVERIFY(dispatch.out().contains(QStringLiteral("(replanned)")));
    QTRY_VERIFY_WITH_TIMEOUT(sim->err().contains(QStringLiteral("rejected (--goal-fault reject)")), 20000);
}

void TestDispatchCli::refusedConnectionSaysSo()
{
    // Nothing listens: "connection refused", not "the robot closed the connection (code 1000)".
    Child dispatch(dispatchArgs(QStringLiteral("ws://127.0.0.1:%1").arg(freePort()), QStringLiteral("r18"), 10)
                   << QStringLiteral("--connect-timeout") << QStringLiteral("2"));
    QVERIFY(dispatch.finished(30000));
    QCOMPARE(dispatch.process().exitCode(), 3); // never reached
    QVERIFY2(dispatch.err().contains(QStringLiteral("connection refused by 127.0.0.1:")), qPrintable(dispatch.err()));
    QVERIFY2(!dispatch.err().contains(QStringLiteral("code 1000")), qPrintable(dispatch.err()));
    // Following a robot it never reaches: the same, after --connect-timeout, not at the deadline
    // with exit 0.
    Child following(dispatchArgs(QStringLiteral("ws://127.0.0.1:%1").arg(freePort()), QStringLiteral("r18"), 30)
                    << QStringLiteral("--connect-timeout") << QStringLiteral("2") << QStringLiteral("--follow"));
    QVERIFY(following.finished(30000));
    QCOMPARE(following.process().exitCode(), 3);
    QVERIFY2(following.err().contains(QStringLiteral("could not reach the robot in 2 s")), qPrintable(following.err()));
}

void TestDispatchCli::silentRobotIsNoContact()
{
    // A server that takes the WebSocket and says nothing (no pose, no status): warned about
    // while following, and the search's end is no success (it was exit 0 without a word).
    QWebSocketServer server(QStringLiteral("silent"), QWebSocketServer::NonSecureMode);
    QVERIFY(server.listen(QHostAddress::LocalHost, 0));
    std::vector<std::unique_ptr<QWebSocket>> sockets;
    connect(&server, &QWebSocketServer::newConnection, this, [&] {
        while (server.hasPendingConnections())
            sockets.emplace_back(server.nextPendingConnection());
    });
    QStringList args = dispatchArgs(QStringLiteral("ws://127.0.0.1:%1").arg(server.serverPort()), QStringLiteral("r18"), 1)
                       << QStringLiteral("--follow") << QStringLiteral("--silence") << QStringLiteral("2");
    args[args.indexOf(QStringLiteral("+1"))] = QStringLiteral("+0.15"); // nine seconds of search
    Child dispatch(args);
    QTRY_VERIFY_WITH_TIMEOUT(dispatch.process().state() == QProcess::NotRunning, 60000); // the server answers meanwhile
    dispatch.finished(1000);
    QVERIFY(!sockets.empty());
    QCOMPARE(dispatch.process().exitCode(), 4);
    QVERIFY2(dispatch.err().contains(QStringLiteral("the robot has sent nothing for")), qPrintable(dispatch.err()));
    QVERIFY2(dispatch.err().contains(QStringLiteral("never sent a pose or a status")), qPrintable(dispatch.err()));
    // The deadline passed at the deadline, not at the start where the silent robot's clock stood.
    QVERIFY2(dispatch.out().contains(QStringLiteral("Search ended at 14:00:09: the deadline passed")), qPrintable(dispatch.out()));
    // A robot that sends no clock: each line is stamped with the time it happens (the start plus
    // the wall time since), not all with the start.
    static const QRegularExpression warned(QStringLiteral("^(\\d\\d:\\d\\d:\\d\\d)  warning: the robot has sent nothing"),
                                           QRegularExpression::MultilineOption);
    const QRegularExpressionMatch first = warned.match(dispatch.err());
    QVERIFY2(first.hasMatch(), qPrintable(dispatch.err()));
    QVERIFY2(first.captured(1) > QStringLiteral("14:00:01"), qPrintable(dispatch.err()));
}

void TestDispatchCli::wssWithCaFile()
{
    const QString openssl = QStandardPaths::findExecutable(QStringLiteral("openssl"));
    if (openssl.isEmpty())
        QSKIP("openssl is not installed: no test certificates");
    QTemporaryDir dir;
    const auto run = [&](const QStringList &args) {
        QProcess p;
        p.setWorkingDirectory(dir.path());
        p.start(openssl, args);
        p.waitForFinished(30000);
        return p.exitCode() == 0;
    };
    QFile ext(dir.filePath(QStringLiteral("ext.cnf")));
    QVERIFY(ext.open(QIODevice::WriteOnly));
    ext.write("subjectAltName=IP:127.0.0.1\n");
    ext.close();
    QVERIFY(run({"req", "-x509", "-newkey", "rsa:2048", "-nodes", "-keyout", "ca.key", "-out", "ca.pem", "-days", "2", "-subj", "/CN=test CA"}));
    QVERIFY(run({"req", "-newkey", "rsa:2048", "-nodes", "-keyout", "robot.key", "-out", "robot.csr", "-subj", "/CN=robot"}));
    QVERIFY(run({"x509", "-req", "-in", "robot.csr", "-CA", "ca.pem", "-CAkey", "ca.key", "-CAcreateserial", "-out", "robot.pem", "-days", "2", "-extfile", "ext.cnf"}));

    const quint16 port = freePort();
    auto sim = robotSim(port, {QStringLiteral("--cert"), dir.filePath(QStringLiteral("robot.pem")),
                               QStringLiteral("--key"), dir.filePath(QStringLiteral("robot.key"))});
    QTRY_VERIFY_WITH_TIMEOUT(sim->out().contains(QStringLiteral("listening on wss://")), 80000);
    Child dispatch(dispatchArgs(QStringLiteral("wss://127.0.0.1:%1").arg(port), QStringLiteral("r18"), 10)
                   << QStringLiteral("--ca") << dir.filePath(QStringLiteral("ca.pem")));
    QVERIFY(dispatch.finished(30000));
    QVERIFY2(dispatch.process().exitCode() == 0, qPrintable(dispatch.err()));
    QTRY_VERIFY_WITH_TIMEOUT(sim->err().contains(QStringLiteral("executing plan")), 40000);
}

void TestDispatchCli::usageErrors_data()
{
    QTest::addColumn<QStringList>("arguments");
    QTest::addColumn<int>("exitCode");
    QTest::addColumn<QString>("message");
    QTest::newRow("http robot") << (dispatchArgs(QStringLiteral("http://127.0.0.1:1"), QStringLiteral("r18"), 10)) << 2 << "--robot must be ws://";
    QTest::newRow("no robot") << QStringList{QStringLiteral("dispatch"), kHome, QStringLiteral("--find"), QStringLiteral("r18"),
                                             QStringLiteral("--at"), QStringLiteral("14:00"), QStringLiteral("--deadline"), QStringLiteral("+10")}
                              << 2 << "--robot";
    QTest::newRow("nav2 foxy") << (dispatchArgs(QStringLiteral("ws://127.0.0.1:1"), QStringLiteral("r18"), 10) << QStringLiteral("--nav2") << QStringLiteral("foxy"))
                               << 2 << "--nav2 must be off, humble or kilted";
    QTest::newRow("unknown resident") << dispatchArgs(QStringLiteral("ws://127.0.0.1:1"), QStringLiteral("r99"), 10) << 1 << "r99";
    QTest::newRow("listen nonsense") << QStringList{QStringLiteral("robot-sim"), kHome, QStringLiteral("--listen"), QStringLiteral("nowhere")}
                                     << 2 << "--listen 'nowhere' is not HOST:PORT";
    QTest::newRow("cert without key") << QStringList{QStringLiteral("robot-sim"), kHome, QStringLiteral("--cert"), QStringLiteral("x.pem")}
                                      << 2 << "--cert and --key go together";
    QTest::newRow("speedup zero") << QStringList{QStringLiteral("robot-sim"), kHome, QStringLiteral("--speedup"), QStringLiteral("0")}
                                  << 2 << "--speedup";
    QTest::newRow("lift fault nonsense") << QStringList{QStringLiteral("robot-sim"), kHome, QStringLiteral("--lift-fault"), QStringLiteral("fire")}
                                         << 2 << "--lift-fault must be none, never, stale, door or map";
    QTest::newRow("lifts nonsense") << dispatchArgs(QStringLiteral("ws://127.0.0.1:1"), QStringLiteral("r24"), 10) + QStringList{QStringLiteral("--lifts"), QStringLiteral("stairs")}
                                    << 2 << "--lifts must be app or robot";
    QTest::newRow("lift states topic") << dispatchArgs(QStringLiteral("ws://127.0.0.1:1"), QStringLiteral("r24"), 10) + QStringList{QStringLiteral("--lift-states"), QStringLiteral("/lifts")}
                                       << 2 << "--lift-states must be a topic whose last name is lift_states";
}

void TestDispatchCli::usageErrors()
{
    QFETCH(QStringList, arguments);
    QFETCH(int, exitCode);
    QFETCH(QString, message);
    Child c(arguments);
    QVERIFY(c.finished(30000));
    QCOMPARE(c.process().exitCode(), exitCode);
    QVERIFY2(c.err().contains(message), qPrintable(c.err()));
}

QTEST_GUILESS_MAIN(TestDispatchCli)
#include "tst_dispatchcli.moc"
