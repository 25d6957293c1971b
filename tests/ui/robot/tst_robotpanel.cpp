// The robot panel end to end over loopback against the simulated robot (no mocks of the link):
// a search on the default home found with a replan after each detection and kept in a database;
// a refused token; the robot killed mid-plan and back; a replan waiting for the user; a pinned
// self-signed certificate; a flood of poses; the settings kept.

#include "robottesthelpers.h"
#include "../../robotlink/processmemory.h"
#include "../../robotlink/storedhome.h"
#include "../studiotestsupport.h"

#include "analysis/simulationoverlayitem.h"
#include "analysis/simulationpanel.h"
#include "canvas/floorscene.h"
#include "canvas/floorview.h"
#include "editing/editordocument.h"
#include "homesession.h"
#include "language.h"
#include "mainwindow.h"
#include "preview/heatlegend.h"
#include "preview/previewoverlay.h"
#include "robot/linklogview.h"
#include "preview/previewcontroller.h"
#include "robot/robotdock.h"
#include "robot/robotpanel.h"
#include "robot/robotplanitem.h"
#include "robot/robotposeitem.h"
#include "robot/searchreportview.h"
#include "tools/abstracttool.h"

#include "model/floor.h"
#include "robotlink/rosbridgeserver.h"
#include "store/store.h"

#include <QCheckBox>
#include <QComboBox>
#include <QCryptographicHash>
#include <QDir>
#include <QDockWidget>
#include <QFile>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMainWindow>
#include <QMenuBar>
#include <QProcess>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QSslCertificate>
#include <QSslKey>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <cmath>

using namespace musb;
using namespace musb::ui;
using namespace musb::test;
using robot::RobotSimServer;
using State = robot::RosbridgeClient::State;
using Light = RobotPanel::Light;

namespace {

QString run(const QString &program, const QStringList &args, const QString &dir)
{
    QProcess p;
    p.setWorkingDirectory(dir);
    p.start(program, args);
    if (!p.waitForFinished(20000) || p.exitCode() != 0)
        return QString::fromLocal8Bit(p.readAllStandardError());
    return {};
}

} // namespace

class TestRobotPanel : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void init();
    void findsResidentsEndToEnd();
    void wrongTokenRefused();
    void badUrl();
    void robotKilledMidPlan();
    void replanWaitsForUser();
    void progressFromNav2Feedback();
    void aBuildingsSearchShowsTheLevelAndTheLift();
    void progressFollowsThePlan_data();
    void progressFollowsThePlan();
    void selfSignedCertificatePinned();
    void poseFloodKeepsGuiResponsive();
    void settingsPersist();
    void theTokenIsNeverInTheSettingsFile();
    void aPlainTextTokenLeavesTheSettingsFile();
    void dockInstalled();
    void aLiveRobotTakesTheFloorFromASimulation_data();
    void aLiveRobotTakesTheFloorFromASimulation();

private:
    std::unique_ptr<RobotPanel> newPanel(quint16 port, const QString &scheme = QStringLiteral("ws"));
    void useSnapshot(RobotPanel &panel, const Query &q);

    std::shared_ptr<const Precomputation> m_pre;
    QTemporaryDir m_dir;
    bool m_haveCerts = false;
};

void TestRobotPanel::initTestCase()
{
    // No session bus, hence no keychain: the token's fallback is what these tests see and check.
    qunsetenv("DBUS_SESSION_BUS_ADDRESS");
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName(QStringLiteral("musb-tests"));
    QCoreApplication::setApplicationName(QStringLiteral("tst_robotpanel"));
    m_pre = std::make_shared<const Precomputation>(defaultHome(), testDate());
    // A self-signed certificate for 127.0.0.1, made now (nothing secret is committed).
    const QString openssl = QStandardPaths::findExecutable(QStringLiteral("openssl"));
    if (openssl.isEmpty())
        return;
    const QString err = run(openssl, {"req", "-x509", "-newkey", "ec", "-pkeyopt", "ec_paramgen_curve:prime256v1", "-nodes",
                                      "-keyout", "self.key", "-out", "self.pem", "-days", "2", "-subj", "/CN=robot",
                                      "-addext", "subjectAltName=IP:127.0.0.1"}, m_dir.path());
    QVERIFY2(err.isEmpty(), qPrintable(err));
    m_haveCerts = true;
}

void TestRobotPanel::init()
{
    QSettings().clear();
}

std::unique_ptr<RobotPanel> TestRobotPanel::newPanel(quint16 port, const QString &scheme)
{
    auto panel = std::make_unique<RobotPanel>();
    panel->setLinkTimings(fastLink());
    panel->findChild<QLineEdit *>(QStringLiteral("robotUrl"))->setText(QStringLiteral("%1://127.0.0.1:%2").arg(scheme).arg(port));
    panel->resize(440, 980);
    panel->show();
    return panel;
}

void TestRobotPanel::useSnapshot(RobotPanel &panel, const Query &q)
{
    const SnapshotPtr snap = snapshot(m_pre, q);
    panel.setSnapshotSource([snap] { return snap; });
}

