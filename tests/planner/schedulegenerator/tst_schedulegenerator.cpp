// The schedule generator (paper §3, SPEC §7): meals, one activity, 2–4 appointments, no overlaps.

#include "../../issuestext.h"
#include "../plannertesthomes.h"

#include "simulation/floorgenerator.h"
#include "simulation/schedulegenerator.h"
#include "model/validation.h"

#include <QTest>

#include <set>

using namespace musb;
using musb::test::describe;
using musb::test::doorway;
using musb::test::rectangle;

namespace {

constexpr Seconds H = 3600;
constexpr Seconds M = 60;

bool isMeal(const ScheduleItem &i)
{
    return i.title == "Breakfast" || i.title == "Lunch" || i.title == "Dinner";
}

/// A floor with nothing but a corridor, a lounge and private rooms: the fallbacks must cope.
Home bareHome()
{
    Home home;
    home.name = "Bare";
    home.classes = {{"lounge", "Lounge", 0.5, false, ""}, {"corridor", "Corridor", 0.1, false, ""},
                    {"bedroom", "Bedroom", 0.0, true, ""}};
    home.robotStartRegion = "lounge";
    home.regions.push_back({"lounge", "Lounge", "lounge", rectangle(0, 0, 6, 5), true, {}});
    home.regions.push_back({"hall", "Hall", "corridor", rectangle(6, 0, 16, 2), true, {}});
    for (int i = 0; i < 3; ++i) {
        const std::string id = "b" + std::to_string(i + 1);
        home.regions.push_back({id, "Bedroom", "bedroom", rectangle(6 + 3 * i, 2, 9 + 3 * i, 6), true, {}});
        home.doorways.push_back(doorway("d-" + id, id, "hall", Point(7 + 3 * i, 2), Point(8 + 3 * i, 2)));
    }
    home.doorways.push_back(doorway("d-lounge", "lounge", "hall", Point(6, 0.5), Point(6, 1.5)));
    return home;
}

Home withoutResidents(Home home)
{
    home.residents.clear();
    return home;
}

} // namespace

class TestScheduleGenerator final : public QObject
{
    Q_OBJECT

private slots:
    void sameSeedSameSchedules();
    void differentSeedDifferentSchedules();
    void everyDayHasItsParts_data();
    void everyDayHasItsParts();
    void afternoonHasARealisticMix();
    void appointmentsAreInFittingRooms();
    void fallbacksOnABareFloor();
    void existingResidentsAreKept();
    void schedulesPassValidation_data();
    void schedulesPassValidation();
};

void TestScheduleGenerator::sameSeedSameSchedules()
{
    const Home home = withoutResidents(generateDefaultHome(1));
    const auto a = generateSchedules(home, {7, true});
    const auto b = generateSchedules(home, {7, true});
    QCOMPARE(a.size(), size_t(25));
    for (size_t r = 0; r < a.size(); ++r) {
        QCOMPARE(a[r].name, b[r].name);
        QCOMPARE(a[r].schedule.size(), b[r].schedule.size());
        for (size_t i = 0; i < a[r].schedule.size(); ++i) {
            QCOMPARE(a[r].schedule[i].start, b[r].schedule[i].start);
            QCOMPARE(a[r].schedule[i].end, b[r].schedule[i].end);
            QCOMPARE(a[r].schedule[i].region, b[r].schedule[i].region);
            QCOMPARE(a[r].schedule[i].title, b[r].schedule[i].title);
        }
    }
}

void TestScheduleGenerator::differentSeedDifferentSchedules()
{
    const Home home = withoutResidents(generateDefaultHome(1));
    const auto a = generateSchedules(home, {1, true});
    const auto b = generateSchedules(home, {2, true});
    int differing = 0;
    for (size_t r = 0; r < a.size(); ++r) {
        bool same = a[r].schedule.size() == b[r].schedule.size();
        for (size_t i = 0; same && i < a[r].schedule.size(); ++i)
            same = a[r].schedule[i].start == b[r].schedule[i].start && a[r].schedule[i].region == b[r].schedule[i].region;
        differing += !same;
    }
    // Seven non-meal draws per resident: two seeds agreeing on a whole day is all but impossible.
    QVERIFY2(differing >= 20, qPrintable(QString::number(differing)));
}

