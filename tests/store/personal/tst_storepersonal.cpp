// Detections, the learned behaviour (Eq. 5–6) and personal data (SPEC §8): the day's detections,
// learning once per day, forgetting a resident, purging after the retention.

#include "storetestsupport.h"

#include "planning/learnedbehaviour.h"
#include "planning/planner.h"
#include "store/store.h"
#include "store/storeerror.h"

#include <QTemporaryDir>
#include <QTest>

using namespace musb;
using namespace musb::store;

namespace {

constexpr double kTolerance = 1e-12;
const QString kHome = QStringLiteral("Maple");

Seconds at(int h, int m, int s = 0)
{
    return h * 3600.0 + m * 60.0 + s;
}

/// corridor (0), lounge (1), p1 (2), p2 (3); residents r1, r2; α = 0.1, slots of 300 s.
doc::HomeDocument smallHome()
{
    doc::HomeDocument d = storetest::corridorHome(kHome.toStdString(), 2);
    d.home.params.alpha = 0.1;
    d.home.params.learnedSlot = 300;
    return d;
}

void compareRow(const RowVector &actual, const std::vector<double> &expected)
{
    QCOMPARE(actual.size(), Eigen::Index(expected.size()));
    for (size_t i = 0; i < expected.size(); ++i)
        if (std::abs(actual[Eigen::Index(i)] - expected[i]) > kTolerance)
            QFAIL(qPrintable(QStringLiteral("value %1 is %2, expected %3").arg(i).arg(actual[Eigen::Index(i)], 0, 'g', 17).arg(expected[i])));
}

} // namespace

class TestStorePersonal : public storetest::StoreTest
{
    Q_OBJECT

private:
    std::unique_ptr<Store> openWithHome(const QString &db)
    {
        auto store = std::make_unique<Store>(db, OpenOptions{true, {}, true});
        store->setRetentionDays(36500); // the tests' detections are of 2024
        store->importHome(smallHome());
        return store;
    }

    static RowVector learnedRow(const Store &store, const std::string &resident, Seconds t)
    {
        const Home home = store.loadHome(kHome).document.home;
        return store.learnedBehaviour(kHome, home).distribution(resident, t);
    }

private slots:
    void initTestCase() { QVERIFY(m_dir.isValid()); }

    void theDaysDetectionsInOrder_data() { storetest::addBackendRows(); }
    void theDaysDetectionsInOrder()
    {
        STORETEST_DATABASE(db);
        auto store = openWithHome(db);
        const Date day{2024, 3, 4};
        store->addDetections(kHome, day, {{"r2", "p2", at(9, 30)}, {"r1", "lounge", at(8, 15)}});
        store->addDetections(kHome, day, {{"r1", "corridor", at(9, 0, 30)}});
        store->addDetections(kHome, Date{2024, 3, 5}, {{"r1", "p1", at(7, 0)}});
        const std::vector<Detection> seen = store->detections(kHome, day);
        QCOMPARE(seen.size(), size_t(3));
        QCOMPARE(seen[0].resident, std::string("r1"));
        QCOMPARE(seen[0].region, std::string("lounge"));
        QCOMPARE(seen[0].time, at(8, 15));
        QCOMPARE(seen[1].time, at(9, 0, 30));
        QCOMPARE(seen[2].resident, std::string("r2"));
        QCOMPARE(store->detections(kHome, Date{2024, 3, 6}).size(), size_t(0));
    }

    void staffSightingsKeepTheirSource_data() { storetest::addBackendRows(); }
    void staffSightingsKeepTheirSource()
    {
        STORETEST_DATABASE(db);
        auto store = openWithHome(db);
        const Date day{2024, 3, 4};
        const Detection staff{"r1", "lounge", at(13, 40), DetectionSource::Staff};
        store->addDetections(kHome, day, {{"r1", "lounge", at(13, 40)}, staff, staff});
        std::vector<Detection> seen = store->detections(kHome, day);
        QCOMPARE(seen.size(), size_t(3));
        QCOMPARE(seen[0].source, DetectionSource::Robot);
        QCOMPARE(seen[1], staff);
        QCOMPARE(seen[2], staff);
        // Removing one sighting leaves its twin and the robot's detection at the same time.
        QVERIFY(store->removeDetection(kHome, day, staff));
        seen = store->detections(kHome, day);
        QCOMPARE(seen.size(), size_t(2));
        QCOMPARE(seen[0].source, DetectionSource::Robot);
        QCOMPARE(seen[1], staff);
        QVERIFY(store->removeDetection(kHome, day, staff));
        QVERIFY(!store->removeDetection(kHome, day, staff));
        QCOMPARE(store->detections(kHome, day).size(), size_t(1));
        QVERIFY(!store->removeDetection(kHome, Date{2024, 3, 5}, {"r1", "lounge", at(13, 40)}));
    }

