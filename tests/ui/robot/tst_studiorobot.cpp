// The studio keeps what the robot sees in the open home's own database. A home opened from a
// shared PostgreSQL database, searched for by `musb robot-sim`: its detections and plans are in
// PostgreSQL, and none of them in the studio's local SQLite file, although that file holds a home
// of the same name (where the robot panel used to write them).
//
// Registered as tst_studiorobot_postgresql: skipped (exit code 77) without MUSB_TEST_PG_URL,
// failed with the reason when it is set but the server cannot be reached.

#include "robottesthelpers.h"
#include "../../store/storetestsupport.h"
#include "../../command/musbprocess.h"

#include "document/homelocation.h"
#include "homesession.h"
#include "mainwindow.h"
#include "preview/daysightings.h"
#include "preview/previewcontroller.h"
#include "robot/robotpanel.h"
#include "robotlink/searchsession.h"
#include "store/homeloader.h"
#include "store/store.h"

#include <QApplication>
#include <QFileInfo>
#include <QHostAddress>
#include <QLineEdit>
#include <QProcess>
#include <QPushButton>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTcpSocket>
#include <QTest>

#include <algorithm>
#include <cstdio>

using namespace musb;
using namespace musb::test;
using musb::ui::HomeSession;
using musb::ui::MainWindow;
using musb::ui::RobotPanel;

class TestStudioRobot : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setOrganizationName(QStringLiteral("musb-tests"));
        QCoreApplication::setApplicationName(QStringLiteral("tst_studiorobot"));
    }

    void detectionsAndPlansGoToTheHomesOwnDatabase()
    {
        storetest::PgServer pg;
        STORETEST_REQUIRE_POSTGRES(pg);

        // The shared database, with the default home in it.
        const QString url = pg.freshDatabase();
        const doc::HomeDocument document = doc::documentFor(defaultHome());
        const QString homeName = QString::fromStdString(document.home.name);
        {
            store::OpenOptions open;
            open.create = true;
            store::Store db(url, open);
            db.setRetentionDays(36500); // the test's fixed date would be purged as personal data otherwise
            db.importHome(document);
        }
        // The studio's own database holds a home of the same name.
        {
            const auto local = store::Store::openDefault(doc::defaultHomeFile());
            QVERIFY(local->hasHome(homeName));
            local->setRetentionDays(36500);
        }

        MainWindow window;
        window.setInteractive(false);
        window.resize(1400, 900);
        window.show();
        QVERIFY(window.session()->openDatabase(url, QString()));
        const HomeSession::Origin origin = window.session()->origin();
        QCOMPARE(origin.kind, HomeSession::Origin::Kind::Database);
        QVERIFY(!origin.local);
        QVERIFY(origin.location.startsWith(QStringLiteral("postgresql://")));
        QVERIFY2(!origin.location.contains(QUrl(url).password()), "the password is shown nowhere");
        QCOMPARE(origin.home, homeName);

        // `musb robot-sim` on the same home and day.
        const quint16 port = freePort();
        QProcess sim;
        sim.setProcessChannelMode(QProcess::ForwardedErrorChannel);
        sim.start(musbtest::musbBinary(), {QStringLiteral("robot-sim"), musbtest::defaultHome(), QStringLiteral("--listen"),
                                           QStringLiteral("127.0.0.1:%1").arg(port), QStringLiteral("--speedup"),
                                           QStringLiteral("120"), QStringLiteral("--seed"), QStringLiteral("7"),
                                           QStringLiteral("--date"), QString::fromStdString(testDate().toString())});
        QVERIFY(sim.waitForStarted(10000));
        // Serving once its port takes a connection.
        const auto serving = [port] {
            QTcpSocket probe;
            probe.connectToHost(QHostAddress::LocalHost, port);
            return probe.waitForConnected(200);
        };
        QTRY_VERIFY_WITH_TIMEOUT(serving() || sim.state() != QProcess::Running, 20000);
        QCOMPARE(sim.state(), QProcess::Running);

        // The preview plans the query; the robot panel dispatches it.
        auto *panel = window.findChild<RobotPanel *>();
        QVERIFY(panel);
        panel->setLinkTimings(fastLink());
        panel->findChild<QLineEdit *>(QStringLiteral("robotUrl"))->setText(QStringLiteral("ws://127.0.0.1:%1").arg(port));
        const Query q = query({"r24", "r23", "r17"}, 14 * kHour, 45);
        window.preview()->setQuery(q);
        QTRY_VERIFY_WITH_TIMEOUT(window.preview()->current() && window.preview()->current()->hasPlan()
                                     && window.preview()->current()->query.find == q.find,
                                 80000);
        QSignalSpy finished(panel, &RobotPanel::searchFinished);
        QPushButton *dispatch = panel->findChild<QPushButton *>(QStringLiteral("robotDispatch"));
        QTRY_VERIFY_WITH_TIMEOUT(dispatch->isEnabled(), 20000);
        QTest::mouseClick(dispatch, Qt::LeftButton);
        QVERIFY(panel->session() && panel->session()->isActive());

        // Staff see r17 in the garden (SPEC §15): the running search takes it and seeks the two
        // others; the sighting undone, she is sought again.
        auto *sightings = window.findChild<ui::DaySightings *>();
        QVERIFY(sightings);
        const auto sought = [&] {
            const std::vector<std::string> ids = panel->session()->report().notFound;
            return std::find(ids.begin(), ids.end(), "r17") != ids.end();
        };
        QVERIFY(sought());
        QVERIFY(sightings->record({"r17", "garden", 14 * kHour, DetectionSource::Staff}));
        QVERIFY(!sought());
        sightings->undoStack()->undo();
        QVERIFY(sought());
        QCOMPARE(panel->session()->plan()->query.find.back(), std::string("r17")); // last, as asked

        QTRY_VERIFY_WITH_TIMEOUT(!finished.isEmpty(), 360000);
        const auto report = finished.at(0).at(0).value<robot::SearchSession::Report>();
        QVERIFY2(!report.found.empty(), qPrintable(report.reason));

        // PostgreSQL has the detections and every plan sent.
        {
            store::Store db(url);
            QVERIFY(keepsEveryFind(db.detections(homeName, testDate()), panel->session()->detections(), report));
            QTRY_COMPARE_WITH_TIMEOUT(int(db.plans(homeName).size()), report.plans, 8000);
            // And the regions the robot searched, for the night to learn from (SPEC §15).
            QTRY_VERIFY_WITH_TIMEOUT(!db.searches(homeName, testDate()).empty(), 8000);
        }
        // The local file has none of them.
        {
            const QString local = store::HomeLoader::defaultDatabase();
            QVERIFY(QFileInfo::exists(local));
            store::Store db(local);
            QVERIFY(db.detections(homeName, testDate()).empty());
            QVERIFY(db.plans(homeName).empty());
        }
        sim.terminate();
        QVERIFY(sim.waitForFinished(10000));
    }
};

// As STORETEST_MAIN, with a QApplication: 77 (skipped) without a server, 1 with one that fails.
int main(int argc, char *argv[])
{
    QApplication app(argc, argv);
    const QString why = storetest::PgServer().unavailable();
    if (!why.isEmpty()) {
        std::fprintf(stderr, "%s: the PostgreSQL test: %s\n", storetest::PgServer::configured() ? "FAIL" : "SKIP", qPrintable(why));
        return storetest::PgServer::configured() ? 1 : 77;
    }
    TestStudioRobot test;
    return QTest::qExec(&test, argc, argv);
}

#include "tst_studiorobot.moc"