void TestScheduleGenerator::everyDayHasItsParts_data()
{
    QTest::addColumn<quint64>("seed");
    for (quint64 seed : {1ULL, 2ULL, 3ULL, 42ULL, 1234567ULL})
        QTest::newRow(qPrintable(QString::number(seed))) << seed;
}

void TestScheduleGenerator::everyDayHasItsParts()
{
    QFETCH(quint64, seed);
    const Home home = withoutResidents(generateDefaultHome(1));
    const auto residents = generateSchedules(home, {seed, true});
    QCOMPARE(residents.size(), size_t(25));
    for (const Resident &p : residents) {
        const QByteArray who = QByteArray::fromStdString(p.id);
        int meals = 0, activities = 0, appointments = 0;
        for (const ScheduleItem &i : p.schedule) {
            QVERIFY2(home.findRegion(i.region), who);
            QVERIFY2(i.days.empty() && !i.date, who); // daily
            QVERIFY(!i.title.empty());
            if (isMeal(i)) {
                ++meals;
                QCOMPARE(i.region, std::string("dining"));
                QVERIFY(i.available);
                const Seconds start = i.title == "Breakfast" ? 8 * H : i.title == "Lunch" ? 12 * H : 18 * H;
                QCOMPARE(i.start, start);
                QCOMPARE(i.end, start + H);
            } else if (i.available) {
                ++activities;
                QCOMPARE(i.end - i.start, H);
                QVERIFY2(i.start >= 9 * H && i.end <= 21 * H, who);
                const std::string cls = home.findRegion(i.region)->classId;
                QVERIFY2(cls == "common" || cls == "garden", who);
            } else {
                ++appointments;
                QVERIFY2(i.end - i.start >= 20 * M && i.end - i.start <= 90 * M, who);
                QVERIFY2(i.start >= 7 * H && i.end <= 21 * H + 30 * M, who);
            }
        }
        QCOMPARE(meals, 3);
        QCOMPARE(activities, 1);
        QVERIFY2(appointments >= 2 && appointments <= 4, who);
        for (size_t a = 0; a < p.schedule.size(); ++a)
            for (size_t b = a + 1; b < p.schedule.size(); ++b) {
                const ScheduleItem &x = p.schedule[a], &y = p.schedule[b];
                QVERIFY2(x.end <= y.start || y.end <= x.start, who); // [start, end) do not overlap
            }
        for (size_t a = 0; a + 1 < p.schedule.size(); ++a)
            QVERIFY(p.schedule[a].start < p.schedule[a + 1].start); // sorted
    }
}

void TestScheduleGenerator::afternoonHasARealisticMix()
{
    // The paper's queries run from 13:30 to the 16:00 Bingo: at any time then, some residents are
    // at an activity, some must not be disturbed and some have spare time; and several spend the
    // afternoon in the garden or the games room.
    for (quint64 seed : {1ULL, 2ULL, 3ULL, 4ULL, 5ULL}) {
        const auto residents = generateSchedules(withoutResidents(generateDefaultHome(1)), {seed, true});
        std::set<std::string> outAndAbout;
        for (Seconds t = 14 * H; t <= 15 * H + 30 * M; t += 30 * M) {
            int active = 0, unavailable = 0;
            for (const Resident &p : residents)
                for (const ScheduleItem &i : p.schedule)
                    if (i.start <= t && t < i.end) {
                        active += i.available;
                        unavailable += !i.available;
                        if (i.available && (i.region == "garden" || i.region == "games"))
                            outAndAbout.insert(p.id);
                    }
            const QByteArray at = QByteArray::fromStdString(formatTimeOfDay(t)) + " seed " + QByteArray::number(seed);
            QVERIFY2(active >= 2, at);
            QVERIFY2(unavailable >= 2, at);
            QVERIFY2(int(residents.size()) - active - unavailable >= 5, at); // spare time
        }
        QVERIFY2(outAndAbout.size() >= 3, qPrintable(QString::number(outAndAbout.size())));
    }
}

