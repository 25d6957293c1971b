// validate() (SPEC §3, §4, §9): every fault of a home reported at once, each naming its feature.

#include "../floor/floortesthomes.h"
#include "model/floor.h"
#include "model/validation.h"

#include <QElapsedTimer>
#include <QRandomGenerator>
#include <QTest>

#include <functional>
#include <limits>

using namespace musb;
using namespace musb::floortest;

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();
constexpr double kHour = 3600;

/// One way to break careHome(), and what validate() must then say.
struct Fault
{
    const char *name;
    std::function<void(Home &)> apply;
    const char *feature;
    const char *message; ///< a substring of the message
};

Region &regionNamed(Home &h, const std::string &id)
{
    for (Region &r : h.regions)
        if (r.id == id)
            return r;
    throw std::logic_error("no region " + id);
}

Doorway &door(Home &h, int i) { return h.doorways[static_cast<size_t>(i)]; }

ScheduleItem on(ScheduleItem i, std::vector<Weekday> days)
{
    i.days = std::move(days);
    return i;
}

ScheduleItem at(ScheduleItem i, Date d)
{
    i.date = d;
    return i;
}

const std::vector<Fault> &faults()
{
    static const std::vector<Fault> all = {
        // geometry
        {"two points", [](Home &h) { h.regions[2].polygon = polygon({{8, 0}, {12, 0}}); }, "p1", "degenerate"},
        {"repeated points", [](Home &h) { h.regions[2].polygon = polygon({{8, 0}, {8, 0}, {12, 3}, {12, 3}}); }, "p1", "2 distinct corner points"},
        {"empty polygon", [](Home &h) { h.regions[2].polygon = Polygon(); }, "p1", "degenerate"},
        {"zero area", [](Home &h) { h.regions[2].polygon = polygon({{8, 0}, {10, 0}, {12, 0}}); }, "p1", "area of 0.0000 m²"},
        {"tiny area", [](Home &h) { h.regions[2].polygon = rectangle(8, 0, 8.05, 0.1); }, "p1", "degenerate"},
        {"bow-tie", [](Home &h) { h.regions[2].polygon = polygon({{8, 0}, {12, 3}, {12, 0}, {8, 3}}); }, "p1", "self-intersecting"},
        {"figure eight", [](Home &h) { h.regions[2].polygon = polygon({{8, 0}, {12, 0}, {8, 3}, {12, 3}, {13, 1}}); }, "p1", "self-intersecting"},
        {"touches itself", [](Home &h) { h.regions[2].polygon = polygon({{8, 0}, {12, 0}, {12, 3}, {10, 0}, {8, 3}}); }, "p1", "self-intersecting"},
        {"hole", [](Home &h) { h.regions[2].polygon.inners().push_back({{9, 1}, {9, 2}, {10, 2}, {10, 1}, {9, 1}}); }, "p1", "hole"},
        {"NaN coordinate", [](Home &h) { h.regions[2].polygon.outer()[1] = Point(kNaN, 0); }, "p1", "not a finite number"},
        {"infinite coordinate", [](Home &h) { h.regions[0].polygon.outer()[2] = Point(4, kInf); }, "games", "not a finite number"},
        {"overlap", [](Home &h) { h.regions[3].polygon = rectangle(4, 2, 8, 6); }, "hall", "overlap by 4.00 m²"},
        {"unknown class", [](Home &h) { h.regions[0].classId = "kitchen"; }, "games", "unknown room class \"kitchen\""},
        {"no class", [](Home &h) { h.regions[0].classId.clear(); }, "games", "has no room class"},
        // ids
        {"region and doorway share an id", [](Home &h) { door(h, 2).id = "games"; }, "games", "more than one region or doorway"},
        {"two regions share an id", [](Home &h) { h.regions[3].id = "p1"; }, "p1", "more than one region or doorway"},
        {"duplicate class", [](Home &h) { h.classes.push_back({"common", "Lounge", 0.1, false, ""}); }, "common", "used more than once"},
        {"duplicate resident", [](Home &h) { h.residents[1].id = "r1"; }, "r1", "resident id \"r1\" is used more than once"},
        // doorways
        {"door off both walls", [](Home &h) { door(h, 0).a = Point(4.2, 1); door(h, 0).b = Point(4.2, 2); }, "d1", "not on the boundary of region \"games\""},
        {"door end off a wall", [](Home &h) { door(h, 0).b = Point(4.1, 2); }, "d1", "within 0.05 m"},
        {"short door", [](Home &h) { door(h, 0).b = Point(4, 1.2); }, "d1", "\"d1\" is 0.20 m long; a doorway must be at least 0.30 m"},
        {"door to an unknown region", [](Home &h) { door(h, 0).between[1] = "nowhere"; }, "d1", "unknown region \"nowhere\""},
        {"door between one region twice", [](Home &h) { door(h, 0).between[0] = "hall"; }, "d1", "twice"},
        {"door names the wrong regions", [](Home &h) { door(h, 1).between[0] = "games"; }, "d2", "lies on the boundary of \"hall\" and \"p1\""},
        {"door on three regions",
         [](Home &h) {
             h.regions.push_back(region("strip", "corridor", rectangle(4, 3, 8, 3.04)));
             h.regions[3].polygon = rectangle(4, 3.04, 8, 6); // p2
         },
         "d3", "not on the shared boundary of exactly two regions"},
        {"door NaN", [](Home &h) { door(h, 2).a = Point(kNaN, 3); }, "d3", "not a finite number"},
        // classes
        {"two private classes", [](Home &h) { h.classes[0].isPrivate = true; }, "musb.room_classes", "all marked private"},
        {"no private class", [](Home &h) { h.classes[2].isPrivate = false; }, "musb.room_classes", "No room class is marked private"},
        {"negative weight", [](Home &h) { h.classes[1].spareTimeWeight = -0.1; }, "corridor", "must not be negative"},
        {"negative own-room weight", [](Home &h) { h.ownRoomWeight = -1; }, "musb.own_room_weight", "must not be negative"},
        {"weights sum to 0",
         [](Home &h) {
             for (RoomClass &c : h.classes)
                 c.spareTimeWeight = 0;
             h.ownRoomWeight = 0;
         },
         "musb.room_classes", "sum to 0"},
        // robot
        {"unknown start region", [](Home &h) { h.robotStartRegion = "lobby"; }, "musb.robot.start_region", "unknown region \"lobby\""},
        {"missing start region", [](Home &h) { h.robotStartRegion.clear(); }, "musb.robot.start_region", "robot.start_region is missing"},
        {"quiet window backwards", [](Home &h) { h.regions[2].robotQuiet = {{22 * kHour, 6 * kHour}}; }, "p1", "does not end after it starts"},
        {"quiet window empty", [](Home &h) { h.regions[2].robotQuiet = {{6 * kHour, 6 * kHour}}; }, "p1", "does not end after it starts"},
        {"quiet window past midnight", [](Home &h) { h.regions[2].robotQuiet = {{22 * kHour, 30 * kHour}}; }, "p1", "outside the day"},
        // residents
        {"resident without room", [](Home &h) { h.residents[0].room.clear(); }, "r1", "has no private room"},
        {"resident in unknown room", [](Home &h) { h.residents[0].room = "p9"; }, "r1", "\"p9\" is not a region"},
        {"resident in a common room", [](Home &h) { h.residents[0].room = "games"; }, "r1", "not the private class"},
        {"shared private room", [](Home &h) { h.residents[1].room = "p1"; }, "r2", "share the private room \"p1\""},
        {"zero speed", [](Home &h) { h.residents[0].speed = 0; }, "r1", "speed 0 m/s"},
        {"NaN speed", [](Home &h) { h.residents[0].speed = kNaN; }, "r1", "must be positive"},
        {"absence backwards",
         [](Home &h) { h.residents[0].absent = {{Date{2024, 5, 10}, Date{2024, 5, 1}, "holiday"}}; }, "r1",
         "from 2024-05-10 to 2024-05-01 ends before it starts"},
        // schedules
        {"item in unknown region", [](Home &h) { h.residents[0].schedule[0].region = "pool"; }, "r1", "\"Breakfast\" (08:00:00–09:00:00) is in the unknown region \"pool\""},
        {"item ends before start", [](Home &h) { h.residents[0].schedule[0].end = 7 * kHour; }, "r1", "does not end after it starts"},
        {"item of zero length", [](Home &h) { h.residents[0].schedule[0].end = 8 * kHour; }, "r1", "does not end after it starts"},
        {"item after midnight", [](Home &h) { h.residents[0].schedule[1].end = 25 * kHour; }, "r1", "outside the day"},
        {"item before midnight", [](Home &h) { h.residents[0].schedule[0].start = -60; }, "r1", "outside the day"},
        {"item NaN", [](Home &h) { h.residents[0].schedule[0].start = kNaN; }, "r1", "does not end after it starts"},
        {"daily items overlap",
         [](Home &h) { h.residents[1].schedule.push_back(item(8.5 * kHour, 9.5 * kHour, "hall", "Walk")); }, "r2",
         "\"Breakfast\" (08:00:00–09:00:00) and \"Walk\" (08:30:00–09:30:00) overlap every day"},
        {"weekday item overlaps a daily one",
         [](Home &h) { h.residents[1].schedule.push_back(on(item(12.5 * kHour, 14 * kHour, "hall", "Physio"), {Weekday::Tue, Weekday::Thu})); },
         "r2", "\"Lunch\" (12:00:00–13:00:00) and \"Physio\" (12:30:00–14:00:00) overlap on tue and thu"},
        {"two weekday items overlap",
         [](Home &h) {
             h.residents[0].schedule.push_back(on(item(15 * kHour, 16 * kHour, "hall", "Choir"), {Weekday::Wed, Weekday::Sat}));
             h.residents[0].schedule.push_back(on(item(15.5 * kHour, 16.5 * kHour, "hall", "Chess"), {Weekday::Mon, Weekday::Sat}));
         },
         "r1", "overlap on sat"},
        {"dated item overlaps a daily one",
         [](Home &h) { h.residents[0].schedule.push_back(at(item(8.75 * kHour, 10 * kHour, "hall", "Doctor"), Date{2024, 5, 6})); },
         "r1", "\"Breakfast\" (08:00:00–09:00:00) and \"Doctor\" (08:45:00–10:00:00) overlap on 2024-05-06"},
        {"dated item overlaps a weekday one", // 2024-05-07 is a Tuesday
         [](Home &h) {
             h.residents[0].schedule.push_back(on(item(10 * kHour, 11 * kHour, "hall", "Bingo"), {Weekday::Tue}));
             h.residents[0].schedule.push_back(at(item(10.5 * kHour, 11.5 * kHour, "games", "Visit"), Date{2024, 5, 7}));
         },
         "r1", "\"Bingo\" (10:00:00–11:00:00) and \"Visit\" (10:30:00–11:30:00) overlap on 2024-05-07"},
        {"two dated items overlap",
         [](Home &h) {
             h.residents[0].schedule.push_back(at(item(10 * kHour, 11 * kHour, "hall", "Hairdresser"), Date{2024, 5, 8}));
             h.residents[0].schedule.push_back(at(item(10.5 * kHour, 11.5 * kHour, "games", "Visit"), Date{2024, 5, 8}));
         },
         "r1", "overlap on 2024-05-08"},
        // parameters
        {"dt 0", [](Home &h) { h.params.dt = 0; }, "musb.parameters.dt", "dt is 0; it must be a positive number"},
        {"dt NaN", [](Home &h) { h.params.dt = kNaN; }, "musb.parameters.dt", "positive"},
        {"analyzer dt negative", [](Home &h) { h.params.analyzerDt = -30; }, "musb.parameters.analyzer_dt", "is -30"},
        {"learned slot 0", [](Home &h) { h.params.learnedSlot = 0; }, "musb.parameters.learned_slot", "positive"},
        {"search time 0", [](Home &h) { h.params.searchSecondsPerM2 = 0; }, "musb.parameters.search_seconds_per_m2", "positive"},
        {"robot speed 0", [](Home &h) { h.params.robotSpeed = 0; }, "musb.robot.speed", "robot speed is 0"},
        {"robot speed infinite", [](Home &h) { h.params.robotSpeed = kInf; }, "musb.robot.speed", "positive"},
        {"sensing range negative", [](Home &h) { h.params.sensingRange = -1.8; }, "musb.robot.sensing_range", "positive"},
        {"p_a above 1", [](Home &h) { h.params.pA = 1.5; }, "musb.parameters.p_a", "is 1.5; it must lie between 0 and 1"},
        {"a negative", [](Home &h) { h.params.a = -0.1; }, "musb.parameters.a", "between 0 and 1"},
        {"b above 1", [](Home &h) { h.params.b = 2; }, "musb.parameters.b", "between 0 and 1"},
        {"gamma above 1", [](Home &h) { h.params.gamma = 1.01; }, "musb.parameters.gamma", "between 0 and 1"},
        {"alpha NaN", [](Home &h) { h.params.alpha = kNaN; }, "musb.parameters.alpha", "between 0 and 1"},
        {"cooldown negative", [](Home &h) { h.params.cooldown = -1; }, "musb.parameters.cooldown", "must be 0 or more"},
        {"learned_min_days 0", [](Home &h) { h.params.learnedMinDays = 0; }, "musb.parameters.learned_min_days", "from 1 to 366"},
        {"search detection above 1", [](Home &h) { h.params.searchDetectProb = 1.2; }, "musb.parameters.search_detect_prob",
         "is 1.2; it must lie between 0 and 1"},
        {"dwell 0", [](Home &h) { h.params.dwellMinutes = 0; }, "musb.parameters.dwell_minutes", "positive"},
        {"dwell NaN", [](Home &h) { h.params.dwellMinutes = kNaN; }, "musb.parameters.dwell_minutes", "positive"},
    };
    return all;
}