    void aBadDetectionWritesNoneOfItsBatch_data()
    {
        QTest::addColumn<QString>("backend");
        QTest::addColumn<QString>("resident");
        QTest::addColumn<QString>("region");
        QTest::addColumn<double>("time");
        QTest::addColumn<QString>("message");
        for (const QString &backend : storetest::backends()) {
            QTest::addRow("%s: unknown resident", qPrintable(backend)) << backend << "r9" << "lounge" << 600.0 << "no resident \"r9\"";
            QTest::addRow("%s: unknown region", qPrintable(backend)) << backend << "r1" << "attic" << 600.0 << "no region \"attic\"";
            QTest::addRow("%s: before the day", qPrintable(backend)) << backend << "r1" << "lounge" << -1.0 << "not inside the day";
            QTest::addRow("%s: after the day", qPrintable(backend)) << backend << "r1" << "lounge" << 90000.0 << "not inside the day";
        }
    }
    void aBadDetectionWritesNoneOfItsBatch()
    {
        QFETCH(QString, resident);
        QFETCH(QString, region);
        QFETCH(double, time);
        QFETCH(QString, message);
        STORETEST_DATABASE(db);
        auto store = openWithHome(db);
        const Date day{2024, 3, 4};
        try {
            store->addDetections(kHome, day, {{"r1", "lounge", at(8, 0)}, {resident.toStdString(), region.toStdString(), time}});
            QFAIL("the bad detection was accepted");
        } catch (const StoreError &e) {
            QCOMPARE(e.kind(), StoreError::Kind::Invalid);
            QVERIFY2(e.message().contains(message), qPrintable(e.message()));
        }
        QCOMPARE(store->detections(kHome, day).size(), size_t(0));
    }

    void learningTwoDaysFollowsEquation6_data() { storetest::addBackendRows(); }
    void learningTwoDaysFollowsEquation6()
    {
        STORETEST_DATABASE(db);
        auto store = openWithHome(db);
        const Date monday{2024, 3, 4}, tuesday{2024, 3, 5};
        // Monday, slot 120 (10:00–10:05): r1 twice in the lounge (g = 1 once); slot 168: in p1.
        store->addDetections(kHome, monday, {{"r1", "lounge", at(10, 2)}, {"r1", "lounge", at(10, 3)}, {"r1", "p1", at(14, 1)}});
        // Tuesday, slot 120: r1 in the corridor and in the lounge: f = 2, each g/f = 1/2.
        store->addDetections(kHome, tuesday, {{"r1", "corridor", at(10, 1)}, {"r1", "lounge", at(10, 4, 59)}});

        const LearnOutcome first = store->learn(kHome, monday);
        QVERIFY(first.learned);
        QCOMPARE(first.detections, 3);
        QCOMPARE(first.residents, 1);
        // Eq. 6 from uniform 1/4 (four regions), α = 0.1: 0.1·g/f + 0.9·0.25.
        compareRow(learnedRow(*store, "r1", at(10, 0)), {0.225, 0.325, 0.225, 0.225});
        compareRow(learnedRow(*store, "r1", at(14, 4, 59)), {0.225, 0.225, 0.325, 0.225});

        QVERIFY(store->learn(kHome, tuesday).learned);
        // Slot 120: 0.1·[1/2, 1/2, 0, 0] + 0.9·[0.225, 0.325, 0.225, 0.225].
        const std::vector<double> slot120{0.05 + 0.2025, 0.05 + 0.2925, 0.2025, 0.2025};
        compareRow(learnedRow(*store, "r1", at(10, 3)), slot120);
        compareRow(learnedRow(*store, "r1", at(14, 2)), {0.225, 0.225, 0.325, 0.225}); // no detection: unchanged
        compareRow(learnedRow(*store, "r1", at(3, 0)), {0.25, 0.25, 0.25, 0.25});       // never seen: uniform
        compareRow(learnedRow(*store, "r2", at(10, 3)), {0.25, 0.25, 0.25, 0.25});

        // Once per day: learning a day again changes nothing, also after reopening the store.
        const LearnOutcome again = store->learn(kHome, tuesday);
        QVERIFY(!again.learned);
        QVERIFY(again.learnedAt.isValid());
        store.reset();
        Store reopened(db);
        QVERIFY(!reopened.learn(kHome, monday).learned);
        compareRow(learnedRow(reopened, "r1", at(10, 3)), slot120);
    }