void TestScheduleGenerator::appointmentsAreInFittingRooms()
{
    const Home home = generateDefaultHome(1);
    const std::map<std::string, std::set<std::string>> fitting{
        {"Shower", {"shower"}}, {"Hairdresser", {"shower"}}, {"Doctor's visit", {"nurse"}},
        {"Physiotherapy", {"nurse"}}, {"Medication and wound care", {"nurse"}}, {"Family visit", {"visit"}},
        {"Nap", {"own"}}, {"Phone call with family", {"own"}}};
    std::set<std::string> seen;
    for (const Resident &p : generateSchedules(withoutResidents(home), {3, true}))
        for (const ScheduleItem &i : p.schedule) {
            if (i.available)
                continue;
            QVERIFY2(fitting.count(i.title), i.title.c_str());
            const std::string cls = i.region == p.room ? "own" : home.findRegion(i.region)->classId;
            QVERIFY2(fitting.at(i.title).count(cls), (i.title + " in " + i.region).c_str());
            seen.insert(i.title);
        }
    QVERIFY(seen.size() >= 6); // a varied day across 25 residents
}

void TestScheduleGenerator::fallbacksOnABareFloor()
{
    const Home home = bareHome();
    const auto residents = generateSchedules(home, {5, true});
    QCOMPARE(residents.size(), size_t(3));
    QCOMPARE(residents[0].id, std::string("r01"));
    QCOMPARE(residents[2].room, std::string("b3"));
    for (const Resident &p : residents) {
        QVERIFY(p.schedule.size() >= 6);
        for (const ScheduleItem &i : p.schedule) {
            if (i.available || i.title == "Family visit")
                QCOMPARE(i.region, std::string("lounge")); // meals, activity, visits: the only common room
            else
                QCOMPARE(i.region, p.room); // no shower room or nurse station: the own room
        }
    }
    Home withSchedules = home;
    withSchedules.residents = residents;
    QVERIFY2(!hasErrors(validate(withSchedules)), qPrintable(describe(validate(withSchedules))));
}

void TestScheduleGenerator::existingResidentsAreKept()
{
    Home home = generateDefaultHome(1);
    home.residents.resize(2);
    home.residents[0].name = "Ada L.";
    home.residents[1].absent.push_back({Date{2024, 5, 1}, Date{2024, 5, 3}, "holiday"});
    const auto residents = generateSchedules(home, {9, true});
    QCOMPARE(residents.size(), size_t(2));
    QCOMPARE(residents[0].name, std::string("Ada L."));
    QCOMPARE(residents[0].room, std::string("p01"));
    QCOMPARE(residents[1].absent.size(), size_t(1));
    QVERIFY(residents[0].schedule.size() >= 6);
}

void TestScheduleGenerator::schedulesPassValidation_data()
{
    QTest::addColumn<int>("rooms");
    QTest::newRow("default home") << 0;
    QTest::newRow("synthetic 40") << 40;
    QTest::newRow("synthetic 500") << 500;
}

void TestScheduleGenerator::schedulesPassValidation()
{
    QFETCH(int, rooms);
    const Home home = rooms == 0 ? generateDefaultHome(11) : generateSyntheticHome(rooms, 11);
    const Issues issues = validate(home);
    QVERIFY2(!hasErrors(issues), qPrintable(describe(issues)));
    std::set<std::string> names;
    for (const Resident &p : home.residents)
        names.insert(p.name);
    QCOMPARE(names.size(), home.residents.size()); // every name once
}

QTEST_GUILESS_MAIN(TestScheduleGenerator)
#include "tst_schedulegenerator.moc"