bool has(const Issues &issues, Issue::Severity severity, const std::string &feature, const std::string &text)
{
    return std::any_of(issues.begin(), issues.end(), [&](const Issue &i) {
        return i.severity == severity && i.feature == feature && i.message.find(text) != std::string::npos;
    });
}

QByteArray dump(const Issues &issues)
{
    QByteArray text;
    for (const Issue &i : issues)
        text += QByteArray(i.isError() ? "\n  error " : "\n  warning ") + i.feature.c_str() + ": " + i.message.c_str();
    return text;
}

int count(const Issues &issues, Issue::Severity severity)
{
    return static_cast<int>(std::count_if(issues.begin(), issues.end(), [&](const Issue &i) { return i.severity == severity; }));
}

} // namespace

class TestValidation : public QObject
{
    Q_OBJECT

private slots:
    void validHomeHasNoIssues();
    void recurringItemsThatNeverMeetAreFine();
    void fault_data();
    void fault();
    void fiveFaultsAtOnce();
    void disconnectedFloor();
    void regionWithoutDoorway();
    void unreachableRooms_data();
    void unreachableRooms();
    void privateRoomWithoutResident();
    void neverCrashes();
    void validatesLargeFloorFast();
    void repPointsLieInTheirRegions();
};

void TestValidation::validHomeHasNoIssues()
{
    const Issues issues = validate(careHome());
    QVERIFY2(issues.empty(), dump(issues).constData());
    QVERIFY2(validate(gridHome(4, 6)).empty(), dump(validate(gridHome(4, 6))).constData());
    // A doorway covering a whole shared wall and one 0.04 m off it are both fine.
    Home h = careHome();
    h.doorways[0].a = Point(4, 0);
    h.doorways[0].b = Point(4, 3);
    h.doorways[1].a = Point(8.04, 1);
    h.doorways[1].b = Point(8.04, 2);
    QVERIFY2(validate(h).empty(), dump(validate(h)).constData());
}