    // SPEC §15: each night also learns the day's weekday's tables; a plan on a weekday learned
    // on kMinDays days takes its tables, another weekday the all-days tables.
    void weekdaysAreLearnedAndUsedOnceSeenOftenEnough_data() { storetest::addBackendRows(); }
    void weekdaysAreLearnedAndUsedOnceSeenOftenEnough()
    {
        STORETEST_DATABASE(db);
        auto store = openWithHome(db);
        // Three Mondays r1 is in p1 at 14:00; two Tuesdays in the lounge.
        const std::vector<Date> mondays{{2024, 3, 4}, {2024, 3, 11}, {2024, 3, 18}};
        const std::vector<Date> tuesdays{{2024, 3, 5}, {2024, 3, 12}};
        for (const Date &d : mondays)
            store->addDetections(kHome, d, {{"r1", "p1", at(14, 1)}});
        for (const Date &d : tuesdays)
            store->addDetections(kHome, d, {{"r1", "lounge", at(14, 1)}});
        LearnOutcome last;
        for (const Date &d : {mondays[0], tuesdays[0], mondays[1], tuesdays[1], mondays[2]})
            last = store->learn(kHome, d);
        QCOMPARE(last.daysSeen[size_t(Weekday::Mon)], 3);
        QCOMPARE(last.daysSeen[size_t(Weekday::Tue)], 2);
        QCOMPARE(last.daysSeen[size_t(Weekday::Wed)], 0);
        QCOMPARE(store->learn(kHome, mondays[2]).daysSeen[size_t(Weekday::Mon)], 3); // once per day, also when told again

        const Home home = store->loadHome(kHome).document.home;
        const LearnedBehaviour learned = store->learnedBehaviour(kHome, home);
        QCOMPARE(learned.daysSeen(Weekday::Mon), 3);
        QVERIFY(learned.hasWeekdayTable("r1", Weekday::Mon));
        // Mondays' table: three times Eq. 6 towards p1 from uniform (α = 0.1); the lounge untouched.
        const double p1 = 1 - 0.75 * std::pow(0.9, 3);
        compareRow(learned.weekdayTable("r1", Weekday::Mon).row(learned.slotOf(at(14, 1))),
                   {(1 - p1) / 3, (1 - p1) / 3, p1, (1 - p1) / 3});
        // All days: the five days in the order learned, lounge twice and p1 three times.
        const RowVector all = learned.distribution("r1", at(14, 1));
        QVERIFY(all[2] > 0.25 && all[1] > 0.25);

        // What a plan uses: Mondays' table on a Monday (seen 3 times), all days on a Tuesday (2).
        const Precomputation monday(home, Date{2024, 3, 25}, &learned);
        compareRow(monday.learned().distribution("r1", at(14, 1)), {(1 - p1) / 3, (1 - p1) / 3, p1, (1 - p1) / 3});
        const Precomputation tuesday(home, Date{2024, 3, 26}, &learned);
        compareRow(tuesday.learned().distribution("r1", at(14, 1)),
                   std::vector<double>(all.data(), all.data() + all.size()));

        // Forgetting r1 removes the weekday rows too.
        QVERIFY(store->forget(kHome, QStringLiteral("r1")).learned);
        const Home after = store->loadHome(kHome).document.home;
        QVERIFY(!store->learnedBehaviour(kHome, after).hasWeekdayTable("r1", Weekday::Mon));
    }

