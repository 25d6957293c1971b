// Eq. 4: L_lkr right after a detection, long after it, before it, and the newest-one rule.

#include "../plannertesthomes.h"

#include "model/error.h"
#include "model/floor.h"
#include "planning/lastknownlocation.h"
#include "planning/likelihoodcombiner.h"
#include "planning/motionmodel.h"

#include <QTest>

using namespace musb;
using test::hm;

class TestLastKnownLocation : public QObject
{
    Q_OBJECT

private slots:
    void distribution_data();
    void distribution();
    void accumulateMatchesDistribution();
    void newestWinsOnTies();
    void uniformOverTheReachableComponent();
    void detectionsOfOthersAndUnknownRegions();

private:
    // Three 4 × 3 m rooms in a row (neighbours 4 m apart) and an unconnected fourth room.
    Home home() const
    {
        Home h = test::rowHome({"common", "corridor", "private"});
        h.regions.push_back(test::room("island", "common", 20, 0, 24, 3));
        return h;
    }
};

void TestLastKnownLocation::distribution_data()
{
    QTest::addColumn<double>("t");
    QTest::addColumn<QList<double>>("expected");
    // Seen in r1 at 10:00 and in r0 at 10:05, walking 0.1 m/s.
    QTest::newRow("no detection yet: uniform") << double(hm(9, 59)) << QList<double>{0.25, 0.25, 0.25, 0.25};
    QTest::newRow("at the detection") << double(hm(10, 0)) << QList<double>{0, 1, 0, 0};
    QTest::newRow("30 s later: v·Δt = 3 < 4") << double(hm(10, 0, 30)) << QList<double>{0, 1, 0, 0};
    QTest::newRow("39.99 s later") << double(hm(10, 0) + 39.99) << QList<double>{0, 1, 0, 0};
    QTest::newRow("40 s later: both neighbours") << double(hm(10, 0, 40)) << QList<double>{1.0 / 3, 1.0 / 3, 1.0 / 3, 0};
    QTest::newRow("the newer detection") << double(hm(10, 5)) << QList<double>{1, 0, 0, 0};
    QTest::newRow("60 s after the newer") << double(hm(10, 6)) << QList<double>{0.5, 0.5, 0, 0};
    QTest::newRow("long after: the component") << double(hm(15, 0)) << QList<double>{1.0 / 3, 1.0 / 3, 1.0 / 3, 0};
}

void TestLastKnownLocation::distribution()
{
    QFETCH(double, t);
    QFETCH(QList<double>, expected);
    const Home h = home();
    const Floor floor(h);
    const MotionModel motion(floor);
    const std::vector<Detection> seen = {{"p", "r1", double(hm(10, 0))}, {"p", "r0", double(hm(10, 5))}};
    const LastKnownLocation lkr(motion, 0.1, LastKnownLocation::sightingsOf("p", seen, floor));
    RowVector got(4);
    lkr.distribution(t, got);
    for (int r = 0; r < 4; ++r)
        QVERIFY2(std::abs(got[r] - expected[r]) < 1e-15, qPrintable(QString("region %1: %2").arg(r).arg(got[r])));
    QVERIFY(std::abs(lkr.variance(t) - LikelihoodCombiner::variance(got)) < 1e-15);
}

void TestLastKnownLocation::accumulateMatchesDistribution()
{
    const Home h = home();
    const Floor floor(h);
    const MotionModel motion(floor);
    const LastKnownLocation lkr(motion, 0.1, {{double(hm(10, 0)), 2}});
    for (double t : {double(hm(9, 0)), double(hm(10, 0)), double(hm(10, 1)), double(hm(10, 2))}) {
        RowVector expected(4);
        lkr.distribution(t, expected);
        RowVector got = RowVector::Constant(4, 1.0);
        lkr.accumulate(t, 0.5, got);
        QVERIFY(((got.array() - 1) - 0.5 * expected.array()).abs().maxCoeff() < 1e-15);
    }
}

void TestLastKnownLocation::newestWinsOnTies()
{
    const Home h = home();
    const Floor floor(h);
    const MotionModel motion(floor);
    // Listed out of order; two at the same time: the one listed later counts.
    const LastKnownLocation lkr(motion, 0.1, {{double(hm(11, 0)), 1}, {double(hm(10, 0)), 2}, {double(hm(10, 0)), 0}});
    QCOMPARE(lkr.newest(hm(10, 30))->region, 0);
    QCOMPARE(lkr.newest(hm(11, 0))->region, 1);
    QVERIFY(lkr.newest(hm(9, 0)) == nullptr);
}

void TestLastKnownLocation::uniformOverTheReachableComponent()
{
    const Home h = test::corridorHome(4, 0);
    const Floor floor(h);
    const MotionModel motion(floor);
    const RegionIndex seenIn = floor.indexOf("p0a");
    const LastKnownLocation lkr(motion, 0.15, {{0.0, seenIn}});
    RowVector got(floor.regionCount());
    lkr.distribution(hm(12, 0), got);
    QVERIFY((got.array() - 1.0 / floor.regionCount()).abs().maxCoeff() < 1e-15);
    QCOMPARE(lkr.variance(hm(12, 0)), 0.0);
    // Right after: all mass in the room (its nearest neighbour is more than v·Δt away).
    lkr.distribution(5, got);
    QCOMPARE(got[seenIn], 1.0);
    QCOMPARE(got.sum(), 1.0);
}

void TestLastKnownLocation::detectionsOfOthersAndUnknownRegions()
{
    const Home h = home();
    const Floor floor(h);
    const std::vector<Detection> seen = {{"q", "r2", 10}, {"p", "r1", 20}};
    const auto sightings = LastKnownLocation::sightingsOf("p", seen, floor);
    QCOMPARE(sightings.size(), size_t(1));
    QCOMPARE(sightings[0].region, 1);
    QVERIFY_THROWS_EXCEPTION(InputError, LastKnownLocation::sightingsOf("p", {{"p", "nowhere", 1}}, floor));
}

QTEST_GUILESS_MAIN(TestLastKnownLocation)
#include "tst_lastknownlocation.moc"
