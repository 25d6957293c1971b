// Eq. 1–2: the reach sets, p_m with the 1e-9 rule, and the O(E) appointment propagation.

#include "../plannertesthomes.h"

#include "model/floor.h"
#include "planning/motionmodel.h"

#include <QTest>

#include <random>

using namespace musb;

class TestMotionModel : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void distances();
    void probability_data();
    void probability();
    void speedTimesDuration();
    void reachIsNearestFirst();
    void unreachableNeverEntered();
    void levels();
    void columnSumsByHand();
    void appointmentPropagationMatchesGeneral_data();
    void appointmentPropagationMatchesGeneral();
    void singleRegion();

private:
    // Three 4 × 3 m rooms in a row: d(r0, r1) = 4, d(r0, r2) = 8 (rep to door midpoint to rep).
    Home m_home = test::rowHome({"common", "corridor", "private"});
};

void TestMotionModel::initTestCase()
{
    m_home.residents.push_back(test::resident("a", "r2"));
}

void TestMotionModel::distances()
{
    const Floor floor(m_home);
    QCOMPARE(floor.regionCount(), 3);
    QVERIFY(std::abs(floor.distance(0, 1) - 4) < 1e-12);
    QVERIFY(std::abs(floor.distance(0, 2) - 8) < 1e-12);
}

void TestMotionModel::probability_data()
{
    QTest::addColumn<int>("from");
    QTest::addColumn<int>("to");
    QTest::addColumn<double>("radius");
    QTest::addColumn<double>("expected");
    // Below, at and above d = 4 and d = 8; inside by up to 1e-9 counts (SPEC §5).
    QTest::newRow("self, radius 0") << 0 << 0 << 0.0 << 1.0;
    QTest::newRow("below 4: only itself") << 0 << 1 << 3.99 << 0.0;
    QTest::newRow("below 4: itself") << 0 << 0 << 3.99 << 1.0;
    QTest::newRow("4 - 2e-9 is outside") << 0 << 1 << 4 - 2e-9 << 0.0;
    QTest::newRow("4 - 0.5e-9 is inside") << 0 << 1 << 4 - 0.5e-9 << 0.5;
    QTest::newRow("exactly 4") << 0 << 1 << 4.0 << 0.5;
    QTest::newRow("exactly 4, self") << 0 << 0 << 4.0 << 0.5;
    QTest::newRow("exactly 4, beyond") << 0 << 2 << 4.0 << 0.0;
    QTest::newRow("middle at 4 reaches both") << 1 << 2 << 4.0 << 1.0 / 3;
    QTest::newRow("middle at 4, self") << 1 << 1 << 4.0 << 1.0 / 3;
    QTest::newRow("just below 8") << 0 << 2 << 7.9 << 0.0;
    QTest::newRow("8 - 0.5e-9") << 0 << 2 << 8 - 0.5e-9 << 1.0 / 3;
    QTest::newRow("above 8") << 2 << 0 << 100.0 << 1.0 / 3;
}

void TestMotionModel::probability()
{
    QFETCH(int, from);
    QFETCH(int, to);
    QFETCH(double, radius);
    QFETCH(double, expected);
    const Floor floor(m_home);
    const MotionModel motion(floor);
    QVERIFY2(std::abs(motion.probability(from, to, radius) - expected) < 1e-15,
             qPrintable(QString::number(motion.probability(from, to, radius), 'g', 17)));
    RowVector row(3);
    motion.row(from, radius, row);
    QVERIFY(std::abs(row[to] - expected) < 1e-15);
    QVERIFY(std::abs(row.sum() - 1) < 1e-15);
}

void TestMotionModel::speedTimesDuration()
{
    const Floor floor(m_home);
    const MotionModel motion(floor);
    // v_p·Δt = 0.15 m/s × 26.666… s = 4 m up to rounding: the tolerance keeps r1 inside.
    QCOMPARE(motion.probability(0, 1, 0.15, 80.0 / 3), 0.5);
    QCOMPARE(motion.probability(0, 1, 0.15, 26.0), 0.0);
}

void TestMotionModel::reachIsNearestFirst()
{
    const Floor floor(m_home);
    const MotionModel motion(floor);
    const auto order = motion.byDistance(2);
    QCOMPARE(order.size(), size_t(3));
    QCOMPARE(order[0], 2);
    QCOMPARE(order[1], 1);
    QCOMPARE(order[2], 0);
    QCOMPARE(motion.reachCount(2, 5), 2);
    QCOMPARE(motion.reach(2, 5).back(), 1);
}