void TestRobotPanel::findsResidentsEndToEnd()
{
    // The care home's database with the default home in it.
    const QString dbPath = m_dir.filePath(QStringLiteral("e2e.sqlite"));
    const QString homeName = databaseWithDefaultHome(dbPath);
    const quint16 port = freePort();
    RobotSimServer sim(defaultHome());
    QVERIFY(sim.start(simOptions(port, 120)));
    QSignalSpy started(&sim, &RobotSimServer::planStarted);

    // The studio: the floor with the robot on it, and the panel beside it.
    doc::EditorDocument document(doc::documentFor(defaultHome()));
    FloorScene scene(&document);
    auto *poseItem = new RobotPoseItem;
    scene.addItem(poseItem);
    QWidget studio;
    auto *row = new QHBoxLayout(&studio);
    auto *view = new FloorView;
    view->setScene(&scene);
    row->addWidget(view, 1);
    std::unique_ptr<RobotPanel> panel = newPanel(port);
    panel->setDatabase(std::make_shared<store::Store>(dbPath)); // the home by the snapshot's name
    row->addWidget(panel.get());
    studio.resize(1300, 980);
    studio.show();
    QVERIFY(QTest::qWaitForWindowExposed(&studio));
    view->fitRect(scene.floorBounds());
    connect(panel.get(), &RobotPanel::robotPoseChanged, poseItem, &RobotPoseItem::setPose);
    connect(panel.get(), &RobotPanel::linkLive, poseItem, &RobotPoseItem::setLive);
    QSignalSpy regions(panel.get(), &RobotPanel::robotRegionChanged);
    QSignalSpy finished(panel.get(), &RobotPanel::searchFinished);

    // r24 and r17 in the garden, r23 in the dining hall, all available at 14:00.
    useSnapshot(*panel, query({"r24", "r23", "r17"}, 14 * kHour, 45));
    QPushButton *dispatch = panel->findChild<QPushButton *>(QStringLiteral("robotDispatch"));
    QVERIFY(dispatch->isEnabled());
    QTest::mouseClick(dispatch, Qt::LeftButton);
    QVERIFY(panel->session() && panel->session()->isActive());
    bool shotMid = false;
    QStringList staleClocks; // the progress's robot clock behind a find, once the find is handled
    connect(panel->session(), &robot::SearchSession::residentFound, this,
            [&](const QString &, const QString &, Seconds time) {
        QTimer::singleShot(0, &studio, [&, time] {
            const QString clock = panel->progressText().section(QStringLiteral("robot's clock "), 1);
            const std::optional<Seconds> shown = parseTimeOfDay(clock.toStdString());
            if (!shown || *shown < std::floor(time))
                staleClocks << QStringLiteral("%1 after a find at %2").arg(clock, QString::fromStdString(formatTimeOfDay(time)));
        });
        if (shotMid)
            return;
        shotMid = true;
        QTimer::singleShot(400, &studio, [&] { studio.grab().save(shotsDir() + QStringLiteral("/robot-mid-search.png")); });
    });
    QTRY_COMPARE_WITH_TIMEOUT(panel->light(), Light::Ready, 20000);
    QVERIFY2(panel->statusText().startsWith(QStringLiteral("Ready")), qPrintable(panel->statusText()));
    QTRY_VERIFY_WITH_TIMEOUT(!finished.isEmpty(), 360000);
    QTest::qWait(300);
    panel->logView()->flush();
    studio.grab().save(shotsDir() + QStringLiteral("/robot-report.png"));

    const auto report = finished.at(0).at(0).value<robot::SearchSession::Report>();
    for (double ms : panel->replanLatencies())
        qInfo("studio replan: detection arriving to new plan sent %.2f ms", ms);
    QVERIFY2(staleClocks.isEmpty(), qPrintable(staleClocks.join(QStringLiteral("; "))));
    QCOMPARE(report.reason, QStringLiteral("everyone was found"));
    QCOMPARE(report.found.size(), size_t(3));
    QCOMPARE(report.plans, 3); // one at the start, one after each find but the last
    QCOMPARE(panel->replanLatencies().size(), size_t(2));
    QTRY_COMPARE_WITH_TIMEOUT(started.count(), 3, 20000); // the robot executed every plan
    // The report names each resident, found, with a room and a time inside the search.
    const QStringList rows = panel->reportView()->rows();
    QCOMPARE(rows.size(), 3);
    for (const QString &r : rows) {
        const QStringList cells = r.split(QStringLiteral(" | "));
        QCOMPARE(cells.value(1), QStringLiteral("found"));
        QVERIFY(!cells.value(2).isEmpty());
        const std::optional<Seconds> t = parseTimeOfDay(cells.value(3).toStdString());
        QVERIFY2(t && *t >= 14 * kHour && *t <= 14.75 * kHour, qPrintable(r));
    }
    QVERIFY(!panel->findChild<QPushButton *>(QStringLiteral("robotCancel"))->isEnabled());
    // The progress line no longer reads as if the search were under way: its count is the last plan's.
    QVERIFY2(panel->progressText().startsWith(QStringLiteral("Search over: Found 3 of 3 · this plan: ")), qPrintable(panel->progressText()));
    // The bar counts what the search is about: everyone sought was found.
    QCOMPARE(panel->progressValue(), 3);

    // The database holds the detections and the three plans.
    store::Store db(dbPath);
    QVERIFY(keepsEveryFind(db.detections(homeName, testDate()), panel->session()->detections(), report));
    QTRY_COMPARE_WITH_TIMEOUT(int(db.plans(homeName).size()), 3, 8000);

    // The robot moved through rooms, each a region of the floor; the last one is where it stands.
    QVERIFY(regions.count() >= 2);
    const Floor &floor = m_pre->floor();
    for (const QList<QVariant> &r : regions)
        QVERIFY(floor.indexOf(r.at(0).toString().toStdString()) >= 0);
    const robot::RobotPose last = panel->client().latestPose();
    QTRY_VERIFY_WITH_TIMEOUT(std::hypot(poseItem->shownPosition().x() - last.pose.x, poseItem->shownPosition().y() - last.pose.y) < 1e-9, 8000);
    const RegionIndex at = floor.regionAt(Point(last.pose.x, last.pose.y));
    if (at >= 0)
        QCOMPARE(regions.last().at(0).toString(), QString::fromStdString(floor.regionId(at)));
}