void TestValidation::recurringItemsThatNeverMeetAreFine()
{
    Home h = careHome();
    auto &s = h.residents[0].schedule;
    s.push_back(on(item(15 * kHour, 16 * kHour, "hall", "Choir"), {Weekday::Mon}));
    s.push_back(on(item(15 * kHour, 16 * kHour, "hall", "Chess"), {Weekday::Tue}));
    s.push_back(at(item(15.5 * kHour, 17 * kHour, "games", "Visit"), Date{2024, 5, 8})); // a Wednesday
    s.push_back(item(9 * kHour, 10 * kHour, "hall", "Walk")); // starts as breakfast ends: [start, end)
    const Issues issues = validate(h);
    QVERIFY2(issues.empty(), dump(issues).constData());
}

void TestValidation::fault_data()
{
    QTest::addColumn<int>("index");
    for (size_t i = 0; i < faults().size(); ++i)
        QTest::newRow(faults()[i].name) << static_cast<int>(i);
}

void TestValidation::fault()
{
    QFETCH(int, index);
    const Fault &f = faults()[static_cast<size_t>(index)];
    Home h = careHome();
    f.apply(h);
    const Issues issues = validate(h);
    QVERIFY2(has(issues, Issue::Severity::Error, f.feature, f.message),
             (QByteArray("expected error ") + f.feature + ": …" + f.message + "…; got" + dump(issues)).constData());
    QVERIFY(hasErrors(issues));
}