    void aSearchThatMissedSomeoneLowersHerSlot_data() { storetest::addBackendRows(); }
    void aSearchThatMissedSomeoneLowersHerSlot()
    {
        STORETEST_DATABASE(db);
        auto store = openWithHome(db);
        const Date day{2024, 3, 4};
        // The robot searched the lounge 14:00–14:04 and p1 15:00–15:03; it saw r1 in the lounge.
        store->addSearches(kHome, day, {{"lounge", at(14, 0), at(14, 4)}, {"p1", at(15, 0), at(15, 3)}});
        store->addDetections(kHome, day, {{"r1", "lounge", at(14, 2)}});
        const std::vector<RegionSearch> kept = store->searches(kHome, day);
        QCOMPARE(kept.size(), size_t(2));
        QCOMPARE(kept[0], (RegionSearch{"lounge", at(14, 0), at(14, 4)}));

        const LearnOutcome outcome = store->learn(kHome, day);
        QCOMPARE(outcome.detections, 1);
        QCOMPARE(outcome.searches, 2);
        QCOMPARE(outcome.missedLooks, 3); // r1 in p1; r2 in the lounge and in p1
        QCOMPARE(outcome.residents, 2);
        QCOMPARE(outcome.minDays, 3);
        // α = 0.1, a look weighs ½: the region missed keeps 0.95 of its 0.25, the row is normalised.
        const double low = 0.25 * 0.95 / (0.75 + 0.25 * 0.95), other = 0.25 / (0.75 + 0.25 * 0.95);
        compareRow(learnedRow(*store, "r2", at(14, 1)), {other, low, other, other});
        compareRow(learnedRow(*store, "r2", at(15, 1)), {other, other, low, other});
        compareRow(learnedRow(*store, "r1", at(15, 1)), {other, other, low, other});
        // Seen where the robot searched: Eq. 6 alone, the search does not count against her.
        compareRow(learnedRow(*store, "r1", at(14, 1)), {0.225, 0.325, 0.225, 0.225});
        compareRow(learnedRow(*store, "r2", at(16, 0)), {0.25, 0.25, 0.25, 0.25}); // nothing then
        // The weekday's table took the same night.
        const Home home = store->loadHome(kHome).document.home;
        const LearnedBehaviour learned = store->learnedBehaviour(kHome, home);
        QCOMPARE(learned.weekdayTable("r2", Weekday::Mon)(learned.slotOf(at(15, 1)), 2), low);
    }

    void aSearchThatIsNoSpanOfTheHomeIsRefused_data() { storetest::addBackendRows(); }
    void aSearchThatIsNoSpanOfTheHomeIsRefused()
    {
        STORETEST_DATABASE(db);
        auto store = openWithHome(db);
        const Date day{2024, 3, 4};
        const auto refused = [&](const std::vector<RegionSearch> &searches, const QString &words) {
            try {
                store->addSearches(kHome, day, searches);
            } catch (const StoreError &e) {
                QVERIFY2(QString::fromUtf8(e.what()).contains(words), e.what());
                return;
            }
            QFAIL(qPrintable(QStringLiteral("accepted, expected: ") + words));
        };
        // One bad search refuses the whole call: the good one before it is not kept either.
        refused({{"lounge", at(14, 0), at(14, 4)}, {"garden", at(14, 5), at(14, 9)}}, QStringLiteral("no region \"garden\""));
        refused({{"lounge", at(14, 4), at(14, 0)}}, QStringLiteral("not a span inside the day"));
        refused({{"lounge", at(23, 58), at(24, 5)}}, QStringLiteral("not a span inside the day"));
        refused({{"lounge", std::nan(""), at(14, 0)}}, QStringLiteral("not a span inside the day"));
        QVERIFY(store->searches(kHome, day).empty());
        store->setRetentionDays(30);
        refused({{"lounge", at(14, 0), at(14, 4)}}, QStringLiteral("searches of 2024-03-04 are older than the 30 days"));
    }

    void theHomesLearnedMinDaysDecidesWhenAWeekdaysTableIsUsed_data() { storetest::addBackendRows(); }
    void theHomesLearnedMinDaysDecidesWhenAWeekdaysTableIsUsed()
    {
        STORETEST_DATABASE(db);
        auto store = std::make_unique<Store>(db, OpenOptions{true, {}, true});
        store->setRetentionDays(36500);
        doc::HomeDocument two = smallHome();
        two.home.params.learnedMinDays = 2;
        store->importHome(two);
        // Two Tuesdays in the lounge, one Wednesday in p1.
        for (const Date &d : {Date{2024, 3, 5}, Date{2024, 3, 12}}) {
            store->addDetections(kHome, d, {{"r1", "lounge", at(14, 1)}});
            store->learn(kHome, d);
        }
        store->addDetections(kHome, Date{2024, 3, 6}, {{"r1", "p1", at(14, 1)}});
        const LearnOutcome last = store->learn(kHome, Date{2024, 3, 6});
        QCOMPARE(last.minDays, 2);
        const Home home = store->loadHome(kHome).document.home;
        QCOMPARE(home.params.learnedMinDays, 2); // kept by the database
        const LearnedBehaviour learned = store->learnedBehaviour(kHome, home);
        // A Tuesday (seen twice) plans with Tuesdays' table, which never saw p1.
        const Precomputation tuesday(home, Date{2024, 3, 19}, &learned);
        const double lounge = 1 - 0.75 * std::pow(0.9, 2);
        compareRow(tuesday.learned().distribution("r1", at(14, 1)), {(1 - lounge) / 3, lounge, (1 - lounge) / 3, (1 - lounge) / 3});
        // With SPEC's default of 3 the same Tuesday takes the all-days table, which saw p1.
        Home three = home;
        three.params.learnedMinDays = 3;
        const Precomputation byDefault(three, Date{2024, 3, 19}, &learned);
        QVERIFY(byDefault.learned().distribution("r1", at(14, 1))[2] > 0.25);
    }