void TestRobotPanel::wrongTokenRefused()
{
    const quint16 port = freePort();
    RobotSimServer sim(defaultHome());
    RobotSimServer::Options o = simOptions(port, 1);
    o.server.token = "the-right-one";
    QVERIFY(sim.start(o));
    std::unique_ptr<RobotPanel> panel = newPanel(port);
    panel->findChild<QLineEdit *>(QStringLiteral("robotToken"))->setText(QStringLiteral("a-wrong-one"));
    QTest::mouseClick(panel->findChild<QPushButton *>(QStringLiteral("robotConnect")), Qt::LeftButton);
    QTRY_COMPARE_WITH_TIMEOUT(panel->light(), Light::Failed, 20000);
    QVERIFY2(panel->statusText().contains(QStringLiteral("HTTP 401")), qPrintable(panel->statusText()));
    QVERIFY2(panel->statusText().contains(QStringLiteral("refused the token")), qPrintable(panel->statusText()));
    panel->grab().save(shotsDir() + QStringLiteral("/robot-401.png"));
    // A refused token does not fix itself: no retries hammering the robot.
    const int reconnects = panel->client().stats().reconnects;
    QTest::qWait(800);
    QCOMPARE(panel->client().state(), State::Disconnected);
    QVERIFY(panel->client().stats().reconnects <= reconnects + 1);
    QCOMPARE(panel->findChild<QPushButton *>(QStringLiteral("robotConnect"))->text(), QStringLiteral("Connect"));
    // The right token: ready.
    panel->findChild<QLineEdit *>(QStringLiteral("robotToken"))->setText(QStringLiteral("the-right-one"));
    panel->connectToRobot();
    QTRY_COMPARE_WITH_TIMEOUT(panel->light(), Light::Ready, 20000);
}

void TestRobotPanel::badUrl()
{
    std::unique_ptr<RobotPanel> panel = newPanel(1);
    panel->findChild<QLineEdit *>(QStringLiteral("robotUrl"))->setText(QStringLiteral("http://robot:9090"));
    panel->connectToRobot();
    QCOMPARE(panel->light(), Light::Failed);
    QVERIFY2(panel->statusText().contains(QStringLiteral("ws://HOST:PORT")), qPrintable(panel->statusText()));
    QCOMPARE(panel->client().state(), State::Disconnected);
}

void TestRobotPanel::robotKilledMidPlan()
{
    const quint16 port = freePort();
    auto sim = std::make_unique<RobotSimServer>(defaultHome());
    QVERIFY(sim->start(simOptions(port, 20)));
    std::unique_ptr<RobotPanel> panel = newPanel(port);
    // Nobody to be found quickly: r13 has no appointments today (spare time anywhere).
    useSnapshot(*panel, query({"r13", "r25"}, 14 * kHour, 60));
    QVERIFY(panel->dispatchSearch());
    QTRY_COMPARE_WITH_TIMEOUT(panel->light(), Light::Ready, 20000);
    QTRY_COMPARE_WITH_TIMEOUT(sim->planId(), panel->session()->planId(), 20000);
    const QString planId = panel->session()->planId();
    QTest::qWait(500);

    sim.reset(); // the robot goes away mid-plan
    QTRY_COMPARE_WITH_TIMEOUT(panel->light(), Light::Failed, 20000);
    QVERIFY2(panel->statusText().startsWith(QStringLiteral("Disconnected")), qPrintable(panel->statusText()));
    QVERIFY2(panel->statusText().contains(QStringLiteral("retrying")), qPrintable(panel->statusText()));
    QVERIFY(panel->session()->isActive());
    QTest::qWait(1000); // a few failed attempts

    sim = std::make_unique<RobotSimServer>(defaultHome());
    QSignalSpy started(sim.get(), &RobotSimServer::planStarted);
    QVERIFY(sim->start(simOptions(port, 20)));
    QTRY_COMPARE_WITH_TIMEOUT(panel->light(), Light::Ready, 40000);
    QTRY_COMPARE_WITH_TIMEOUT(started.count(), 1, 20000);
    // The same plan, or a new one from the robot's clock once that passed the plan's first step.
    QCOMPARE(started.at(0).at(0).toString(), panel->session()->planId());
    if (panel->session()->planId() != planId)
        QVERIFY(panel->session()->plan()->query.start > 14 * kHour);
    QVERIFY(panel->session()->isActive());
    panel->logView()->flush();
    QVERIFY(panel->logView()->toPlainText().contains(QStringLiteral("sent again after reconnecting")));
    panel->cancelSearch();
    QVERIFY(!panel->session()->isActive());
    QVERIFY(panel->reportView()->rows().value(0).contains(QStringLiteral("NOT FOUND")));
}