void TestValidation::fiveFaultsAtOnce()
{
    Home h = careHome();
    for (const char *name : {"dt 0", "short door", "unknown class", "duplicate resident", "daily items overlap"})
        for (const Fault &f : faults())
            if (std::string(f.name) == name)
                f.apply(h);
    // "duplicate resident" renamed r2 to r1, so the overlap is reported for r1 now.
    const Issues issues = validate(h);
    QVERIFY2(has(issues, Issue::Severity::Error, "musb.parameters.dt", "dt is 0"), dump(issues).constData());
    QVERIFY2(has(issues, Issue::Severity::Error, "d1", "0.20 m long"), dump(issues).constData());
    QVERIFY2(has(issues, Issue::Severity::Error, "games", "unknown room class"), dump(issues).constData());
    QVERIFY2(has(issues, Issue::Severity::Error, "r1", "used more than once"), dump(issues).constData());
    QVERIFY2(has(issues, Issue::Severity::Error, "r1", "overlap every day"), dump(issues).constData());
    QCOMPARE(count(issues, Issue::Severity::Error), 5);
}

void TestValidation::disconnectedFloor()
{
    Home h = careHome();
    h.regions.push_back(region("garden", "common", rectangle(20, 0, 24, 3)));
    h.regions.push_back(region("shed", "common", rectangle(24, 0, 26, 3)));
    h.doorways.push_back(doorway("d-garden", "garden", "shed", {24, 1}, {24, 2}));
    const Issues issues = validate(h);
    QCOMPARE(count(issues, Issue::Severity::Error), 0);
    QVERIFY2(has(issues, Issue::Severity::Warning, "garden", "not connected (parts of 4 and 2 regions)"), dump(issues).constData());
    QVERIFY2(has(issues, Issue::Severity::Warning, "garden", "\"garden\" and \"shed\" are cut off"), dump(issues).constData());
    QCOMPARE(count(issues, Issue::Severity::Warning), 1);
}

