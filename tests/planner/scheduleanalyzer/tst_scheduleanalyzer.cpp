// Eq. 3: L_s during, between, before and after appointments, on and off the 30 s grid.

#include "../plannertesthomes.h"

#include "model/floor.h"
#include "planning/likelihoodcombiner.h"
#include "planning/motionmodel.h"
#include "planning/scheduleanalyzer.h"

#include <QTest>

using namespace musb;
using test::hm;

Q_DECLARE_METATYPE(musb::RowVector)

namespace {

// Three 4 × 3 m rooms in a row (d = 4 between neighbours, 8 end to end); the resident walks at
// 0.1 m/s, so a neighbour is within reach after 40 s and the far room after 80 s.
// p_a = 0.9, E = 3: an appointment puts 0.9 in its room and 0.05 in the two others.
// Propagated over 60 s (radius 6): from r0 → {r0, r1} (½ each), r1 → all (⅓), r2 → {r1, r2}.
RowVector row(double a, double b, double c)
{
    RowVector r(3);
    r << a, b, c;
    return r;
}
const RowVector kInR0 = row(0.9, 0.05, 0.05);
const RowVector kInR2 = row(0.05, 0.05, 0.9);
const RowVector kUniform = row(1.0 / 3, 1.0 / 3, 1.0 / 3);
// Σ_R' L(R') p_m(R', ·, 60 s) for the appointment in r0 and in r2.
const RowVector kR0After60 = row(0.9 / 2 + 0.05 / 3, 0.9 / 2 + 0.05 / 3 + 0.05 / 2, 0.05 / 3 + 0.05 / 2);
const RowVector kR2After60 = row(0.05 / 2 + 0.05 / 3, 0.05 / 2 + 0.05 / 3 + 0.9 / 2, 0.05 / 3 + 0.9 / 2);

Date tuesday() { return *Date::parse("2024-03-05"); }

} // namespace

class TestScheduleAnalyzer : public QObject
{
    Q_OBJECT

private slots:
    void values_data();
    void values();
    void gridAndVariance();
    void noAppointmentsIsUniform();
    void itemsOfTheDateOnly();
    void everyRowIsADistribution();
    void matchesEquation3Everywhere();

private:
    Home home() const;
};

Home TestScheduleAnalyzer::home() const
{
    Home h = test::rowHome({"common", "corridor", "private"});
    // 10:00–10:30 in r0 (available), 11:00–11:30 in r2 (not available: L_s still uses it).
    h.residents.push_back(test::resident("p", "r2",
                                         {test::item(hm(11, 0), hm(11, 30), "r2", false),
                                          test::item(hm(10, 0), hm(10, 30), "r0")},
                                         0.1));
    return h;
}

void TestScheduleAnalyzer::values_data()
{
    QTest::addColumn<double>("t");
    QTest::addColumn<RowVector>("expected");
    QTest::newRow("during, on the grid") << double(hm(10, 10)) << kInR0;
    QTest::newRow("during, off the grid") << double(hm(10, 10, 17)) << kInR0;
    QTest::newRow("last grid point of the appointment") << double(hm(10, 29, 59)) << kInR0;
    QTest::newRow("appointment end: α_{k−1} = 1, Δt = 0") << double(hm(10, 30)) << kInR0;
    // 10:31: α_{k−1} = 1740/1800, α_{k+1} = 60/1800; the next one (29 min away) is spread everywhere.
    QTest::newRow("between, 1 min after") << double(hm(10, 31)) << RowVector(29.0 / 30 * kR0After60 + 1.0 / 30 * kUniform);
    QTest::newRow("between, off the grid") << double(hm(10, 31, 29)) << RowVector(29.0 / 30 * kR0After60 + 1.0 / 30 * kUniform);
    QTest::newRow("between, half way") << double(hm(10, 45)) << kUniform;
    // 10:59:30: α_{k−1} = 30/1800, α_{k+1} = 1770/1800, the next one 30 s away (radius 3: itself).
    QTest::newRow("between, 30 s before") << double(hm(10, 59, 30)) << RowVector(1.0 / 60 * kUniform + 59.0 / 60 * kInR2);
    QTest::newRow("before the first, 60 s") << double(hm(9, 59)) << kR0After60;
    QTest::newRow("before the first, 30 s") << double(hm(9, 59, 30)) << kInR0;
    QTest::newRow("before the first, long") << double(hm(0, 0)) << kUniform;
    QTest::newRow("during the unavailable one") << double(hm(11, 15)) << kInR2;
    QTest::newRow("after the last, 30 s") << double(hm(11, 30, 30)) << kInR2;
    QTest::newRow("after the last, 30 s, off the grid") << double(hm(11, 30, 59)) << kInR2;
    QTest::newRow("after the last, 60 s") << double(hm(11, 31)) << kR2After60;
    QTest::newRow("after the last, long") << double(hm(23, 59, 59)) << kUniform;
    QTest::newRow("24:00 clamps to the last grid point") << double(hm(24, 0)) << kUniform;
}

void TestScheduleAnalyzer::values()
{
    QFETCH(double, t);
    QFETCH(RowVector, expected);
    const Home h = home();
    const Floor floor(h);
    const MotionModel motion(floor);
    const ScheduleAnalyzer analyzer(motion, floor, h.residents[0], tuesday(), h.params);
    const RowVector got = analyzer.at(t);
    QVERIFY2((got - expected).cwiseAbs().maxCoeff() < 1e-12,
             qPrintable(QStringLiteral("got %1 %2 %3").arg(got[0]).arg(got[1]).arg(got[2])));
}

