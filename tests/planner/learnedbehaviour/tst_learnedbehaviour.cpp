// Eq. 5–6: a hand-computed two-day update, untouched slots, split detections, persistence.

#include "../plannertesthomes.h"

#include "model/error.h"
#include "model/floor.h"
#include "planning/learnedbehaviour.h"

#include <QTest>

#include <stdexcept>

using namespace musb;
using test::hm;

class TestLearnedBehaviour : public QObject
{
    Q_OBJECT

private slots:
    void uniformUntilLearned();
    void twoDays();
    void slotWithoutDetectionUnchanged();
    void twoRegionsInOneSlotSplit();
    void repeatedDetectionCountsOnce();
    void fromDetections();
    void tablesRoundTrip();
    void copyable();
    void aFailedLookLowersItsSlot();
    void aSightingOutweighsALook();
    void weekdayTableOnlyAfterEnoughDays();
};

namespace {
bool near(const Eigen::Map<const RowVector> &got, std::initializer_list<double> expected)
{
    int i = 0;
    for (double e : expected)
        if (std::abs(got[i++] - e) > 1e-15)
            return false;
    return true;
}
} // namespace

void TestLearnedBehaviour::uniformUntilLearned()
{
    const LearnedBehaviour learned(3, 300);
    QCOMPARE(learned.slotCount(), 288);
    QCOMPARE(learned.slotOf(299.9), 0);
    QCOMPARE(learned.slotOf(300), 1);
    QCOMPARE(learned.slotOf(hm(24, 0)), 287);
    QVERIFY(near(learned.distribution("p", hm(12, 0)), {1.0 / 3, 1.0 / 3, 1.0 / 3}));
    QVERIFY(learned.residents().empty());
}

void TestLearnedBehaviour::twoDays()
{
    LearnedBehaviour learned(3, 300);
    // Day 1: seen in r0 during slot 10 (50:00–54:59). L' = 0.1·[1,0,0] + 0.9·[⅓,⅓,⅓] = [0.4, 0.3, 0.3].
    learned.update("p", std::vector<LearnedBehaviour::Observation>{{3000 + 17, 0}}, 0.1);
    QVERIFY(near(learned.distribution("p", 3100), {0.4, 0.3, 0.3}));
    // Day 2: seen in r1 in the same slot. L'' = 0.1·[0,1,0] + 0.9·[0.4, 0.3, 0.3] = [0.36, 0.37, 0.27].
    learned.update("p", std::vector<LearnedBehaviour::Observation>{{3299, 1}}, 0.1);
    QVERIFY(near(learned.distribution("p", 3000), {0.36, 0.37, 0.27}));
    QCOMPARE(learned.residents(), std::vector<std::string>{"p"});
}

void TestLearnedBehaviour::slotWithoutDetectionUnchanged()
{
    LearnedBehaviour learned(3, 300);
    learned.update("p", std::vector<LearnedBehaviour::Observation>{{3000, 0}}, 0.1);
    QVERIFY(near(learned.distribution("p", 2999), {1.0 / 3, 1.0 / 3, 1.0 / 3}));
    QVERIFY(near(learned.distribution("p", 3300), {1.0 / 3, 1.0 / 3, 1.0 / 3}));
    learned.update("p", {}, 0.1); // a day without detections changes nothing
    QVERIFY(near(learned.distribution("p", 3000), {0.4, 0.3, 0.3}));
}

void TestLearnedBehaviour::twoRegionsInOneSlotSplit()
{
    LearnedBehaviour learned(3, 300);
    // f = 2: α/2 to each: 0.05 + 0.3 = 0.35 in r0 and r2, 0.3 in r1.
    learned.update("p", std::vector<LearnedBehaviour::Observation>{{600, 0}, {700, 2}}, 0.1);
    QVERIFY(near(learned.distribution("p", 650), {0.35, 0.3, 0.35}));
}

void TestLearnedBehaviour::repeatedDetectionCountsOnce()
{
    LearnedBehaviour learned(3, 300);
    // g is 0/1: three sightings in r1 in one slot give f = 1.
    learned.update("p", std::vector<LearnedBehaviour::Observation>{{600, 1}, {610, 1}, {620, 1}}, 0.5);
    QVERIFY(near(learned.distribution("p", 600), {1.0 / 6, 0.5 + 1.0 / 6, 1.0 / 6}));
}

void TestLearnedBehaviour::fromDetections()
{
    const Home home = test::rowHome({"common", "corridor", "private"});
    const Floor floor(home);
    LearnedBehaviour learned(floor.regionCount(), 300);
    // Only p's detections count; region ids resolve through the floor.
    learned.update("p", {{"p", "r2", 3000}, {"q", "r0", 3000}}, floor, 0.1);
    QVERIFY(near(learned.distribution("p", 3000), {0.3, 0.3, 0.4}));
    QVERIFY(!learned.hasTable("q"));
    QVERIFY_THROWS_EXCEPTION(InputError, learned.update("p", {{"p", "attic", 3000}}, floor, 0.1));
}