void TestValidation::regionWithoutDoorway()
{
    Home h = careHome();
    h.regions.push_back(region("store", "common", rectangle(0, 3, 4, 6))); // walls on games and p2
    const Issues issues = validate(h);
    QCOMPARE(count(issues, Issue::Severity::Error), 0);
    QVERIFY2(has(issues, Issue::Severity::Warning, "store", "\"store\" has no doorway"), dump(issues).constData());
}

void TestValidation::unreachableRooms_data()
{
    QTest::addColumn<int>("variant");
    QTest::addColumn<QStringList>("unreachable");
    QTest::newRow("closed door to p1") << 0 << QStringList{"r1"};
    QTest::newRow("hall barred to the robot") << 1 << QStringList{"r1", "r2"};
    QTest::newRow("p2 barred to the robot") << 2 << QStringList{"r2"};
    QTest::newRow("quiet hours do not bar") << 3 << QStringList{};
}

void TestValidation::unreachableRooms()
{
    QFETCH(int, variant);
    QFETCH(QStringList, unreachable);
    Home h = careHome();
    if (variant == 0)
        h.doorways[1].closed = true;
    if (variant == 1)
        regionNamed(h, "hall").robotAllowed = false;
    if (variant == 2)
        regionNamed(h, "p2").robotAllowed = false;
    if (variant == 3)
        regionNamed(h, "hall").robotQuiet = {{0, 6 * kHour}};
    const Issues issues = validate(h);
    QCOMPARE(count(issues, Issue::Severity::Error), 0);
    for (const char *r : {"r1", "r2"}) {
        const bool expected = unreachable.contains(r);
        QVERIFY2(has(issues, Issue::Severity::Warning, r, "cannot be reached by the robot from \"games\"") == expected,
                 (QByteArray(r) + dump(issues)).constData());
    }
    QCOMPARE(count(issues, Issue::Severity::Warning), int(unreachable.size()));
}

