// Fig. 4 / Eq. 13–14: states, actions, successors, region(α), attractivities.

#include "../plannertesthomes.h"

#include "model/floor.h"
#include "planning/transitionsystem.h"

#include <QTest>

using namespace musb;
using Kind = TransitionSystem::StateKind;

class TestTransitionSystem : public QObject
{
    Q_OBJECT

private slots:
    void threeSmallRooms();
    void longDrivesWithCrossing();
    void closedDoorHasNoDrive();
    void everyStateReachesAnIdleState();
};

// 4 × 3 m rooms: T^s = ⌈12/10⌉ = 2, len = 4 m → T^d = ⌈4/0.6/10⌉ = 1, T^{d,cross} = 0.
void TestTransitionSystem::threeSmallRooms()
{
    const Home home = test::rowHome({"common", "corridor", "private"});
    const Floor floor(home);
    const TransitionSystem ts(floor, home.params);
    // s'_0..2, then search_k^0 per region (T^s − 1 = 1), no drive states.
    QCOMPARE(ts.stateCount(), 6);
    QCOMPARE(ts.state(3).kind, Kind::Searching);
    QCOMPARE(ts.state(3).region, 0);
    // s'_0: rest, search^0, drive 0→1; s'_1: rest, search^0, drives to 0 and 2 (id order).
    QCOMPARE(ts.actionsOf(0).size(), size_t(3));
    QCOMPARE(ts.actionsOf(1).size(), size_t(4));
    const auto a1 = ts.actionsOf(1);
    QCOMPARE(a1[0].kind, ActionKind::Rest);
    QCOMPARE(a1[0].successor, 1);
    QVERIFY(std::abs(a1[0].attractivity - 0.7 / 12) < 1e-15);
    QCOMPARE(a1[1].kind, ActionKind::Search);
    QCOMPARE(a1[1].phase, 0);
    QCOMPARE(a1[1].length, 2);
    QVERIFY(a1[1].startsSearch);
    QCOMPARE(ts.state(a1[1].successor).kind, Kind::Searching);
    QVERIFY(std::abs(a1[1].attractivity - 1.0 / 12) < 1e-15);
    QCOMPARE(a1[2].kind, ActionKind::Drive);
    QCOMPARE(a1[2].to, 0);
    QCOMPARE(a1[2].region, 0); // T^{d,cross} = 0: in the target at once
    QVERIFY(a1[2].entersRegion && a1[2].barrable);
    QCOMPARE(a1[2].successor, 0); // T^d = 1: straight to s'_0
    QVERIFY(std::abs(a1[2].attractivity - 0.9 / 12) < 1e-15);
    QCOMPARE(a1[3].to, 2);
    // search_1^0 → search_1^1 (the last) → s'_1.
    const auto cont = ts.actionsOf(a1[1].successor);
    QCOMPARE(cont.size(), size_t(1));
    QCOMPARE(cont[0].phase, 1);
    QVERIFY(!cont[0].startsSearch);
    QCOMPARE(cont[0].successor, 1);
}

// Rooms 14 × 3 m: T^s = ⌈42/10⌉ = 5; len = 14 m → T^d = ⌈23.3/10⌉ = 3, cross = 7 m → ⌊11.67/10⌋ = 1.
void TestTransitionSystem::longDrivesWithCrossing()
{
    const Home home = test::rowHome({"common", "corridor"}, 14, 3);
    const Floor floor(home);
    const TransitionSystem ts(floor, home.params);
    QCOMPARE(floor.drives(0)[0].steps, 3);
    QCOMPARE(floor.drives(0)[0].crossSteps, 1);
    // 2 idle + 2 × 4 search states + 2 × 2 drive states.
    QCOMPARE(ts.stateCount(), 2 + 8 + 4);
    const TransitionSystem::Action d0 = ts.actionsOf(0)[2];
    QCOMPARE(d0.kind, ActionKind::Drive);
    QCOMPARE(d0.region, 0); // leaving r0
    QVERIFY(!d0.barrable && !d0.entersRegion);
    QCOMPARE(ts.state(d0.successor).kind, Kind::Driving);
    QCOMPARE(ts.state(d0.successor).phase, 0);
    const TransitionSystem::Action d1 = ts.actionsOf(d0.successor)[0];
    QCOMPARE(d1.phase, 1);
    QCOMPARE(d1.region, 1); // phase ≥ T^{d,cross}: in r1
    QVERIFY(d1.barrable && d1.entersRegion);
    QVERIFY(std::abs(d1.attractivity - 0.9 / 42) < 1e-15);
    const TransitionSystem::Action d2 = ts.actionsOf(d1.successor)[0];
    QCOMPARE(d2.phase, 2);
    QVERIFY(!d2.entersRegion);
    QCOMPARE(d2.successor, 1); // s'_1
    // Search: five actions, the last one back to s'_0.
    int s = 0;
    for (int j = 0; j < 5; ++j) {
        const TransitionSystem::Action a = ts.actionsOf(s)[j == 0 ? 1 : 0];
        QCOMPARE(a.kind, ActionKind::Search);
        QCOMPARE(a.phase, j);
        QCOMPARE(a.length, 5);
        s = a.successor;
    }
    QCOMPARE(s, 0);
}

void TestTransitionSystem::closedDoorHasNoDrive()
{
    Home home = test::rowHome({"common", "corridor", "private"});
    home.doorways[1].closed = true;
    const Floor floor(home);
    const TransitionSystem ts(floor, home.params);
    QCOMPARE(ts.actionsOf(2).size(), size_t(2)); // rest and search only
    QCOMPARE(ts.actionsOf(1).size(), size_t(3));
}

void TestTransitionSystem::everyStateReachesAnIdleState()
{
    const Home home = test::corridorHome(4, 0);
    const Floor floor(home);
    const TransitionSystem ts(floor, home.params);
    for (int s = 0; s < ts.stateCount(); ++s) {
        if (ts.state(s).kind == Kind::Idle) {
            QCOMPARE(s, ts.state(s).region);
            QCOMPARE(ts.actionsOf(s).size(), 2 + floor.drives(s).size());
            continue;
        }
        int state = s;
        for (int guard = 0; guard < 100 && ts.state(state).kind != Kind::Idle; ++guard) {
            QCOMPARE(ts.actionsOf(state).size(), size_t(1));
            state = ts.actionsOf(state)[0].successor;
        }
        QCOMPARE(ts.state(state).kind, Kind::Idle);
    }
}

QTEST_GUILESS_MAIN(TestTransitionSystem)
#include "tst_transitionsystem.moc"
