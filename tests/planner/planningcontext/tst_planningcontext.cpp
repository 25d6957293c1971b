// The planning context: one pre-computation per date, kept; the learned behaviour used only while
// it covers the floor by region id; the validation of the home it was made for.

#include "../plannertesthomes.h"

#include "model/error.h"
#include "model/validation.h"
#include "planning/learnedbehaviour.h"
#include "planning/planner.h"
#include "planning/planningcontext.h"

#include <QTest>

using namespace musb;

namespace {

Home testHome()
{
    Home home = test::corridorHome(3, 4);
    return home;
}

/// L_l over home's regions with r01's every slot in `region`.
std::shared_ptr<LearnedBehaviour> learnedIn(const Home &home, int region)
{
    auto learned = std::make_shared<LearnedBehaviour>(home);
    Matrix table = Matrix::Zero(learned->slotCount(), learned->regionCount());
    table.col(region).setOnes();
    learned->setTable(home.residents.front().id, table);
    return learned;
}

} // namespace

class TestPlanningContext : public QObject
{
    Q_OBJECT

private slots:
    void keepsOnePrecomputationPerDate()
    {
        PlanningContext context(testHome());
        QVERIFY(!hasErrors(context.validation()));
        const Date monday{2024, 3, 4};
        const Date tuesday{2024, 3, 5};
        const auto a = context.precomputation(monday);
        QCOMPARE(context.precomputation(monday), a); // the same object, not a second build
        QCOMPARE(context.builds(), 1);
        QCOMPARE(a->date(), monday);
        const auto b = context.precomputation(tuesday);
        QVERIFY(b != a);
        QCOMPARE(b->date(), tuesday);
        QCOMPARE(context.precomputation(monday), a); // still kept
        QCOMPARE(context.builds(), 2);
    }

    void forgetsTheLeastRecentlyUsedDate()
    {
        PlanningContext context(testHome());
        std::vector<Date> dates;
        for (int d = 4; d < 4 + int(PlanningContext::kCachedDates) + 1; ++d)
            dates.push_back(Date{2024, 3, d});
        const auto first = context.precomputation(dates.front());
        for (size_t i = 1; i < dates.size(); ++i)
            context.precomputation(dates[i]);
        QCOMPARE(context.builds(), int(dates.size()));
        // The first date was pushed out by the last one: asking again builds it anew.
        QVERIFY(context.precomputation(dates.front()) != first);
        QCOMPARE(context.builds(), int(dates.size()) + 1);
        // The most recent ones are kept.
        context.precomputation(dates.back());
        QCOMPARE(context.builds(), int(dates.size()) + 1);
    }

    void usesTheLearnedBehaviourThatCoversTheFloor()
    {
        const Home home = testHome();
        const int garden = 2;
        const auto learned = learnedIn(home, garden);
        PlanningContext context(home, learned, 7);
        QCOMPARE(context.learned(), std::shared_ptr<const LearnedBehaviour>(learned));
        QVERIFY(!context.learnedSetAside());
        QVERIFY(context.isFor(7, learned));
        QVERIFY(!context.isFor(8, learned));
        QVERIFY(!context.isFor(7, nullptr));
        const auto pre = context.precomputation(Date{2024, 3, 4});
        QCOMPARE(pre->learned().distribution(home.residents.front().id, test::hm(10, 0))[garden], 1.0);
    }

    void setsAsideWhatWasLearnedForOtherRegions()
    {
        // As many regions as before, but one of them is another room now (its id changed): a
        // count would say the table still fits; by id it does not, and the plans use uniform L_l.
        const Home before = testHome();
        const auto learned = learnedIn(before, 2);
        Home after = before;
        const std::string old = after.regions[4].id; // c1, a corridor piece no one lives in
        QCOMPARE(old, std::string("c1"));
        after.regions[4].id = "workshop";
        for (Doorway &d : after.doorways)
            for (std::string &end : d.between)
                if (end == old)
                    end = "workshop";
        QVERIFY(!hasErrors(validate(after)));
        QCOMPARE(after.regions.size(), before.regions.size());
        QVERIFY(learned->covers(before));
        QVERIFY(!learned->covers(after));

        PlanningContext context(after, learned);
        QVERIFY(context.learnedSetAside());
        QVERIFY(!context.learned());
        const auto pre = context.precomputation(Date{2024, 3, 4});
        const Real uniform = 1.0 / Real(after.regions.size());
        QVERIFY(std::abs(pre->learned().distribution(after.residents.front().id, test::hm(10, 0))[2] - uniform) < 1e-12);

        // A room fewer: set aside too.
        Home fewer = before;
        fewer.regions.pop_back();
        QVERIFY(!learned->covers(fewer));
        // Given directly, a Precomputation refuses such a table with a message saying so.
        try {
            Precomputation refused(after, Date{2024, 3, 4}, learned.get());
            QFAIL("a table for other regions was accepted");
        } catch (const InputError &e) {
            QVERIFY(QString::fromStdString(e.what()).contains(QStringLiteral("other regions")));
        }
    }

    void namesTheFaultsOfAnInvalidHome()
    {
        Home home = testHome();
        home.robotStartRegion = "nowhere";
        PlanningContext context(home);
        QVERIFY(hasErrors(context.validation()));
        QCOMPARE(&context.validation(), &context.validation()); // made once
    }
};

QTEST_GUILESS_MAIN(TestPlanningContext)
#include "tst_planningcontext.moc"
