// Eq. 15–16 and SPEC §6: columns share exactly 1, rows get H/P where feasible and the least-squares
// totals otherwise, π = 0 where nobody is available, mean times follow the query order.

#include "planning/priorityfunction.h"

#include <QTest>

#include <chrono>

using namespace musb;

class TestPriorityFunction : public QObject
{
    Q_OBJECT

private slots:
    void allAvailable_data();
    void allAvailable();
    void nobodyAvailable();
    void orderAroundGaps();
    void infeasibleIsLeastSquares_data();
    void infeasibleIsLeastSquares();
    void singleResident();
    void speed();
};

namespace {

void checkColumns(const Matrix &beta, const Matrix &pi)
{
    for (int i = 0; i < beta.cols(); ++i) {
        const double sum = pi.col(i).cwiseProduct(beta.col(i)).sum();
        if (beta.col(i).sum() == 0)
            QVERIFY2(pi.col(i).cwiseAbs().maxCoeff() == 0, qPrintable(QString("step %1 not all 0").arg(i)));
        else
            QVERIFY2(std::abs(sum - 1) < 1e-9, qPrintable(QString("Eq. 15 at step %1: %2").arg(i).arg(sum, 0, 'g', 17)));
    }
    QVERIFY(pi.minCoeff() >= 0 && pi.maxCoeff() <= 1);
}

std::vector<double> meanTimes(const Matrix &beta, const Matrix &pi)
{
    std::vector<double> means;
    for (int p = 0; p < pi.rows(); ++p) {
        double weight = 0, moment = 0;
        for (int i = 0; i < pi.cols(); ++i) {
            weight += pi(p, i) * beta(p, i);
            moment += i * pi(p, i) * beta(p, i);
        }
        means.push_back(moment / weight);
    }
    return means;
}

} // namespace

void TestPriorityFunction::allAvailable_data()
{
    QTest::addColumn<int>("residents");
    QTest::addColumn<int>("steps");
    QTest::newRow("4 × 60") << 4 << 60;
    QTest::newRow("3 × 31") << 3 << 31;
    QTest::newRow("15 × 720") << 15 << 720;
    QTest::newRow("7 × 5: fewer steps than twice the residents") << 7 << 5;
}

void TestPriorityFunction::allAvailable()
{
    QFETCH(int, residents);
    QFETCH(int, steps);
    const Matrix beta = Matrix::Ones(residents, steps);
    PriorityFunction f;
    Matrix pi;
    f.compute(beta, pi);
    checkColumns(beta, pi);
    QVERIFY(f.feasible());
    const double target = double(steps) / residents; // Eq. 16: (t_max − t0)/|P_q| in steps
    for (int p = 0; p < residents; ++p) {
        QCOMPARE(f.rowTargets()[p], target);
        QVERIFY2(std::abs(pi.row(p).sum() - target) < 1e-6, qPrintable(QString::number(pi.row(p).sum() - target)));
    }
    QVERIFY(pi.minCoeff() > 0); // everyone available everywhere: π > 0 everywhere
    const auto means = meanTimes(beta, pi);
    for (int p = 1; p < residents; ++p)
        QVERIFY2(means[static_cast<size_t>(p)] > means[static_cast<size_t>(p) - 1], "mean times follow the order");
}

void TestPriorityFunction::nobodyAvailable()
{
    // Steps 10–19 nobody; the rest everybody (3 residents, 30 steps): rows get 20/3 each.
    Matrix beta = Matrix::Ones(3, 30);
    beta.middleCols(10, 10).setZero();
    PriorityFunction f;
    Matrix pi;
    f.compute(beta, pi);
    checkColumns(beta, pi);
    QVERIFY(pi.middleCols(10, 10).cwiseAbs().maxCoeff() == 0);
    QVERIFY(!f.feasible());
    for (int p = 0; p < 3; ++p)
        QVERIFY(std::abs(pi.row(p).sum() - 20.0 / 3) < 1e-6);
}