void TestRobotPanel::replanWaitsForUser()
{
    const quint16 port = freePort();
    RobotSimServer sim(defaultHome());
    QVERIFY(sim.start(simOptions(port, 1)));
    QSignalSpy started(&sim, &RobotSimServer::planStarted);
    std::unique_ptr<RobotPanel> panel = newPanel(port);
    panel->findChild<QCheckBox *>(QStringLiteral("robotAutoReplan"))->setChecked(false);
    useSnapshot(*panel, query({"r18", "r13"}, 14.5 * kHour, 30));
    QVERIFY(panel->dispatchSearch());
    robot::SearchSession *follower = panel->session();
    QVERIFY(!follower->options().autoReplan);
    QTRY_COMPARE_WITH_TIMEOUT(sim.planId(), follower->planId(), 20000);
    const QString first = follower->planId();

    sim.server().publish(QLatin1String(robot::topic::detections),
                         robot::encodeDetection({QStringLiteral("r18"), QStringLiteral("tv"), 14.6 * kHour}));
    QPushButton *replanNow = panel->findChild<QPushButton *>(QStringLiteral("robotReplanNow"));
    QTRY_VERIFY_WITH_TIMEOUT(replanNow->isVisible(), 20000);
    QVERIFY(follower->replanPending());
    QCOMPARE(follower->planId(), first); // nothing sent until the user says so
    QVERIFY(panel->reportView()->rows().value(0).contains(QStringLiteral("| found |")));
    panel->grab().save(shotsDir() + QStringLiteral("/robot-replan-waiting.png"));
    QTest::qWait(300);
    QCOMPARE(started.count(), 1);

    QTest::mouseClick(replanNow, Qt::LeftButton);
    QVERIFY(follower->planId() != first);
    QVERIFY(!replanNow->isVisible());
    QTRY_COMPARE_WITH_TIMEOUT(started.count(), 2, 20000);
    QCOMPARE(started.last().at(0).toString(), follower->planId());
    panel->cancelSearch();
}

void TestRobotPanel::progressFromNav2Feedback()
{
    // With nav2 on, the robot drives the goal's poses and its feedback counts them down.
    const quint16 port = freePort();
    RobotSimServer sim(defaultHome());
    QVERIFY(sim.start(simOptions(port, 60)));
    std::unique_ptr<RobotPanel> panel = newPanel(port);
    auto *nav2 = panel->findChild<QComboBox *>(QStringLiteral("robotNav2"));
    nav2->setCurrentIndex(nav2->findData(QStringLiteral("humble")));
    useSnapshot(*panel, query({"r13", "r25"}, 14 * kHour, 30));
    QVERIFY(panel->dispatchSearch());
    static const QRegularExpression counted(QStringLiteral("this plan: (\\d+) of (\\d+) waypoint"));
    QTRY_VERIFY_WITH_TIMEOUT(counted.match(panel->progressText()).hasMatch()
                                 && counted.match(panel->progressText()).captured(1).toInt() >= 2, 15000);
    const QRegularExpressionMatch m = counted.match(panel->progressText());
    QVERIFY2(m.captured(2).toInt() > 10, qPrintable(panel->progressText()));
    QVERIFY(m.captured(1).toInt() < m.captured(2).toInt());
    QVERIFY2(panel->progressText().startsWith(QStringLiteral("Found 0 of 2 · ")), qPrintable(panel->progressText()));
    QVERIFY2(panel->progressText().contains(QStringLiteral(" min left")), qPrintable(panel->progressText()));
    QCOMPARE(panel->progressValue(), 0); // nobody found yet
    panel->grab().save(shotsDir() + QStringLiteral("/robot-nav2-progress.png"));
    panel->cancelSearch();
}

void TestRobotPanel::aBuildingsSearchShowsTheLevelAndTheLift()
{
    // SPEC §14: in a building the panel says which floor the robot is on and what it does with
    // the lift, as it does it.
    const quint16 port = freePort();
    RobotSimServer sim(buildingWithMaps());
    RobotSimServer::Options o = simOptions(port, 60);
    o.seed = 2;
    o.date = buildingDate();
    QVERIFY(sim.start(o));
    std::unique_ptr<RobotPanel> panel = newPanel(port);
    const auto pre = std::make_shared<const Precomputation>(buildingWithMaps(), buildingDate());
    const SnapshotPtr snap = snapshot(pre, upstairsQuery());
    panel->setSnapshotSource([snap] { return snap; });
    QVERIFY(panel->dispatchSearch());
    QTRY_VERIFY_WITH_TIMEOUT(panel->progressText().contains(QLatin1String("on Ground floor")), 15000);
    QTRY_VERIFY_WITH_TIMEOUT(panel->progressText().contains(QLatin1String("waiting for Lift")), 30000);
    QTRY_VERIFY_WITH_TIMEOUT(panel->progressText().contains(QLatin1String("on Second floor")), 30000);
    panel->grab().save(shotsDir() + QStringLiteral("/robot-building.png"));
    panel->cancelSearch();
}

void TestRobotPanel::progressFollowsThePlan_data()
{
    QTest::addColumn<QString>("nav2");
    QTest::newRow("nav2 off: rooms searched, from /musb/status") << "off";
    QTest::newRow("nav2: waypoints, from the goal's feedback") << "humble";
}