void TestScheduleAnalyzer::gridAndVariance()
{
    const Home h = home();
    const Floor floor(h);
    const MotionModel motion(floor);
    const ScheduleAnalyzer analyzer(motion, floor, h.residents[0], tuesday(), h.params);
    QCOMPARE(analyzer.gridSize(), 2880);
    QCOMPARE(analyzer.gridIndex(0), 0);
    QCOMPARE(analyzer.gridIndex(29.999), 0);
    QCOMPARE(analyzer.gridIndex(30), 1);
    QCOMPARE(analyzer.gridIndex(hm(24, 0)), 2879);
    // Eq. 10 of [0.9, 0.05, 0.05]: ((0.9 − ⅓)² + 2 (0.05 − ⅓)²) / 3.
    const double v = (std::pow(0.9 - 1.0 / 3, 2) + 2 * std::pow(0.05 - 1.0 / 3, 2)) / 3;
    QVERIFY(std::abs(analyzer.variance(hm(10, 5)) - v) < 1e-15);
    QCOMPARE(analyzer.variance(hm(10, 45)), 0.0);
}

void TestScheduleAnalyzer::noAppointmentsIsUniform()
{
    Home h = home();
    h.residents[0].schedule.clear();
    const Floor floor(h);
    const MotionModel motion(floor);
    const ScheduleAnalyzer analyzer(motion, floor, h.residents[0], tuesday(), h.params);
    QVERIFY((analyzer.values().array() - 1.0 / 3).abs().maxCoeff() == 0);
    QCOMPARE(analyzer.variances().maxCoeff(), 0.0);
}

void TestScheduleAnalyzer::itemsOfTheDateOnly()
{
    Home h = home();
    h.residents[0].schedule[0].days = {Weekday::Mon}; // the 11:00 item: Mondays only
    h.residents[0].schedule[1].date = *Date::parse("2024-03-06"); // the 10:00 one: another day
    const Floor floor(h);
    const MotionModel motion(floor);
    const ScheduleAnalyzer onTuesday(motion, floor, h.residents[0], tuesday(), h.params);
    QVERIFY(onTuesday.appointments().empty());
    const ScheduleAnalyzer onMonday(motion, floor, h.residents[0], *Date::parse("2024-03-04"), h.params);
    QCOMPARE(onMonday.appointments().size(), size_t(1));
    QVERIFY((onMonday.at(hm(11, 10)) - kInR2).cwiseAbs().maxCoeff() < 1e-15);
}

void TestScheduleAnalyzer::everyRowIsADistribution()
{
    const Home h = test::corridorHome(5, 10);
    const Floor floor(h);
    const MotionModel motion(floor);
    for (const Resident &r : h.residents) {
        const ScheduleAnalyzer analyzer(motion, floor, r, tuesday(), h.params);
        const Vector sums = analyzer.values().rowwise().sum();
        QVERIFY((sums.array() - 1).abs().maxCoeff() < 1e-9);
        QVERIFY(analyzer.values().minCoeff() >= 0);
        QVERIFY(analyzer.values().maxCoeff() <= 1);
        for (int row = 0; row < analyzer.values().rows(); ++row)
            QVERIFY(std::abs(analyzer.variances()[row] - LikelihoodCombiner::variance(analyzer.values().row(row))) < 1e-18);
        // Each distinct row is stored once: a few hundred for a day of 7–9 appointments.
        QVERIFY2(analyzer.values().rows() < 600, qPrintable(QString::number(analyzer.values().rows())));
        for (int g = 0; g < analyzer.gridSize(); ++g)
            QVERIFY(analyzer.at(g * 30.0).data() == analyzer.values().row(analyzer.rowOf(g)).data());
    }
}

// Eq. 3 recomputed independently (general propagation of full distributions) at every grid point
// of a realistic day: the table, with its shared rows, gives the same values.
void TestScheduleAnalyzer::matchesEquation3Everywhere()
{
    const Home h = test::corridorHome(5, 10);
    const Floor floor(h);
    const MotionModel motion(floor);
    const int e = floor.regionCount();
    const Real pA = h.params.pA;
    for (const Resident &r : h.residents) {
        const ScheduleAnalyzer analyzer(motion, floor, r, tuesday(), h.params);
        const auto items = r.itemsOn(tuesday());
        const auto distribution = [&](const ScheduleItem &i) {
            RowVector d = RowVector::Constant(e, (1 - pA) / (e - 1));
            d[floor.indexOf(i.region)] = pA;
            return d;
        };
        RowVector spread(e);
        for (int g = 0; g < analyzer.gridSize(); ++g) {
            const double t = g * 30.0;
            const ScheduleItem *during = nullptr, *previous = nullptr, *next = nullptr;
            for (const ScheduleItem &i : items) {
                if (i.start <= t && t < i.end)
                    during = &i;
                if (i.end <= t && (!previous || i.end > previous->end))
                    previous = &i;
                if (i.start > t && (!next || i.start < next->start))
                    next = &i;
            }
            RowVector expected = RowVector::Zero(e);
            if (during) {
                expected = distribution(*during);
            } else {
                const double span = previous && next ? next->start - previous->end : 1;
                if (previous) {
                    motion.propagate(distribution(*previous), r.speed * (t - previous->end), spread);
                    expected += (next ? (next->start - t) / span : 1.0) * spread;
                }
                if (next) {
                    motion.propagate(distribution(*next), r.speed * (next->start - t), spread);
                    expected += (previous ? (t - previous->end) / span : 1.0) * spread;
                }
            }
            QVERIFY2((analyzer.at(t) - expected).cwiseAbs().maxCoeff() < 1e-12,
                     qPrintable(QString("%1 at %2").arg(QString::fromStdString(r.id)).arg(t)));
        }
    }
}

QTEST_GUILESS_MAIN(TestScheduleAnalyzer)
#include "tst_scheduleanalyzer.moc"