void TestPriorityFunction::orderAroundGaps()
{
    // Resident 1 busy in the middle, resident 2 busy early: totals still feasible (H/P each).
    Matrix beta = Matrix::Ones(3, 90);
    beta.block(1, 35, 1, 20).setZero();
    beta.block(2, 0, 1, 10).setZero();
    PriorityFunction f;
    Matrix pi;
    f.compute(beta, pi);
    checkColumns(beta, pi);
    QVERIFY(f.feasible());
    for (int p = 0; p < 3; ++p)
        QVERIFY(std::abs(pi.row(p).cwiseProduct(beta.row(p)).sum() - 30) < 1e-6);
    const auto means = meanTimes(beta, pi);
    QVERIFY(means[0] < means[1] && means[1] < means[2]);
    for (int p = 0; p < 3; ++p)
        for (int i = 0; i < 90; ++i)
            if (beta(p, i) == 1)
                QVERIFY(pi(p, i) > 0);
            else
                QCOMPARE(pi(p, i), 0.0);
}

void TestPriorityFunction::infeasibleIsLeastSquares_data()
{
    QTest::addColumn<int>("availableSteps");
    QTest::addColumn<QList<double>>("rows");
    // Resident 0 available for only the first n of 30 steps, the two others always. The closest
    // totals to 10 each: resident 0 gets all its n steps, the others split the rest.
    QTest::newRow("3 steps") << 3 << QList<double>{3, 13.5, 13.5};
    QTest::newRow("1 step") << 1 << QList<double>{1, 14.5, 14.5};
    QTest::newRow("9 steps") << 9 << QList<double>{9, 10.5, 10.5};
    QTest::newRow("10 steps: just feasible") << 10 << QList<double>{10, 10, 10};
}

void TestPriorityFunction::infeasibleIsLeastSquares()
{
    QFETCH(int, availableSteps);
    QFETCH(QList<double>, rows);
    Matrix beta = Matrix::Ones(3, 30);
    beta.block(0, availableSteps, 1, 30 - availableSteps).setZero();
    PriorityFunction f;
    Matrix pi;
    f.compute(beta, pi);
    checkColumns(beta, pi);
    QCOMPARE(f.feasible(), availableSteps >= 10);
    for (int p = 0; p < 3; ++p) {
        QVERIFY(std::abs(f.rowTargets()[p] - rows[p]) < 1e-12);
        const double got = pi.row(p).cwiseProduct(beta.row(p)).sum();
        QVERIFY2(std::abs(got - rows[p]) < 1e-6, qPrintable(QString("row %1: %2").arg(p).arg(got, 0, 'g', 12)));
    }
    QVERIFY(f.rounds() < PriorityFunction::kMaxRounds);
}

void TestPriorityFunction::singleResident()
{
    Matrix beta = Matrix::Ones(1, 12);
    beta(0, 4) = 0;
    PriorityFunction f;
    Matrix pi;
    f.compute(beta, pi);
    checkColumns(beta, pi);
    QCOMPARE(pi(0, 0), 1.0);
    QCOMPARE(pi(0, 4), 0.0);
}

void TestPriorityFunction::speed()
{
    // 15 residents × 720 steps with a few appointments: the per-query cost (SPEC §6 runs it per plan).
    Matrix beta = Matrix::Ones(15, 720);
    for (int p = 0; p < 15; ++p)
        beta.block(p, (p * 47) % 600, 1, 60 + p * 3).setZero();
    PriorityFunction f;
    Matrix pi;
    std::vector<double> ms;
    for (int run = 0; run < 15; ++run) {
        const auto start = std::chrono::steady_clock::now();
        f.compute(beta, pi);
        ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    }
    std::sort(ms.begin(), ms.end());
    qInfo("priority 15 × 720: median %.3f ms, %d Sinkhorn rounds, feasible %d", ms[ms.size() / 2], f.rounds(),
          int(f.feasible()));
    checkColumns(beta, pi);
    for (int p = 0; p < 15; ++p)
        QVERIFY(std::abs(pi.row(p).cwiseProduct(beta.row(p)).sum() - f.rowTargets()[p]) < 1e-6);
}

QTEST_GUILESS_MAIN(TestPriorityFunction)
#include "tst_priorityfunction.moc"