void TestRobotPanel::progressFollowsThePlan()
{
    // A bare rosbridge server speaks for the robot, one message at a time: after each status or
    // feedback the progress has moved on; a detection replans, and the canvas then shows the new
    // plan's path; the robot is drawn labelled, with its heading.
    QFETCH(QString, nav2);
    const quint16 port = freePort();
    robot::RosbridgeServer server;
    robot::RosbridgeServer::Options o;
    o.port = port;
    QVERIFY(server.listen(o));
    QSignalSpy received(&server, &robot::RosbridgeServer::received);
    std::unique_ptr<RobotPanel> panel = newPanel(port);
    auto *layout = panel->findChild<QComboBox *>(QStringLiteral("robotNav2"));
    layout->setCurrentIndex(layout->findData(nav2));
    QGraphicsScene scene;
    auto *pathItem = new RobotPlanItem;
    auto *poseItem = new RobotPoseItem;
    scene.addItem(pathItem);
    scene.addItem(poseItem);
    connect(panel.get(), &RobotPanel::robotPathChanged, this, [pathItem](const QPolygonF &p) { pathItem->setPlanPath(p); });
    connect(panel.get(), &RobotPanel::robotPoseChanged, poseItem, &RobotPoseItem::setPose);
    connect(panel.get(), &RobotPanel::linkLive, poseItem, &RobotPoseItem::setLive);

    useSnapshot(*panel, query({"r24", "r23", "r17"}, 14 * kHour, 45));
    QVERIFY(panel->dispatchSearch());
    robot::SearchSession *session = panel->session();
    QTRY_COMPARE_WITH_TIMEOUT(panel->light(), Light::Ready, 20000);
    QTRY_VERIFY_WITH_TIMEOUT(!received.isEmpty(), 20000); // the plan arrived
    const robot::SearchSession::Progress start = session->progress();
    QVERIFY(start.total >= 2);
    QCOMPARE(start.done, 0);
    static const QRegularExpression counted(QStringLiteral("this plan: (\\d+) of (\\d+) "));
    QCOMPARE(counted.match(panel->progressText()).captured(1), QStringLiteral("0"));
    QCOMPARE(pathItem->plansShown(), 1);
    QVERIFY(pathItem->isVisible());
    QVERIFY(pathItem->planPath().size() >= 2);
    const QPolygonF firstPath = pathItem->planPath();

    const Plan &plan = *session->plan();
    for (int k = 1; k <= std::min(start.total, 4); ++k) {
        if (nav2 == u"off") {
            // The robot's step: just after the k-th search of the plan has begun.
            std::vector<Seconds> searches;
            for (const Visit &v : plan.visits)
                if (v.searchStart)
                    searches.push_back(*v.searchStart);
            const int step = int(std::ceil((searches[size_t(k - 1)] - plan.query.start) / plan.dt)) + 1;
            server.publish(QLatin1String(robot::topic::status),
                           robot::encodeStatus({session->planId(), step, robot::PlanStatus::State::Running}));
        } else {
            QTRY_VERIFY_WITH_TIMEOUT(std::any_of(received.begin(), received.end(), [](const QList<QVariant> &r) {
                return r.at(1).value<robot::RosbridgeMessage>().op == robot::Op::SendActionGoal;
            }), 20000);
            const auto goal = std::find_if(received.begin(), received.end(), [](const QList<QVariant> &r) {
                return r.at(1).value<robot::RosbridgeMessage>().op == robot::Op::SendActionGoal;
            });
            const auto client = goal->at(0).value<robot::RosbridgeServer::ClientId>();
            const QString id = goal->at(1).value<robot::RosbridgeMessage>().id;
            server.send(client, robot::makeActionFeedback(id, {{QStringLiteral("number_of_poses_remaining"), start.total - k}}));
        }
        QTRY_COMPARE_WITH_TIMEOUT(session->progress().done, k, 20000);
        QCOMPARE(counted.match(panel->progressText()).captured(1).toInt(), k);
        QCOMPARE(panel->progressValue(), 0); // the bar is the residents found, none yet
    }
    panel->grab().save(shotsDir() + QStringLiteral("/robot-progress-%1.png").arg(nav2));

    // The robot, live: drawn with its label and heading.
    QTRY_VERIFY_WITH_TIMEOUT((server.publish(QLatin1String(robot::topic::pose),
                                             robot::encodePose({{30, 10, 1.0}, QStringLiteral("map"), 0})),
                              poseItem->isVisible()), 20000);
    QCOMPARE(poseItem->label(), QStringLiteral("Robot"));
    QVERIFY(std::abs(poseItem->shownYaw() - 1.0) < 1e-9);

    // A find: the replanned path replaces the first on the canvas.
    server.publish(QLatin1String(robot::topic::detections),
                   robot::encodeDetection({QStringLiteral("r17"), QStringLiteral("garden"), 14 * kHour + 120}));
    QTRY_COMPARE_WITH_TIMEOUT(pathItem->plansShown(), 2, 20000);
    QVERIFY(pathItem->planPath() != firstPath);
    QCOMPARE(session->progress().done, 0); // the new plan's progress starts again
    panel->cancelSearch();
}

