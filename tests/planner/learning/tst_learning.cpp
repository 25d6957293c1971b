// SPEC §15 in the simulator: a world with habits (the same for the same seed, none in the paper's
// world), staff sightings of true positions before a search, and the many days in a home that
// learns: deterministic, and day 1 the same with and without learning.

#include "document/homefile.h"
#include "model/floor.h"
#include "planning/planner.h"
#include "simulation/daysexperiment.h"
#include "simulation/habits.h"
#include "simulation/simulate.h"
#include "simulation/simworld.h"

#include <QTest>

using namespace musb;

namespace {

Home defaultHome()
{
    doc::LoadResult r = doc::loadHomeFile(QStringLiteral(MUSB_FLOORPLANS "/default-home.json"));
    if (!r.ok())
        qFatal("the default home does not load");
    return r.document->home;
}

const Date kMonday = *Date::parse("2024-03-04");

Query someQuery()
{
    Query q;
    q.find = {"r05", "r09", "r17"};
    q.start = 13.5 * 3600;
    q.deadline = q.start + 30 * 60;
    q.date = kMonday;
    return q;
}

} // namespace

class TestLearning : public QObject
{
    Q_OBJECT

private slots:
    void habitsAreTheWorldsSeeds();
    void thePapersWorldHasNone();
    void staffSightingsAreTrueAndBeforeTheSearch();
    void manyDaysAreRepeatable();
};

void TestLearning::habitsAreTheWorldsSeeds()
{
    const Home home = defaultHome();
    const Precomputation pre(home, kMonday);
    const SimWorld world(pre);
    for (std::uint64_t seed : {1, 2, 99}) {
        for (int r = 0; r < world.residentCount(); ++r) {
            const std::vector<Habit> a = drawHabits(world, r, seed), b = drawHabits(world, r, seed);
            QCOMPARE(a.size(), b.size());
            QVERIFY(a.size() >= 1 && a.size() <= 3);
            for (size_t i = 0; i < a.size(); ++i) {
                QCOMPARE(a[i].region, b[i].region);
                QCOMPARE(a[i].window.start, b[i].window.start);
                QCOMPARE(a[i].weekdays, b[i].weekdays);
                // Never her own room nor another's; a window of 1–3 h from 10:00 to 16:00; a weekday.
                QVERIFY(a[i].region != world.resident(r).room);
                QVERIFY(pre.floor().classOf(a[i].region) != pre.floor().classOf(world.resident(r).room));
                QVERIFY(a[i].window.start >= 10 * 3600 && a[i].window.start <= 16 * 3600);
                QVERIFY(a[i].window.end - a[i].window.start >= 3600 && a[i].window.end - a[i].window.start <= 3 * 3600);
                QVERIFY(a[i].weekdays != 0 && a[i].weekdays < 128);
            }
        }
    }
    // Another seed, other habits for someone.
    bool differs = false;
    for (int r = 0; r < world.residentCount() && !differs; ++r)
        differs = drawHabits(world, r, 1).front().region != drawHabits(world, r, 2).front().region;
    QVERIFY(differs);
}

void TestLearning::thePapersWorldHasNone()
{
    // The same run in the paper's world twice is the same; with habits it is another day.
    const Home home = defaultHome();
    const Precomputation pre(home, kMonday);
    SimulationOptions paper = SimulationOptions::forHome(home);
    SimulationOptions habits = paper;
    habits.residents.habits = true;
    habits.residents.habitStrength = 1.0;
    const auto trace = [&](const SimulationOptions &o) {
        SimulationOptions traced = o;
        traced.traceInterval = 60;
        const SimulationResult r = simulate(pre, someQuery(), "wiw", 7, traced);
        std::vector<RegionIndex> where;
        for (const TraceFrame &f : r.trace)
            where.insert(where.end(), f.residentRegions.begin(), f.residentRegions.end());
        return where;
    };
    QCOMPARE(trace(paper), trace(paper));
    QVERIFY(trace(paper) != trace(habits));
    QCOMPARE(trace(habits), trace(habits));
}

void TestLearning::staffSightingsAreTrueAndBeforeTheSearch()
{
    const Home home = defaultHome();
    const Precomputation pre(home, kMonday);
    SimulationOptions o = SimulationOptions::forHome(home);
    const SimulationResult without = simulate(pre, someQuery(), "musb-belief", 3, o);
    QVERIFY(without.query.seen.empty());
    o.staffSightings = 5;
    for (std::uint64_t seed : {1, 2, 3, 4, 5}) {
        const SimulationResult r = simulate(pre, someQuery(), "musb-belief", seed, o);
        QVERIFY(r.query.seen.size() <= 5);
        QVERIFY(!r.query.seen.empty());
        for (const Detection &d : r.query.seen) {
            QVERIFY(d.time >= someQuery().start - o.warmup && d.time < someQuery().start);
            QVERIFY(pre.floor().indexOf(d.region) >= 0);
            QVERIFY(home.residentIndex(d.resident) >= 0);
            QCOMPARE(d.source, DetectionSource::Staff);
        }
    }
}

void TestLearning::manyDaysAreRepeatable()
{
    const Home home = defaultHome();
    DaysExperimentOptions o;
    o.first = kMonday;
    o.days = 2;
    o.grid.strategies = {"musb-belief", "wiw"};
    o.grid.ns = {5};
    o.grid.deadlinesMin = {30};
    o.grid.runs = 4;
    o.grid.threads = 2;
    o.grid.simulation = SimulationOptions::forHome(home);
    o.grid.simulation.residents.habits = true;
    const DaysExperimentResult a = runDays(home, o);
    o.grid.threads = 1;
    const DaysExperimentResult b = runDays(home, o);
    QCOMPARE(a.days.size(), size_t(2));
    QCOMPARE(a.strategies.back(), learnedName("musb-belief"));
    for (size_t d = 0; d < a.days.size(); ++d) {
        QCOMPARE(a.days[d].rows.size(), size_t(3));
        for (size_t i = 0; i < a.days[d].rows.size(); ++i) {
            QCOMPARE(a.days[d].rows[i].strategy, b.days[d].rows[i].strategy);
            QCOMPARE(a.days[d].rows[i].successRate, b.days[d].rows[i].successRate);
            QCOMPARE(a.days[d].rows[i].censoredTimeMin, b.days[d].rows[i].censoredTimeMin);
        }
        QVERIFY(a.days[d].sightings > 0);
        QVERIFY(a.days[d].missedLooks > 0);
    }
    // Day 1 knows nothing yet: with and without learning the same.
    QCOMPARE(a.days[0].rows[0].successRate, a.days[0].rows[2].successRate);
    QCOMPARE(a.days[0].rows[0].censoredTimeMin, a.days[0].rows[2].censoredTimeMin);
    // The nights taught something.
    QVERIFY(!a.learned.residents().empty());
    QCOMPARE(a.learned.daysSeen(Weekday::Mon), 1);
    QCOMPARE(a.learned.daysSeen(Weekday::Tue), 1);
}

QTEST_GUILESS_MAIN(TestLearning)
#include "tst_learning.moc"