void TestMotionModel::unreachableNeverEntered()
{
    Home home = m_home;
    home.regions.push_back(test::room("island", "common", 20, 0, 24, 3)); // no doorway
    const Floor floor(home);
    const MotionModel motion(floor);
    QCOMPARE(motion.probability(3, 3, 1e6), 1.0);
    QCOMPARE(motion.probability(0, 3, 1e6), 0.0);
    QCOMPARE(motion.reachCount(0, 1e6), 3);
    RowVector row(4);
    motion.row(0, 1e6, row);
    QVERIFY(std::abs(row[0] - 1.0 / 3) < 1e-15 && row[3] == 0);
}

void TestMotionModel::levels()
{
    const Floor floor(m_home);
    const MotionModel motion(floor);
    // Distinct distances 0, 4, 8.
    QCOMPARE(motion.levelCount(), 3);
    QCOMPARE(motion.level(0), 1);
    QCOMPARE(motion.level(3.9), 1);
    QCOMPARE(motion.level(4 - 0.5e-9), 2);
    QCOMPARE(motion.level(7.9), 2);
    QCOMPARE(motion.level(8), 3);
    QCOMPARE(motion.level(1e9), 3);
}

void TestMotionModel::columnSumsByHand()
{
    const Floor floor(m_home);
    const MotionModel motion(floor);
    // Radius 4: n(r0) = 2, n(r1) = 3, n(r2) = 2; c(R) = Σ_R' [R ∈ R^r(R')]/n(R').
    const RowVector &c = motion.columnSums(motion.level(4));
    QVERIFY(std::abs(c[0] - (0.5 + 1.0 / 3)) < 1e-15);
    QVERIFY(std::abs(c[1] - (0.5 + 1.0 / 3 + 0.5)) < 1e-15);
    QVERIFY(std::abs(c[2] - (0.5 + 1.0 / 3)) < 1e-15);
    const RowVector &saturated = motion.columnSums(motion.level(50));
    QVERIFY((saturated.array() - 1).abs().maxCoeff() < 1e-15);
    QCOMPARE(&motion.columnSums(motion.level(4)), &c); // cached
}

void TestMotionModel::appointmentPropagationMatchesGeneral_data()
{
    QTest::addColumn<double>("radius");
    QTest::addColumn<int>("at");
    for (double r : {0.0, 3.0, 4.0, 5.5, 8.0, 13.0, 30.0, 1000.0})
        for (int at : {0, 3, 7})
            QTest::addRow("r=%g at=%d", r, at) << r << at;
}

void TestMotionModel::appointmentPropagationMatchesGeneral()
{
    QFETCH(double, radius);
    QFETCH(int, at);
    const Home home = test::corridorHome(3, 0);
    const Floor floor(home);
    const MotionModel motion(floor);
    const int e = floor.regionCount();
    const Real pA = 0.9;
    RowVector appointment = RowVector::Constant(e, (1 - pA) / (e - 1));
    appointment[at] = pA;
    RowVector general(e);
    motion.propagate(appointment, radius, general);
    RowVector fast = RowVector::Zero(e);
    motion.addPropagatedAppointment(at, pA, radius, 1.0, fast);
    QVERIFY((general - fast).cwiseAbs().maxCoeff() < 1e-14);
    QVERIFY(std::abs(fast.sum() - 1) < 1e-12);
    // The propagation of a distribution is a distribution.
    std::mt19937 rng(static_cast<unsigned>(at * 31 + radius));
    std::uniform_real_distribution<double> u(0, 1);
    RowVector random(e);
    for (int i = 0; i < e; ++i)
        random[i] = u(rng);
    random /= random.sum();
    motion.propagate(random, radius, general);
    QVERIFY(std::abs(general.sum() - 1) < 1e-12);
    QVERIFY(general.minCoeff() >= 0);
}

void TestMotionModel::singleRegion()
{
    Home home = test::rowHome({"common"});
    const Floor floor(home);
    const MotionModel motion(floor);
    RowVector out = RowVector::Zero(1);
    motion.addPropagatedAppointment(0, 0.9, 10, 1.0, out);
    QCOMPARE(out[0], 1.0);
    QCOMPARE(motion.probability(0, 0, 0), 1.0);
}

QTEST_GUILESS_MAIN(TestMotionModel)
#include "tst_motionmodel.moc"