void TestRobotPanel::selfSignedCertificatePinned()
{
    if (!m_haveCerts)
        QSKIP("no openssl to make a test certificate");
    QSslConfiguration tls = QSslConfiguration::defaultConfiguration();
    QFile key(m_dir.filePath(QStringLiteral("self.key")));
    QVERIFY(key.open(QIODevice::ReadOnly));
    tls.setPrivateKey(QSslKey(key.readAll(), QSsl::Ec));
    const QSslCertificate cert = QSslCertificate::fromPath(m_dir.filePath(QStringLiteral("self.pem"))).value(0);
    tls.setLocalCertificate(cert);
    tls.setPeerVerifyMode(QSslSocket::VerifyNone);
    const QByteArray fingerprint = cert.digest(QCryptographicHash::Sha256).toHex(':').toUpper();

    const quint16 port = freePort();
    RobotSimServer sim(defaultHome());
    RobotSimServer::Options o = simOptions(port, 1);
    o.server.tls = tls;
    QVERIFY(sim.start(o));
    {
        std::unique_ptr<RobotPanel> panel = newPanel(port, QStringLiteral("wss"));
        panel->connectToRobot();
        QTRY_COMPARE_WITH_TIMEOUT(panel->pendingCertificate(), fingerprint, 20000);
        QCOMPARE(panel->light(), Light::Failed);
        QPushButton *accept = panel->findChild<QPushButton *>(QStringLiteral("robotAcceptCertificate"));
        QVERIFY(accept->isVisible());
        panel->grab().save(shotsDir() + QStringLiteral("/robot-certificate.png"));
        QTest::qWait(500);
        QCOMPARE(panel->client().state(), State::Disconnected); // waits for the user, no retries
        QTest::mouseClick(accept, Qt::LeftButton);
        QTRY_COMPARE_WITH_TIMEOUT(panel->light(), Light::Ready, 20000);
        QVERIFY(!accept->isVisible());
    }
    // Remembered: a new session trusts this robot's certificate at once.
    std::unique_ptr<RobotPanel> again = std::make_unique<RobotPanel>();
    again->setLinkTimings(fastLink());
    QCOMPARE(again->findChild<QLineEdit *>(QStringLiteral("robotUrl"))->text(), QStringLiteral("wss://127.0.0.1:%1").arg(port));
    again->connectToRobot();
    QTRY_COMPARE_WITH_TIMEOUT(again->light(), Light::Ready, 20000);
    QVERIFY(again->pendingCertificate().isEmpty());
}

void TestRobotPanel::poseFloodKeepsGuiResponsive()
{
#ifdef MUSB_SANITIZED
    QSKIP("the flood measures event-loop latency and resident memory, which a sanitizer build changes");
#endif
    // A bare rosbridge server floods the panel: 2,000 poses and 400 malformed frames (each a log
    // line) a second.
    const quint16 port = freePort();
    robot::RosbridgeServer server;
    robot::RosbridgeServer::Options o;
    o.port = port;
    QVERIFY(server.listen(o));
    std::unique_ptr<RobotPanel> panel = newPanel(port);
    useSnapshot(*panel, query({"r13"}, 14 * kHour, 30)); // the floor for robotRegionChanged
    QGraphicsScene scene;
    auto *item = new RobotPoseItem;
    scene.addItem(item);
    connect(panel.get(), &RobotPanel::robotPoseChanged, item, &RobotPoseItem::setPose);
    panel->connectToRobot();
    QTRY_COMPARE_WITH_TIMEOUT(panel->light(), Light::Ready, 20000);
    const auto publishPose = [&](double x, double y, double yaw) {
        server.publish(QLatin1String(robot::topic::pose), robot::encodePose({{x, y, yaw}, QStringLiteral("map"), 0}));
    };
    QTRY_VERIFY_WITH_TIMEOUT((publishPose(1, 1, 0), panel->client().hasPose()), 20000); // subscribed

    const qint64 rssBefore = residentKiB();
    int published = 0;
    QTimer flood;
    flood.setInterval(5);
    QElapsedTimer floodClock;
    connect(&flood, &QTimer::timeout, this, [&] {
        // Catch up with 2,000 poses a second of wall time whatever the timer manages on a busy machine.
        const int due = int(floodClock.elapsed() * 2);
        for (; published < due; ++published) {
            publishPose(published * 0.001, 2 + std::sin(published * 0.01), published * 0.01);
            if (published % 5 == 0)
                server.broadcastRaw(published % 10 == 0 ? "{\"op\": \"publish\", \"topic\": 42}" : "not json at all");
        }
    });
    // The event loop's worst delay: a 10 ms timer's gaps beyond 10 ms.
    QElapsedTimer clock;
    qint64 lastTick = 0;
    qint64 worstMs = 0;
    QTimer probe;
    probe.setTimerType(Qt::PreciseTimer);
    probe.setInterval(10);
    connect(&probe, &QTimer::timeout, this, [&] {
        const qint64 now = clock.elapsed();
        worstMs = std::max(worstMs, now - lastTick - 10);
        lastTick = now;
    });
    const int movesBefore = item->moves();
    clock.start();
    floodClock.start();
    flood.start();
    probe.start();
    QTest::qWait(3000);
    flood.stop();
    publishPose(12.5, 3.25, 1.0); // the last pose of all
    QTRY_VERIFY_WITH_TIMEOUT(std::abs(item->shownPosition().x() - 12.5) < 1e-9 && std::abs(item->shownPosition().y() - 3.25) < 1e-9, 12000);
    probe.stop();
    QVERIFY(std::abs(item->shownYaw() - 1.0) < 1e-9);
    panel->logView()->flush();
    const qint64 rssAfter = residentKiB();
    const quint64 received = panel->client().stats().posesReceived;
    const int moves = item->moves() - movesBefore;
    qInfo("pose flood: %d poses published, %llu received, %d item moves, worst event-loop delay %lld ms, "
          "log %d lines (%llu dropped), resident memory %+lld KiB",
          published, static_cast<unsigned long long>(received), moves, worstMs, panel->logView()->lineCount(),
          static_cast<unsigned long long>(panel->logView()->dropped()), rssAfter - rssBefore);
    QVERIFY2(worstMs < 250, qPrintable(QString::number(worstMs)));
    QVERIFY2(received > 3000, qPrintable(QString::number(received)));
    // Coalesced: the item moved at most about once per frame, far fewer times than poses came.
    QVERIFY2(moves <= 4000 / 16 + 10, qPrintable(QString::number(moves)));
    QVERIFY(moves > 10);
    // Bounded: the log keeps its newest lines only; memory does not grow with the flood.
    QVERIFY(panel->logView()->lineCount() <= panel->logView()->maxLines());
    QVERIFY(panel->logView()->dropped() > 0);
    QVERIFY2(rssAfter - rssBefore < 64 * 1024, qPrintable(QString::number(rssAfter - rssBefore)));
    QCOMPARE(panel->light(), Light::Ready);
}

