// How fast the studio replans (issue 7 "measure"): a detection of a queried resident arriving at
// the robot panel → the new plan handed to the socket, and the whole loop over loopback: the robot
// publishing the detection → the robot receiving the new plan. Median of repeated runs on the
// default home; prints the figures, asserts only that every replan happened.

#include "robottesthelpers.h"

#include "robot/robotpanel.h"

#include <QLineEdit>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTest>

#include <algorithm>

using namespace musb;
using namespace musb::ui;
using namespace musb::test;

namespace {

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    return v.empty() ? 0 : v[v.size() / 2];
}

} // namespace

class TestRobotPanelBench : public QObject
{
    Q_OBJECT

private slots:
    void replanLatency();
};

void TestRobotPanelBench::replanLatency()
{
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName(QStringLiteral("musb-tests"));
    QCoreApplication::setApplicationName(QStringLiteral("tst_robotpanelbench"));
    QSettings().clear();
    const auto pre = std::make_shared<const Precomputation>(defaultHome(), testDate());
    // Five residents available from 14:30 on, in file order.
    const Seconds t0 = 14.5 * kHour;
    std::vector<std::string> find;
    for (int r = 0; r < int(pre->home().residents.size()) && find.size() < 5; ++r) {
        bool available = !pre->isAbsent(r);
        for (Seconds t = t0; t < t0 + 30 * 60 && available; t += 60)
            available = pre->availability(r, t) > 0.5;
        if (available)
            find.push_back(pre->home().residents[size_t(r)].id);
    }
    QCOMPARE(find.size(), size_t(5));

    const int runs = 7;
    std::vector<double> panelMs, followerMs, loopMs, plannerMs;
    for (int run = 0; run < runs; ++run) {
        const quint16 port = freePort();
        robot::RobotSimServer sim(defaultHome());
        QVERIFY(sim.start(simOptions(port, 1))); // slow: the robot finds nobody by itself
        RobotPanel panel;
        panel.setLinkTimings(fastLink());
        panel.findChild<QLineEdit *>(QStringLiteral("robotUrl"))->setText(QStringLiteral("ws://127.0.0.1:%1").arg(port));
        const SnapshotPtr snap = snapshot(pre, query(find, t0, 60));
        panel.setSnapshotSource([snap] { return snap; });
        QSignalSpy started(&sim, &robot::RobotSimServer::planStarted);
        QVERIFY(panel.dispatchSearch());
        QTRY_COMPARE_WITH_TIMEOUT(started.count(), 1, 40000);
        QElapsedTimer loop;
        for (size_t i = 0; i + 1 < find.size(); ++i) {
            const int before = started.count();
            loop.start();
            sim.server().publish(QLatin1String(robot::topic::detections),
                                 robot::encodeDetection({QString::fromStdString(find[i]), QStringLiteral("tv"), t0 + 60.0 * double(i + 1)}));
            QTRY_COMPARE_WITH_TIMEOUT(started.count(), before + 1, 40000);
            loopMs.push_back(double(loop.nsecsElapsed()) / 1e6);
        }
        const auto &ms = panel.replanLatencies();
        QCOMPARE(ms.size(), find.size() - 1);
        panelMs.insert(panelMs.end(), ms.begin(), ms.end());
        const auto &follower = panel.session()->replanMilliseconds();
        followerMs.insert(followerMs.end(), follower.begin(), follower.end());
        const auto &planner = panel.session()->replanPlannerMilliseconds();
        plannerMs.insert(plannerMs.end(), planner.begin(), planner.end());
        panel.cancelSearch();
    }
    qInfo("studio replanning on the default home, %d runs × %d replans (K = 4…1, 60-minute horizon):", runs, int(find.size()) - 1);
    qInfo("  detection arriving at the panel -> new plan handed to the socket: median %.2f ms (max %.2f)",
          median(panelMs), *std::max_element(panelMs.begin(), panelMs.end()));
    qInfo("    of which the follower's handling: median %.2f ms, and in that the planner: median %.2f ms",
          median(followerMs), median(plannerMs));
    qInfo("  robot publishes the detection -> robot receives the new plan (loopback): median %.2f ms (max %.2f)",
          median(loopMs), *std::max_element(loopMs.begin(), loopMs.end()));
}

QTEST_MAIN(TestRobotPanelBench)
#include "tst_robotpanelbench.moc"