    void learningSurvivesAnEditedFloor_data() { storetest::addBackendRows(); }
    void learningSurvivesAnEditedFloor()
    {
        STORETEST_DATABASE(db);
        auto store = openWithHome(db);
        const Date day{2024, 3, 4};
        store->addDetections(kHome, day, {{"r1", "lounge", at(10, 2)}});
        store->learn(kHome, day);
        // A garden is added at the front: the learned slot keeps its values by region id, the new
        // region takes the uniform value of the new floor, 1/5, and the slot is normalised again.
        StoredHome stored = store->loadHome(kHome);
        stored.document.home.regions.insert(stored.document.home.regions.begin(),
                                            storetest::rectangle("garden", "common", 20, 0, 30, 8));
        store->saveHome(kHome, stored.document, stored.version);
        const double sum = 0.2 + 0.225 + 0.325 + 0.225 + 0.225;
        compareRow(learnedRow(*store, "r1", at(10, 2)), {0.2 / sum, 0.225 / sum, 0.325 / sum, 0.225 / sum, 0.225 / sum});
        compareRow(learnedRow(*store, "r1", at(11, 0)), {0.2, 0.2, 0.2, 0.2, 0.2});
    }

    void aDayThatHasNotEndedCannotBeLearned()
    {
        STORETEST_SQLITE_HALF();
        Store store(m_dir.filePath(QStringLiteral("future.sqlite")), OpenOptions{true, {}, true});
        store.importHome(smallHome());
        const QDate tomorrow = QDate::currentDate().addDays(1);
        QVERIFY_THROWS_EXCEPTION(StoreError, store.learn(kHome, storetest::dateOf(tomorrow)));
    }

    void forgetRemovesEverythingAboutOneResident_data() { storetest::addBackendRows(); }
    void forgetRemovesEverythingAboutOneResident()
    {
        STORETEST_DATABASE(db);
        auto store = openWithHome(db);
        {
            StoredHome stored = store->loadHome(kHome);
            stored.document.extraResident.insert(QStringLiteral("r1"), {{QStringLiteral("diet"), QStringLiteral("soft")}});
            stored.document.extraScheduleItem.insert(QStringLiteral("r1#9"), {{QStringLiteral("orphan"), true}});
            store->saveHome(kHome, stored.document, stored.version);
        }
        const Date day{2024, 3, 4};
        store->addDetections(kHome, day, {{"r1", "lounge", at(10, 2)}, {"r2", "p2", at(10, 2)}, {"r1", "p1", at(22, 0)}});
        store->addDetections(kHome, Date{2024, 3, 5}, {{"r1", "lounge", at(13, 40), DetectionSource::Staff},
                                                       {"r2", "lounge", at(13, 40), DetectionSource::Staff}});
        store->learn(kHome, day);
        store->recordPlan(kHome, day, {"r1"}, R"({"plan": 1})", QStringLiteral("ws://robot:9090"));
        store->recordPlan(kHome, day, {"r2"}, R"({"plan": 2})", QStringLiteral("ws://robot:9090"));
        store->recordPlan(kHome, day, {"r2", "r1"}, R"({"plan": 3})", QStringLiteral("ws://robot:9090"));
        const qint64 version = store->loadHome(kHome).version;

        const Forgotten gone = store->forget(kHome, QStringLiteral("r1"));
        QVERIFY(gone.resident);
        QCOMPARE(gone.detections, 3); // the robot's two and the staff's one
        QVERIFY(gone.learned);
        QCOMPARE(gone.plans, 2);

        const StoredHome after = store->loadHome(kHome);
        QCOMPARE(after.document.home.residents.size(), size_t(1));
        QCOMPARE(after.document.home.residents[0].id, std::string("r2"));
        QCOMPARE(after.version, version + 1);
        QVERIFY(!after.document.extraResident.contains(QStringLiteral("r1")));
        QVERIFY(!after.document.extraScheduleItem.contains(QStringLiteral("r1#9")));
        const std::vector<Detection> left = store->detections(kHome, day);
        QCOMPARE(left.size(), size_t(1));
        QCOMPARE(left[0].resident, std::string("r2"));
        const std::vector<Detection> staffLeft = store->detections(kHome, Date{2024, 3, 5});
        QCOMPARE(staffLeft.size(), size_t(1));
        QCOMPARE(staffLeft[0].resident, std::string("r2"));
        const std::vector<PlanRecord> plans = store->plans(kHome);
        QCOMPARE(plans.size(), size_t(1));
        QCOMPARE(plans[0].plan, QByteArray(R"({"plan": 2})"));
        QCOMPARE(plans[0].residents, std::vector<std::string>{"r2"});
        // r2's learned behaviour is untouched.
        compareRow(store->learnedBehaviour(kHome, after.document.home).distribution("r2", at(10, 2)),
                   {0.225, 0.225, 0.225, 0.325});

        try {
            store->forget(kHome, QStringLiteral("r1"));
            QFAIL("forgot a resident twice");
        } catch (const StoreError &e) {
            QCOMPARE(e.kind(), StoreError::Kind::NotFound);
            QVERIFY2(e.message().contains(u"\"r1\""), qPrintable(e.message()));
        }
    }