void TestLearnedBehaviour::tablesRoundTrip()
{
    LearnedBehaviour learned(3, 300);
    learned.update("p", std::vector<LearnedBehaviour::Observation>{{3000, 0}}, 0.1);
    const Matrix table = learned.table("p");
    QCOMPARE(table.rows(), 288);
    QCOMPARE(table.cols(), 3);
    LearnedBehaviour restored(3, 300);
    restored.setTable("p", table);
    QVERIFY(near(restored.distribution("p", 3000), {0.4, 0.3, 0.3}));
    QVERIFY((restored.table("nobody").array() - 1.0 / 3).abs().maxCoeff() == 0);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, restored.setTable("q", Matrix::Zero(10, 3)));
}

void TestLearnedBehaviour::copyable()
{
    LearnedBehaviour learned(3, 300);
    learned.update("p", std::vector<LearnedBehaviour::Observation>{{3000, 0}}, 0.1);
    LearnedBehaviour copy = learned;
    learned.update("p", std::vector<LearnedBehaviour::Observation>{{3000, 1}}, 0.1);
    QVERIFY(near(copy.distribution("p", 3000), {0.4, 0.3, 0.3}));
}

void TestLearnedBehaviour::aFailedLookLowersItsSlot()
{
    // SPEC §15: the robot searched r0 in slot 10 and did not see p: r0 keeps 1 − α·½ of its value
    // in that slot, the rest goes to the other regions, and the row stays a distribution.
    LearnedBehaviour learned(3, 300);
    learned.learnDay("p", Weekday::Tue, {}, {{3000, 3200, 0}}, 0.1);
    const auto row = learned.distribution("p", 3100);
    const double r0 = (1.0 / 3) * 0.95, rest = 1.0 / 3;
    const double sum = r0 + 2 * rest;
    QVERIFY(near(row, {r0 / sum, rest / sum, rest / sum}));
    QCOMPARE(row[0] + row[1] + row[2], 1.0);
    QVERIFY(row[0] < 1.0 / 3);
    // The slots the look did not cover stay as they were.
    QVERIFY(near(learned.distribution("p", 3300), {1.0 / 3, 1.0 / 3, 1.0 / 3}));
    // Every day it misses her there, a little lower, never to zero; every row sums to one.
    for (int day = 0; day < 50; ++day)
        learned.learnDay("p", Weekday::Tue, {}, {{3000, 3200, 0}}, 0.1);
    QVERIFY(learned.distribution("p", 3100)[0] > 0);
    QVERIFY(learned.distribution("p", 3100)[0] < 0.05);
    for (int k = 0; k < learned.slotCount(); ++k) {
        const auto r = learned.distribution("p", k * 300.0);
        QVERIFY(std::abs(r[0] + r[1] + r[2] - 1) < 1e-12);
    }
}

void TestLearnedBehaviour::aSightingOutweighsALook()
{
    // Seen in r1 in the slot a look at r0 missed her: Eq. 6 alone (she was seen; the look is moot).
    LearnedBehaviour withLook(3, 300), without(3, 300);
    withLook.learnDay("p", Weekday::Mon, {{3100, 1}}, {{3000, 3200, 0}}, 0.1);
    without.learnDay("p", Weekday::Mon, {{3100, 1}}, {}, 0.1);
    QVERIFY(near(withLook.distribution("p", 3100), {0.3, 0.4, 0.3}));
    QVERIFY(near(without.distribution("p", 3100), {0.3, 0.4, 0.3}));
}

void TestLearnedBehaviour::weekdayTableOnlyAfterEnoughDays()
{
    // Tuesdays in r2, every other day in r0: the all-days table mixes them; the Tuesday table is
    // used on a Tuesday only once three Tuesdays have been learned.
    LearnedBehaviour learned(3, 300);
    const auto day = [&](Weekday d, RegionIndex where) {
        learned.learnDay("p", d, {{3100, where}}, {}, 0.3);
        learned.countDay(d);
    };
    for (int week = 0; week < 3; ++week) {
        day(Weekday::Mon, 0);
        day(Weekday::Tue, 2);
        day(Weekday::Wed, 0);
        if (week < 2) {
            QVERIFY(learned.daysSeen(Weekday::Tue) < 3);
            const LearnedBehaviour tuesday = learned.forWeekday(Weekday::Tue, 3);
            // Not enough Tuesdays: the all-days table, where r0 leads.
            QVERIFY(tuesday.distribution("p", 3100)[0] > tuesday.distribution("p", 3100)[2]);
        }
    }
    QCOMPARE(learned.daysSeen(Weekday::Tue), 3);
    QVERIFY(learned.hasWeekdayTable("p", Weekday::Tue));
    const LearnedBehaviour tuesday = learned.forWeekday(Weekday::Tue, 3);
    QVERIFY(tuesday.distribution("p", 3100)[2] > 0.6); // the habit, findable
    QVERIFY(tuesday.distribution("p", 3100)[2] > learned.distribution("p", 3100)[2]);
    const LearnedBehaviour monday = learned.forWeekday(Weekday::Mon, 3);
    QVERIFY(monday.distribution("p", 3100)[0] > monday.distribution("p", 3100)[2]);
    // A weekday never seen keeps the all-days table.
    QVERIFY(near(learned.forWeekday(Weekday::Sun, 3).distribution("p", 3100),
                 {learned.distribution("p", 3100)[0], learned.distribution("p", 3100)[1], learned.distribution("p", 3100)[2]}));
}

QTEST_GUILESS_MAIN(TestLearnedBehaviour)
#include "tst_learnedbehaviour.moc"