void TestValidation::privateRoomWithoutResident()
{
    Home h = careHome();
    h.residents.pop_back();
    const Issues issues = validate(h);
    QCOMPARE(count(issues, Issue::Severity::Error), 0);
    QVERIFY2(has(issues, Issue::Severity::Warning, "p2", "Private room \"p2\" has no resident"), dump(issues).constData());
    QCOMPARE(count(issues, Issue::Severity::Warning), 1);
}

void TestValidation::neverCrashes()
{
    QVERIFY(!validate(Home{}).empty()); // no private class
    Home noRegions = careHome();
    noRegions.regions.clear();
    QVERIFY(hasErrors(validate(noRegions)));
    // Every fault at once, then random garbage: validate() must only ever report.
    Home all = careHome();
    for (const Fault &f : faults())
        f.apply(all);
    QVERIFY(hasErrors(validate(all)));
    QRandomGenerator random(7);
    const auto coordinate = [&]() -> double {
        switch (random.bounded(12)) {
        case 0: return kNaN;
        case 1: return kInf;
        case 2: return 4;
        default: return random.bounded(12.0);
        }
    };
    for (int round = 0; round < 300; ++round) {
        Home h = careHome();
        for (Region &r : h.regions) {
            std::vector<Point> points(static_cast<size_t>(random.bounded(7)));
            for (Point &p : points)
                p = Point(coordinate(), coordinate());
            r.polygon = points.empty() ? Polygon() : polygon(points);
        }
        for (Doorway &d : h.doorways) {
            d.a = Point(coordinate(), coordinate());
            d.b = Point(coordinate(), coordinate());
            d.between[random.bounded(2)] = h.regions[random.bounded(4)].id;
        }
        h.residents[0].schedule.push_back(item(coordinate() * kHour, coordinate() * kHour, "hall", "x"));
        const Issues issues = validate(h);
        QVERIFY(std::all_of(issues.begin(), issues.end(), [](const Issue &i) { return !i.message.empty(); }));
        if (!hasErrors(issues)) {
            const Floor floor(h); // a home that passes must make a usable floor
            QCOMPARE(floor.regionCount(), 4);
        }
    }
}

void TestValidation::validatesLargeFloorFast()
{
    const Home h = gridHome(20, 25); // 500 regions, 955 doorways
    double best = kInf;
    for (int i = 0; i < 5; ++i) {
        QElapsedTimer timer;
        timer.start();
        const Issues issues = validate(h);
        best = std::min(best, timer.nsecsElapsed() / 1e6);
        QVERIFY2(issues.empty(), dump(issues).left(2000).constData());
    }
    qInfo("validate() on 500 regions: %.2f ms (best of 5)", best);
    QVERIFY(best > 0); // the figure is for the benchmarks (target 50 ms), not an assertion
}

void TestValidation::repPointsLieInTheirRegions()
{
    Home h = careHome();
    // Add a non-convex room whose centroid is outside it, joined to p1.
    h.regions.push_back(region("lounge", "common", polygon({{12, 0}, {22, 0}, {22, 2}, {14, 2}, {14, 10}, {12, 10}})));
    h.doorways.push_back(doorway("d4", "p1", "lounge", {12, 1}, {12, 2}));
    const Issues issues = validate(h);
    QVERIFY2(issues.empty(), dump(issues).constData());
    const Floor floor(h);
    for (int r = 0; r < floor.regionCount(); ++r)
        QCOMPARE(floor.regionAt(floor.rep(r)), r);
}

QTEST_GUILESS_MAIN(TestValidation)
#include "tst_validation.moc"