    void personalDataIsPurgedAfterTheRetention_data() { storetest::addBackendRows(); }
    void personalDataIsPurgedAfterTheRetention()
    {
        STORETEST_DATABASE(db);
        auto store = std::make_unique<Store>(db, OpenOptions{true, {}, true});
        store->importHome(smallHome());
        QCOMPARE(store->retentionDays(), 30);
        const QDateTime now = QDateTime::currentDateTime();
        const auto daysAgo = [&](int n) { return storetest::dateOf(now.date().addDays(-n)); };
        store->addDetections(kHome, daysAgo(11), {{"r1", "lounge", at(10, 0), DetectionSource::Staff}});
        store->addDetections(kHome, daysAgo(10), {{"r1", "lounge", at(10, 0)}});
        store->addDetections(kHome, daysAgo(0), {{"r2", "p2", at(1, 0)}});
        store->recordPlan(kHome, daysAgo(0), {"r1"}, "{}", QStringLiteral("ws://robot"));
        store->addSearches(kHome, daysAgo(11), {{"lounge", at(10, 0), at(10, 3)}});
        store->addSearches(kHome, daysAgo(0), {{"p1", at(1, 0), at(1, 3)}});
        QVERIFY_THROWS_EXCEPTION(StoreError, store->addDetections(kHome, daysAgo(31), {{"r1", "lounge", at(10, 0)}}));

        store->setRetentionDays(10);
        QVERIFY_THROWS_EXCEPTION(StoreError, store->setRetentionDays(-1));
        store.reset();
        store = std::make_unique<Store>(db, OpenOptions{false, {}, false}); // no purge on open here
        QCOMPARE(store->retentionDays(), 10);
        QCOMPARE(store->detections(kHome, daysAgo(11)).size(), size_t(1));

        const Purged first = store->purge(now);
        QCOMPARE(first.detections, 1); // 11 days ago; 10 days ago is the first day kept
        QCOMPARE(first.plans, 0);
        QCOMPARE(first.searches, 1); // the robot's searches are kept as long as the detections
        QVERIFY(store->searches(kHome, daysAgo(11)).empty());
        QCOMPARE(store->searches(kHome, daysAgo(0)).size(), size_t(1));
        QCOMPARE(store->detections(kHome, daysAgo(10)).size(), size_t(1));
        QCOMPARE(store->purge(now).detections, 0);

        const Purged later = store->purge(now.addDays(11));
        QCOMPARE(later.detections, 2);
        QCOMPARE(later.plans, 1);
        QCOMPARE(later.searches, 1);
        QVERIFY(store->plans(kHome).empty());

        // Opening the store purges too.
        store->setRetentionDays(30);
        store->addDetections(kHome, daysAgo(25), {{"r1", "lounge", at(10, 0)}});
        store->setRetentionDays(10);
        store.reset();
        store = std::make_unique<Store>(db);
        QCOMPARE(store->detections(kHome, daysAgo(25)).size(), size_t(0));
    }
};

STORETEST_MAIN(TestStorePersonal)
#include "tst_storepersonal.moc"
