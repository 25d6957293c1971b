// Generated homes: the default home (paper Fig. 1) and synthetic homes of N rooms.

#include "../../issuestext.h"

#include "simulation/floorgenerator.h"
#include "model/homecompare.h"
#include "model/validation.h"

#include <QTest>

#include <boost/geometry.hpp>

#include <chrono>
#include <map>
#include <set>

using namespace musb;
using musb::test::describe;

namespace {

double length(const Doorway &d)
{
    return std::hypot(d.b.x() - d.a.x(), d.b.y() - d.a.y());
}

std::vector<const Doorway *> doorsOf(const Home &home, const std::string &region)
{
    std::vector<const Doorway *> doors;
    for (const Doorway &d : home.doorways)
        if (d.between[0] == region || d.between[1] == region)
            doors.push_back(&d);
    return doors;
}

const std::string &other(const Doorway &d, const std::string &region)
{
    return d.between[0] == region ? d.between[1] : d.between[0];
}

/// Distance from p to the segment a–b.
double distanceToSegment(const Point &p, const Point &a, const Point &b)
{
    const double dx = b.x() - a.x(), dy = b.y() - a.y();
    const double t = std::clamp(((p.x() - a.x()) * dx + (p.y() - a.y()) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
    return std::hypot(p.x() - a.x() - t * dx, p.y() - a.y() - t * dy);
}

} // namespace

class TestFloorGenerator final : public QObject
{
    Q_OBJECT

private slots:
    void defaultHomeIsValid();
    void defaultHomeHasThePapersRooms();
    void defaultHomeDimensions();
    void defaultHomeDoorways();
    void defaultHomeIsDeterministic();
    void polygonsAreConforming();
    void syntheticHome_data();
    void syntheticHome();
};

void TestFloorGenerator::defaultHomeIsValid()
{
    const Issues issues = validate(generateDefaultHome(1));
    QVERIFY2(issues.empty(), qPrintable(describe(issues))); // no errors, no warnings
}

void TestFloorGenerator::defaultHomeHasThePapersRooms()
{
    const Home home = generateDefaultHome(1);
    std::map<std::string, int> perClass;
    for (const Region &r : home.regions)
        ++perClass[r.classId];
    QCOMPARE(perClass["private"], 25);
    QCOMPARE(perClass["common"], 2);  // games room (B), TV room (C)
    QCOMPARE(perClass["dining"], 1);  // A
    QCOMPARE(perClass["garden"], 1);  // D
    QCOMPARE(perClass["nurse"], 1);   // E
    QCOMPARE(perClass["visit"], 1);   // F
    QCOMPARE(perClass["shower"], 2);  // G
    QCOMPARE(perClass["corridor"], 7);
    for (int i = 1; i <= 25; ++i) {
        const std::string n = (i < 10 ? "0" : "") + std::to_string(i);
        QVERIFY(home.findRegion("p" + n));
        QCOMPARE(home.residents[size_t(i - 1)].id, "r" + n);
        QCOMPARE(home.residents[size_t(i - 1)].room, "p" + n);
    }
    for (int i = 1; i <= 7; ++i)
        QVERIFY(home.findRegion("c0" + std::to_string(i)));
    QCOMPARE(home.robotStartRegion, std::string("games"));
}

void TestFloorGenerator::defaultHomeDimensions()
{
    const Home home = generateDefaultHome(1);
    const std::map<std::string, double> area{{"dining", 12 * 10}, {"games", 8 * 7}, {"tv", 8 * 7},
                                             {"garden", 15 * 12}, {"nurse", 7 * 5}, {"visit", 5 * 5.5},
                                             {"shower-1", 3.5 * 5}, {"shower-2", 3.5 * 5}};
    for (const auto &[id, expected] : area)
        QVERIFY2(std::abs(boost::geometry::area(home.findRegion(id)->polygon) - expected) < 1e-9, id.c_str());
    for (const Region &r : home.regions) {
        double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;
        for (const Point &p : r.polygon.outer()) {
            x0 = std::min(x0, p.x());
            x1 = std::max(x1, p.x());
            y0 = std::min(y0, p.y());
            y1 = std::max(y1, p.y());
        }
        const double w = x1 - x0, h = y1 - y0;
        if (r.classId == "private") {
            QVERIFY2(std::abs(boost::geometry::area(r.polygon) - 3.5 * 5) < 1e-9, r.id.c_str());
        } else if (r.classId == "corridor") {
            QVERIFY2(std::abs(std::min(w, h) - 2.4) < 1e-9, r.id.c_str());
            QVERIFY2(std::max(w, h) >= 6 && std::max(w, h) <= 12, r.id.c_str());
        }
    }
}

void TestFloorGenerator::defaultHomeDoorways()
{
    const Home home = generateDefaultHome(1);
    for (const Region &r : home.regions) {
        const auto doors = doorsOf(home, r.id);
        if (r.classId == "private" || r.classId == "shower" || r.classId == "nurse" || r.classId == "visit") {
            QCOMPARE(doors.size(), size_t(1));
            QCOMPARE(home.findRegion(other(*doors[0], r.id))->classId, std::string("corridor"));
            QVERIFY(std::abs(length(*doors[0]) - (r.classId == "private" ? 0.9 : 1.2)) < 1e-9);
        }
    }
    const auto garden = doorsOf(home, "garden");
    QCOMPARE(garden.size(), size_t(1));
    QCOMPARE(other(*garden[0], "garden"), std::string("dining"));
    QVERIFY(std::abs(length(*garden[0]) - 1.5) < 1e-9);
    // Corridor segments join over their whole width: open boundaries, 2.4 m.
    for (int i = 1; i < 7; ++i) {
        const std::string a = "c0" + std::to_string(i), b = "c0" + std::to_string(i + 1);
        int joins = 0;
        for (const Doorway *d : doorsOf(home, a))
            if (other(*d, a) == b) {
                ++joins;
                QVERIFY(std::abs(length(*d) - 2.4) < 1e-9);
            }
        QCOMPARE(joins, 1);
    }
}

void TestFloorGenerator::defaultHomeIsDeterministic()
{
    const Home a = generateDefaultHome(1);
    const auto same = homeDifference(a, generateDefaultHome(1));
    QVERIFY2(!same, same.value_or("").c_str());
    // Another seed: the same floor, other schedules.
    Home b = generateDefaultHome(2);
    QVERIFY(homeDifference(a, b).has_value());
    b.residents = a.residents;
    const auto floorOnly = homeDifference(a, b);
    QVERIFY2(!floorOnly, floorOnly.value_or("").c_str());
}

void TestFloorGenerator::polygonsAreConforming()
{
    // Wherever one region's corner lies on another's outline, it is a corner of that one too, so
    // that the editor moves shared corners together.
    for (const Home &home : {generateDefaultHome(1), generateSyntheticHome(45, 1)}) {
        for (const Region &a : home.regions)
            for (const Region &b : home.regions) {
                if (&a == &b)
                    continue;
                const Ring &ring = b.polygon.outer();
                for (const Point &p : a.polygon.outer()) {
                    bool onEdge = false, isCorner = false;
                    for (size_t i = 0; i + 1 < ring.size(); ++i) {
                        onEdge = onEdge || distanceToSegment(p, ring[i], ring[i + 1]) < 1e-9;
                        isCorner = isCorner || (p.x() == ring[i].x() && p.y() == ring[i].y());
                    }
                    QVERIFY2(!onEdge || isCorner, (a.id + " on " + b.id).c_str());
                }
            }
    }
}

void TestFloorGenerator::syntheticHome_data()
{
    QTest::addColumn<int>("rooms");
    for (int n : {1, 7, 20, 21, 137, 500})
        QTest::newRow(qPrintable(QString::number(n))) << n;
}

void TestFloorGenerator::syntheticHome()
{
    QFETCH(int, rooms);
    const auto t0 = std::chrono::steady_clock::now();
    const Home home = generateSyntheticHome(rooms, 3);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    qInfo("%d rooms: %zu regions, %zu doorways, generated in %.1f ms", rooms, home.regions.size(),
          home.doorways.size(), ms);
    const Issues issues = validate(home);
    QVERIFY2(issues.empty(), qPrintable(describe(issues)));
    int privateRooms = 0;
    std::set<std::string> ids;
    for (const Region &r : home.regions) {
        QVERIFY2(ids.insert(r.id).second, r.id.c_str());
        if (r.classId != "private")
            continue;
        ++privateRooms;
        const auto doors = doorsOf(home, r.id);
        QCOMPARE(doors.size(), size_t(1));
        QVERIFY(std::abs(length(*doors[0]) - 0.9) < 1e-9);
        QCOMPARE(home.findRegion(other(*doors[0], r.id))->classId, std::string("corridor"));
    }
    QCOMPARE(privateRooms, rooms);
    QCOMPARE(int(home.residents.size()), rooms);
    for (const char *id : {"dining", "games", "tv", "garden", "nurse", "visit", "shower-1"})
        QVERIFY2(home.findRegion(id), id);
    const auto again = homeDifference(home, generateSyntheticHome(rooms, 3));
    QVERIFY2(!again, again.value_or("").c_str());
}

QTEST_GUILESS_MAIN(TestFloorGenerator)
#include "tst_floorgenerator.moc"