void TestRobotPanel::settingsPersist()
{
    {
        RobotPanel panel;
        panel.findChild<QLineEdit *>(QStringLiteral("robotUrl"))->setText(QStringLiteral("wss://robot.local:9443"));
        panel.findChild<QLineEdit *>(QStringLiteral("robotCaFile"))->setText(QStringLiteral("/etc/robot/ca.pem"));
        auto *nav2 = panel.findChild<QComboBox *>(QStringLiteral("robotNav2"));
        nav2->setCurrentIndex(nav2->findData(QStringLiteral("kilted")));
        panel.findChild<QCheckBox *>(QStringLiteral("robotAutoReplan"))->setChecked(false);
        emit panel.findChild<QLineEdit *>(QStringLiteral("robotUrl"))->editingFinished();
    }
    RobotPanel panel;
    QCOMPARE(panel.findChild<QLineEdit *>(QStringLiteral("robotUrl"))->text(), QStringLiteral("wss://robot.local:9443"));
    QCOMPARE(panel.findChild<QLineEdit *>(QStringLiteral("robotCaFile"))->text(), QStringLiteral("/etc/robot/ca.pem"));
    QCOMPARE(panel.findChild<QComboBox *>(QStringLiteral("robotNav2"))->currentData().toString(), QStringLiteral("kilted"));
    QVERIFY(!panel.findChild<QCheckBox *>(QStringLiteral("robotAutoReplan"))->isChecked());
}

static QString settingsFileText()
{
    QSettings().sync();
    QFile file(QSettings().fileName());
    return file.open(QIODevice::ReadOnly) ? QString::fromUtf8(file.readAll()) : QString();
}

// Issue 29, item 7: the token is never in the settings file. Here, as on a desktop without a
// keychain (no session bus), it is not remembered, and the panel says so beside the field.
void TestRobotPanel::theTokenIsNeverInTheSettingsFile()
{
    {
        RobotPanel panel;
        panel.resize(440, 980);
        panel.show();
        auto *token = panel.findChild<QLineEdit *>(QStringLiteral("robotToken"));
        auto *note = panel.findChild<QLabel *>(QStringLiteral("robotTokenNote"));
        QVERIFY(token && note);
        QVERIFY(!note->isVisible());
        token->setText(QStringLiteral("t0ken-in-the-clear"));
        emit token->editingFinished();
        QTRY_VERIFY(note->isVisible());
        QVERIFY2(note->text().contains(QLatin1String("keychain")), qPrintable(note->text()));
        QVERIFY(panel.grab().save(shotsDir() + QStringLiteral("/robot-token-not-remembered.png")));
        QCOMPARE(token->text(), QStringLiteral("t0ken-in-the-clear")); // kept for the session
        const QString file = settingsFileText();
        QVERIFY(!file.isEmpty());
        QVERIFY2(!file.contains(QLatin1String("t0ken-in-the-clear")), qPrintable(file));
    }
    RobotPanel panel;
    QTest::qWait(50); // the keychain's answer
    QVERIFY(panel.findChild<QLineEdit *>(QStringLiteral("robotToken"))->text().isEmpty());
}

// A token an older version wrote in plain text leaves the file at once; without a keychain it is
// kept for this session only, and the panel says so once.
void TestRobotPanel::aPlainTextTokenLeavesTheSettingsFile()
{
    QSettings().setValue(QStringLiteral("robot/token"), QStringLiteral("old-t0ken"));
    QVERIFY(settingsFileText().contains(QLatin1String("old-t0ken")));
    {
        RobotPanel panel;
        panel.show();
        QVERIFY(!settingsFileText().contains(QLatin1String("old-t0ken")));
        QCOMPARE(panel.findChild<QLineEdit *>(QStringLiteral("robotToken"))->text(), QStringLiteral("old-t0ken"));
        auto *note = panel.findChild<QLabel *>(QStringLiteral("robotTokenNote"));
        QTRY_VERIFY(note->isVisible());
        QVERIFY2(note->text().contains(QLatin1String("no longer stored there")), qPrintable(note->text()));
        panel.logView()->flush();
        QVERIFY(panel.logView()->toPlainText().contains(QLatin1String("no longer stored there")));
        emit panel.findChild<QLineEdit *>(QStringLiteral("robotUrl"))->editingFinished(); // a save
        QVERIFY(!settingsFileText().contains(QLatin1String("old-t0ken")));
    }
    RobotPanel again; // said once: nothing is left to move
    QTest::qWait(50);
    QVERIFY(!again.findChild<QLabel *>(QStringLiteral("robotTokenNote"))->isVisibleTo(&again));
    QVERIFY(again.findChild<QLineEdit *>(QStringLiteral("robotToken"))->text().isEmpty());
}

