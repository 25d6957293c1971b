// Eq. 7–9: the own room as a class of its own, normalisation over the classes present.

#include "../plannertesthomes.h"

#include "planning/environmentprior.h"
#include "model/floor.h"

#include <QTest>

using namespace musb;

class TestEnvironmentPrior : public QObject
{
    Q_OBJECT

private slots:
    void ownRoomAndOtherPrivateRooms();
    void noOtherPrivateRooms();
    void roomNotARegion();
    void classWithoutRegionsIsAbsent();
    void zeroWeightsGiveUniform();
};

namespace {

// r0, r1 common; r2 corridor; r3, r4, r5 private; r6 dining. Weights (standard classes): common 0.35,
// corridor 0.05, private 0.05, dining 0.15, own room 0.4.
Home sevenRooms()
{
    Home h = test::rowHome({"common", "common", "corridor", "private", "private", "private", "dining"});
    h.residents.push_back(test::resident("p", "r3"));
    return h;
}

void expect(const Eigen::Map<const RowVector> &got, const std::vector<double> &expected)
{
    QCOMPARE(static_cast<size_t>(got.size()), expected.size());
    for (size_t r = 0; r < expected.size(); ++r)
        QVERIFY2(std::abs(got[static_cast<Eigen::Index>(r)] - expected[r]) < 1e-15,
                 qPrintable(QString("region %1: %2 instead of %3").arg(r).arg(got[static_cast<Eigen::Index>(r)]).arg(expected[r])));
    QVERIFY(std::abs(got.sum() - 1) < 1e-12);
}

} // namespace

void TestEnvironmentPrior::ownRoomAndOtherPrivateRooms()
{
    const Home h = sevenRooms();
    const Floor floor(h);
    const EnvironmentPrior prior(h, floor);
    // All five classes present, weights sum to 1: own 0.4; other private 0.05 over 2; common 0.35
    // over 2; corridor 0.05; dining 0.15.
    expect(prior.distribution(0), {0.175, 0.175, 0.05, 0.4, 0.025, 0.025, 0.15});
}

void TestEnvironmentPrior::noOtherPrivateRooms()
{
    Home h = test::rowHome({"common", "corridor", "private", "dining"});
    h.residents.push_back(test::resident("p", "r2"));
    const Floor floor(h);
    const EnvironmentPrior prior(h, floor);
    // C'_private is empty, so absent: normalise 0.35 + 0.05 + 0.4 + 0.15 = 0.95.
    expect(prior.distribution(0), {0.35 / 0.95, 0.05 / 0.95, 0.4 / 0.95, 0.15 / 0.95});
}

void TestEnvironmentPrior::roomNotARegion()
{
    Home h = sevenRooms();
    h.residents[0].room = "elsewhere";
    const Floor floor(h);
    const EnvironmentPrior prior(h, floor);
    // No own room: the private class keeps its 3 rooms; 0.35 + 0.05 + 0.05 + 0.15 = 0.6.
    const double p = 0.05 / 0.6 / 3;
    expect(prior.distribution(0), {0.35 / 0.6 / 2, 0.35 / 0.6 / 2, 0.05 / 0.6, p, p, p, 0.15 / 0.6});
}

void TestEnvironmentPrior::classWithoutRegionsIsAbsent()
{
    Home h = sevenRooms();
    h.classes.push_back({"garden", "Garden", 0.5, false, {}}); // no region of this class
    const Floor floor(h);
    const EnvironmentPrior prior(h, floor);
    expect(prior.distribution(0), {0.175, 0.175, 0.05, 0.4, 0.025, 0.025, 0.15});
}

void TestEnvironmentPrior::zeroWeightsGiveUniform()
{
    Home h = test::rowHome({"common", "common"});
    h.classes[0].spareTimeWeight = 0;
    h.residents.push_back(test::resident("p", "nowhere"));
    const Floor floor(h);
    const EnvironmentPrior prior(h, floor);
    expect(prior.distribution(0), {0.5, 0.5});
    QCOMPARE(prior.variance(0), 0.0);
}

QTEST_GUILESS_MAIN(TestEnvironmentPrior)
#include "tst_environmentprior.moc"
