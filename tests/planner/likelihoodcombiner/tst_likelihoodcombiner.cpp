// Eq. 10–12: variances, weights (a uniform component weighs 0, no certainty at all → equal
// weights), and every L_k and L a distribution on a realistic home.

#include "../plannertesthomes.h"

#include "planning/likelihoodcombiner.h"
#include "planning/learnedbehaviour.h"
#include "planning/planner.h"

#include <QTest>

using namespace musb;
using test::hm;

class TestLikelihoodCombiner : public QObject
{
    Q_OBJECT

private slots:
    void variance();
    void weights_data();
    void weights();
    void uniformComponentWeighsNothing();
    void allVariancesZeroGiveEqualWeights();
    void combinedByHand();
    void everyComponentIsADistribution();
};

void TestLikelihoodCombiner::variance()
{
    RowVector l(3);
    l << 1, 0, 0;
    // ((⅔)² + 2·(⅓)²)/3 = 2/9.
    QVERIFY(std::abs(LikelihoodCombiner::variance(l) - 2.0 / 9) < 1e-16);
    QVERIFY(std::abs(LikelihoodCombiner::uniformSubsetVariance(1, 3) - 2.0 / 9) < 1e-16);
    RowVector half(4);
    half << 0.5, 0.5, 0, 0;
    QVERIFY(std::abs(LikelihoodCombiner::uniformSubsetVariance(2, 4) - LikelihoodCombiner::variance(half)) < 1e-16);
    QCOMPARE(LikelihoodCombiner::uniformSubsetVariance(4, 4), 0.0);
}

void TestLikelihoodCombiner::weights_data()
{
    QTest::addColumn<QList<double>>("variances");
    QTest::addColumn<QList<double>>("expected");
    QTest::newRow("proportional") << QList<double>{1, 1, 2, 0} << QList<double>{0.25, 0.25, 0.5, 0};
    QTest::newRow("one certain") << QList<double>{0, 0.3, 0, 0} << QList<double>{0, 1, 0, 0};
    QTest::newRow("all zero") << QList<double>{0, 0, 0, 0} << QList<double>{0.25, 0.25, 0.25, 0.25};
    QTest::newRow("below 1e-300") << QList<double>{1e-301, 0, 0, 0} << QList<double>{0.25, 0.25, 0.25, 0.25};
}

void TestLikelihoodCombiner::weights()
{
    QFETCH(QList<double>, variances);
    QFETCH(QList<double>, expected);
    const auto w = LikelihoodCombiner::weights({variances[0], variances[1], variances[2], variances[3]});
    for (int k = 0; k < 4; ++k)
        QVERIFY(std::abs(w[static_cast<size_t>(k)] - expected[k]) < 1e-15);
}

// No appointment, no detection, nothing learned: L_s, L_lkr and L_l are uniform and weigh 0, so L = L_env.
void TestLikelihoodCombiner::uniformComponentWeighsNothing()
{
    Home home = test::rowHome({"common", "corridor", "private", "dining"});
    home.residents.push_back(test::resident("p", "r2"));
    const Precomputation pre(home, *Date::parse("2024-03-05"));
    const ResidentLikelihood l = pre.likelihood(0, hm(14, 0), {});
    QCOMPARE(l.weights[0], 0.0);
    QCOMPARE(l.weights[1], 0.0);
    QCOMPARE(l.weights[2], 0.0);
    QCOMPARE(l.weights[3], 1.0);
    QVERIFY((l.combined - l.environment).cwiseAbs().maxCoeff() < 1e-15);
    QVERIFY(std::abs(l.environment[2] - 0.4 / 0.95) < 1e-15);
}

void TestLikelihoodCombiner::allVariancesZeroGiveEqualWeights()
{
    // One class, the resident's room not a region: L_env is uniform as well.
    Home home = test::rowHome({"common", "common", "common"});
    home.residents.push_back(test::resident("p", "elsewhere"));
    const Precomputation pre(home, *Date::parse("2024-03-05"));
    const ResidentLikelihood l = pre.likelihood(0, hm(14, 0), {});
    for (double w : l.weights)
        QCOMPARE(w, 0.25);
    QVERIFY((l.combined.array() - 1.0 / 3).abs().maxCoeff() < 1e-15);
}

// An appointment (L_s) and a fresh detection (L_lkr) with learned and environment uniform-ish:
// check Eq. 11–12 against the variances worked out by hand.
void TestLikelihoodCombiner::combinedByHand()
{
    Home home = test::rowHome({"common", "common", "common"});
    home.residents.push_back(test::resident("p", "elsewhere", {test::item(hm(14, 0), hm(15, 0), "r0")}));
    const Precomputation pre(home, *Date::parse("2024-03-05"));
    const ResidentLikelihood l = pre.likelihood(0, hm(14, 10), {{"p", "r2", double(hm(14, 10))}});
    // L_s = [0.9, 0.05, 0.05]: Var = ((0.9−⅓)² + 2(0.05−⅓)²)/3; L_lkr = [0, 0, 1]: Var = 2/9.
    const double vs = (std::pow(0.9 - 1.0 / 3, 2) + 2 * std::pow(0.05 - 1.0 / 3, 2)) / 3;
    const double vl = 2.0 / 9;
    const double ws = vs / (vs + vl);
    QVERIFY(std::abs(l.weights[0] - ws) < 1e-15);
    QVERIFY(std::abs(l.weights[1] - (1 - ws)) < 1e-15);
    QVERIFY(std::abs(l.combined[0] - ws * 0.9) < 1e-15);
    QVERIFY(std::abs(l.combined[1] - ws * 0.05) < 1e-15);
    QVERIFY(std::abs(l.combined[2] - (ws * 0.05 + (1 - ws))) < 1e-15);
}

void TestLikelihoodCombiner::everyComponentIsADistribution()
{
    const Home home = test::corridorHome(5, 10); // 20 regions, 10 residents
    LearnedBehaviour learned(20, home.params.learnedSlot);
    learned.update("r03", std::vector<LearnedBehaviour::Observation>{{hm(14, 2), 4}, {hm(14, 3), 7}}, 0.1);
    const Precomputation pre(home, *Date::parse("2024-03-05"), &learned);
    const std::vector<Detection> seen = {{"r01", "c2", double(hm(13, 0))}, {"r03", "b0", double(hm(9, 45))}};
    for (int p = 0; p < static_cast<int>(home.residents.size()); ++p) {
        for (Seconds t = 0; t < kDaySeconds; t += 437) {
            const ResidentLikelihood l = pre.likelihood(p, t, seen);
            for (const Vector *v : {&l.schedule, &l.lastKnown, &l.learned, &l.environment, &l.combined}) {
                QCOMPARE(v->size(), 20);
                QVERIFY2(std::abs(v->sum() - 1) < 1e-9, qPrintable(QString("resident %1 at %2").arg(p).arg(t)));
                QVERIFY(v->minCoeff() >= 0 && v->maxCoeff() <= 1);
            }
            QVERIFY(std::abs(l.weights[0] + l.weights[1] + l.weights[2] + l.weights[3] - 1) < 1e-12);
        }
    }
}

QTEST_GUILESS_MAIN(TestLikelihoodCombiner)
#include "tst_likelihoodcombiner.moc"