void TestRobotPanel::dockInstalled()
{
    // In a window with a View menu: the dock, its toggle in the menu, the robot on the floor, and
    // the preview's query in the panel once the background planner has planned it.
    doc::EditorDocument document(doc::documentFor(defaultHome()));
    FloorScene scene(&document);
    PreviewController preview(&document);
    QMainWindow window;
    HomeSession session(&document, &window);
    QMenu *view = window.menuBar()->addMenu(QStringLiteral("&View"));
    QDockWidget *dock = installRobotDock(window, scene, preview, session);
    QVERIFY(dock);
    QCOMPARE(dock->objectName(), QStringLiteral("RobotDock"));
    QVERIFY(view->actions().contains(dock->toggleViewAction()));
    const QList<QGraphicsItem *> items = scene.items();
    QCOMPARE(std::count_if(items.begin(), items.end(), [](QGraphicsItem *i) { return dynamic_cast<RobotPoseItem *>(i) != nullptr; }), 1);
    auto *panel = dock->findChild<RobotPanel *>();
    QVERIFY(panel);
    Query q = query({"r13"}, 14 * kHour, 30);
    preview.setQuery(q);
    QTRY_VERIFY_WITH_TIMEOUT(preview.current() && preview.current()->hasPlan() && preview.current()->query.find == q.find, 80000);
    QTRY_VERIFY_WITH_TIMEOUT(panel->findChild<QLabel *>(QStringLiteral("robotQuery"))->text().contains(QStringLiteral("14:30")), 20000); // in the locale's time format
    QVERIFY(panel->findChild<QPushButton *>(QStringLiteral("robotDispatch"))->isEnabled());
}

void TestRobotPanel::aLiveRobotTakesTheFloorFromASimulation_data()
{
    QTest::addColumn<QString>("language");
    QTest::newRow("en") << QStringLiteral("en");
    QTest::newRow("de") << QStringLiteral("de");
}

// Issue 29, item 4: a finished simulation was left drawn over the live robot (two "Robot" labels),
// and the robot's replanned path, purple, was not in the legend.
void TestRobotPanel::aLiveRobotTakesTheFloorFromASimulation()
{
    QFETCH(QString, language);
    QCOMPARE(test::useLanguage(language), language);
    const quint16 port = freePort();
    RobotSimServer sim(defaultHome());
    QVERIFY(sim.start(simOptions(port, 20)));
    MainWindow window;
    window.setInteractive(false);
    window.resize(1366, 768);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    window.document()->reset(doc::documentFor(defaultHome()));
    window.fitToFloor();
    window.preview()->setQuery(query({"r24", "r23", "r17"}, 14 * kHour, 45));
    QTRY_VERIFY_WITH_TIMEOUT(window.preview()->current() && window.preview()->current()->hasPlan(), 80000);

    auto *simulation = window.findChild<SimulationPanel *>();
    QVERIFY(simulation && simulation->overlay());
    simulation->runSimulation();
    QTRY_VERIFY_WITH_TIMEOUT(simulation->currentRun() != nullptr, 30000);
    QVERIFY(simulation->overlay()->isVisible());

    auto *panel = window.findChild<RobotPanel *>();
    QVERIFY(panel);
    panel->setLinkTimings(fastLink());
    panel->findChild<QLineEdit *>(QStringLiteral("robotUrl"))->setText(QStringLiteral("ws://127.0.0.1:%1").arg(port));
    QTest::mouseClick(panel->findChild<QPushButton *>(QStringLiteral("robotConnect")), Qt::LeftButton);
    QTRY_COMPARE_WITH_TIMEOUT(panel->light(), Light::Ready, 20000);
    QVERIFY2(!simulation->overlay()->isVisible(), "the simulation is still drawn beside the live robot");
    QVERIFY(!window.previewOverlay()->isSimulationShown());
    HeatLegend *legend = window.previewOverlay()->legend();
    QVERIFY(!legend->isRobotPathShown());

    QPushButton *dispatch = panel->findChild<QPushButton *>(QStringLiteral("robotDispatch"));
    QTRY_VERIFY_WITH_TIMEOUT(dispatch->isEnabled(), 20000);
    QTest::mouseClick(dispatch, Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(legend->isRobotPathShown(), 20000);
    const QString entry = QCoreApplication::translate("musb::ui::HeatLegend", "robot's plan, replanned after each find");
    QVERIFY2(legend->pathEntries().contains(entry), qPrintable(legend->pathEntries().join(QStringLiteral(" / "))));
    // shown beside the colour scale, or under it on a narrow canvas, never cut off
    QVERIFY(legend->width() < legend->sizeHint().width() ? legend->pathBelow(legend->width()) : !legend->pathBelow(legend->width()));
    QTRY_VERIFY(legend->height() >= legend->heightForWidth(legend->width()));
    QTest::qWait(200);
    QVERIFY(window.grab().save(shotsDir() + QStringLiteral("/robot-legend-%1-1366x768.png").arg(language)));
    // Playing the simulation again brings it back.
    simulation->setPlaying(true);
    QVERIFY(simulation->overlay()->isVisible());
    simulation->setPlaying(false);
    panel->cancelSearch();
    Language::setChosen(QStringLiteral("en")); // any test after this one reads English
    Language::install(*qApp);
    Language::setChosen(QString());
}

QTEST_MAIN(TestRobotPanel)
#include "tst_robotpanel.moc"
