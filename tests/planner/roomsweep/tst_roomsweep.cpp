// RoomSweep (SPEC §11, §13): the in-room sweep a nav2 robot drives to search a room, and the
// search of musb-belief's simulated robot. Every point of every room of both shipped homes comes
// within sensing range of the sweep, in line of sight; the sweep stays inside; it is shorter than
// the paper's random walk of A · 1 s/m² would last.

#include "../plannertesthomes.h"

#include "document/homefile.h"
#include "model/floor.h"
#include "model/geometry.h"
#include "planning/roomsweep.h"

#include <QTest>

#include <boost/geometry/algorithms/correct.hpp>
#include <boost/geometry/algorithms/covered_by.hpp>

#include <cmath>
#include <random>
#include <thread>

using namespace musb;
using namespace musb::test;

namespace {

Home shippedHome(const char *name)
{
    doc::LoadResult r = doc::loadHomeFile(QStringLiteral(MUSB_FLOORPLANS "/%1.json").arg(QLatin1String(name)));
    if (!r.ok())
        qFatal("%s does not load", name);
    return r.document->home;
}

/// Two rooms: a 6 × 4 m rectangle and an L-shaped one beside it, with a doorway.
Home twoRooms()
{
    Home h;
    h.name = "two rooms";
    h.classes = {{"common", "Common", 0.5, false, ""}, {"private", "Private", 0.5, true, ""}};
    h.robotStartRegion = "a";
    Region a = room("a", "common", 0, 0, 6, 4);
    Region l = room("l", "common", 0, 0, 0, 0);
    l.polygon.outer().clear();
    for (auto [x, y] : {std::pair{6.0, 0.0}, {12.0, 0.0}, {12.0, 2.0}, {8.0, 2.0}, {8.0, 8.0}, {6.0, 8.0}, {6.0, 0.0}})
        l.polygon.outer().emplace_back(x, y);
    boost::geometry::correct(l.polygon);
    h.regions = {a, l};
    h.doorways = {door("a", "l", Point(6, 1), Point(6, 2))};
    return h;
}

/// Whether p comes within range of the drive along route, in line of sight.
bool seen(const Floor &floor, const std::vector<Point> &route, const Point &p, Real range)
{
    for (size_t i = 0; i < route.size(); ++i) {
        const Point a = route[i];
        const Point c = i + 1 < route.size() ? closestPointOnSegment(p, a, route[i + 1]) : a;
        if (distance(p, c) <= range && floor.insideFloor(p, c))
            return true;
    }
    return false;
}

/// Points drawn uniformly in r's polygon (rejection from its bounding box), as residents stand.
std::vector<Point> residentsIn(const Floor &floor, RegionIndex r, int count, std::mt19937_64 &random)
{
    const Polygon &polygon = floor.polygon(r);
    const Box box = boundingBox(std::vector<Point>(polygon.outer().begin(), polygon.outer().end()));
    std::uniform_real_distribution<Real> x(box.min_corner().x(), box.max_corner().x());
    std::uniform_real_distribution<Real> y(box.min_corner().y(), box.max_corner().y());
    std::vector<Point> points;
    while (int(points.size()) < count) {
        const Point p(x(random), y(random));
        if (boost::geometry::covered_by(p, polygon))
            points.push_back(p);
    }
    return points;
}

} // namespace

class TestRoomSweep : public QObject
{
    Q_OBJECT

private slots:
    void rectangleLanes();
    void lanesRunOnlyAsFarAsNeeded();
    void startsNearTheRobot();
    void staysInside();
    void coversEveryRoomOfBothHomes();
    void shorterThanTheRandomWalk();
    void oneInstanceSweepsAsFreshOnes();
};

void TestRoomSweep::rectangleLanes()
{
    // 6 × 4 m, range 1.8: lanes along x are ⌈4 / (2 · 0.85 · 1.8)⌉ = 2, spread evenly (y = 1, 3);
    // along y ⌈6 / 3.06⌉ = 2 (x = 1.5, 4.5).
    const Home home = twoRooms();
    const Floor floor(home);
    const RoomSweep sweep(floor, 1.8);
    const auto along = sweep.lanes(0);
    QCOMPARE(along.size(), size_t(2));
    QVERIFY(std::abs(along[0][0].y() - 1) < 1e-9 && std::abs(along[1][0].y() - 3) < 1e-9);
    const auto across = sweep.lanes(0, true);
    QCOMPARE(across.size(), size_t(2));
    QVERIFY(std::abs(across[0][0].x() - 1.5) < 1e-9 && std::abs(across[1][0].x() - 4.5) < 1e-9);
    // The L's height is 8 m: ⌈8 / 3.06⌉ = 3 lanes along x; its lower lane crosses both arms.
    QCOMPARE(sweep.lanes(1).size(), size_t(3));
}

void TestRoomSweep::lanesRunOnlyAsFarAsNeeded()
{
    // A lane 1 m from the walls need not reach them: the corner (0, 0) is within 0.95 · 1.8 m of
    // a lane end at x = √(1.71² − 1²) ≈ 1.39. The wall margin alone would drive to x = 0.3.
    const Home home = twoRooms();
    const Floor floor(home);
    const RoomSweep sweep(floor, 1.8);
    const std::vector<Point> lane = sweep.lanes(0).front();
    QCOMPARE(lane.size(), size_t(2));
    const Real expected = std::sqrt(std::pow(RoomSweep::kCoverage * 1.8, 2) - 1);
    QVERIFY2(std::abs(lane[0].x() - expected) < 1e-9, qPrintable(QString::number(lane[0].x())));
    QVERIFY2(std::abs(lane[1].x() - (6 - expected)) < 1e-9, qPrintable(QString::number(lane[1].x())));
    // A much wider range needs one lane, shrunk to the middle of the room.
    const RoomSweep wide(floor, 10);
    const auto one = wide.lanes(0);
    QCOMPARE(one.size(), size_t(1));
    QVERIFY(distance(one[0][0], one[0][1]) < 1e-9);
    QVERIFY(std::abs(one[0][0].x() - 3) < 0.2);
}

void TestRoomSweep::startsNearTheRobot()
{
    // From either corner the sweep begins at the lane end nearest to it, and the route begins at
    // the robot itself.
    const Home home = twoRooms();
    const Floor floor(home);
    const RoomSweep sweep(floor, 1.8);
    for (const Point &from : {Point(0, 0), Point(6, 4), Point(0, 4), Point(6, 0)}) {
        const std::vector<Point> points = sweep.sweep(0, from);
        QVERIFY(points.size() >= 2);
        Real nearest = 1e9;
        for (const Point &p : points)
            nearest = std::min(nearest, distance(p, from));
        QVERIFY2(distance(points.front(), from) <= nearest + 1e-9, "the sweep starts at its point nearest the robot");
        const std::vector<Point> route = sweep.route(0, from);
        QVERIFY(distance(route.front(), from) < 1e-9);
        QVERIFY(std::abs(RoomSweep::length(route) - distance(from, points.front()) - RoomSweep::length(points)) < 1e-9);
    }
}

void TestRoomSweep::staysInside()
{
    // The L-shaped room and every region of both homes: each waypoint lies inside its polygon and
    // each leg between them inside the room.
    const Home two = twoRooms();
    const Home homes[] = {two, shippedHome("default-home"), shippedHome("synthetic-32")};
    for (const Home &home : homes) {
        const Floor floor(home);
        const RoomSweep sweep(floor, home.params.sensingRange);
        for (RegionIndex r = 0; r < floor.regionCount(); ++r) {
            const std::vector<Point> route = sweep.route(r, floor.rep(r));
            for (size_t i = 0; i < route.size(); ++i) {
                QVERIFY2(boost::geometry::covered_by(route[i], floor.polygon(r)), floor.regionId(r).c_str());
                if (i > 0)
                    QVERIFY2(floor.pathInside(r, route[i - 1], route[i]).size() == 2, floor.regionId(r).c_str());
            }
        }
    }
}

void TestRoomSweep::coversEveryRoomOfBothHomes()
{
    // A resident standing anywhere in a room (uniform over its polygon, as SPEC §7 places them) is
    // within sensing range of the sweep from rep(r), in line of sight. 400 residents per region,
    // for three seeds.
    for (const char *name : {"default-home", "synthetic-32"}) {
        const Home home = shippedHome(name);
        const Floor floor(home);
        const Real range = home.params.sensingRange;
        const RoomSweep sweep(floor, range);
        for (std::uint64_t seed : {1u, 2u, 3u}) {
            std::mt19937_64 random(seed);
            for (RegionIndex r = 0; r < floor.regionCount(); ++r) {
                const std::vector<Point> route = sweep.route(r, floor.rep(r));
                int missed = 0;
                Point example(0, 0);
                for (const Point &p : residentsIn(floor, r, 400, random))
                    if (!seen(floor, route, p, range)) {
                        ++missed;
                        example = p;
                    }
                QVERIFY2(missed == 0, qPrintable(QStringLiteral("%1 %2: %3 of 400 unseen, e.g. (%4, %5)")
                                                     .arg(QLatin1String(name), QString::fromStdString(floor.regionId(r)))
                                                     .arg(missed).arg(example.x()).arg(example.y())));
            }
        }
    }
}

void TestRoomSweep::shorterThanTheRandomWalk()
{
    // The search a sweep replaces lasts A · search_seconds_per_m2. The sweep of every room of
    // 15 m² or more is shorter at the robot's speed; over the home, less than 80 % of it.
    const Home home = shippedHome("default-home");
    const Floor floor(home);
    const RoomSweep sweep(floor, home.params.sensingRange);
    Seconds walks = 0;
    Seconds sweeps = 0;
    for (RegionIndex r = 0; r < floor.regionCount(); ++r) {
        const Seconds walk = floor.area(r) * home.params.searchSecondsPerM2;
        const Seconds drive = RoomSweep::length(sweep.route(r, floor.rep(r))) / home.params.robotSpeed;
        if (floor.area(r) >= 15)
            QVERIFY2(drive < walk, qPrintable(QStringLiteral("%1: %2 s against %3 s")
                                                  .arg(QString::fromStdString(floor.regionId(r))).arg(drive).arg(walk)));
        walks += walk;
        sweeps += drive;
    }
    QVERIFY2(sweeps < 0.8 * walks, qPrintable(QStringLiteral("%1 s against %2 s").arg(sweeps).arg(walks)));
}


void TestRoomSweep::oneInstanceSweepsAsFreshOnes()
{
    // An instance computes each room's lanes once and keeps them (SimWorld's and the planner's
    // serve every run): its sweeps are those a fresh instance computes, for every room and start,
    // and two threads sharing it (the experiment's workers) get the same.
    const Home home = shippedHome("synthetic-32");
    const Floor floor(home);
    const Real range = home.params.sensingRange;
    const RoomSweep shared(floor, range);
    std::mt19937_64 random(7);
    std::vector<std::pair<RegionIndex, Point>> starts;
    for (RegionIndex r = 0; r < floor.regionCount(); ++r) {
        starts.emplace_back(r, floor.rep(r));
        for (const Point &p : residentsIn(floor, r, 2, random))
            starts.emplace_back(r, p);
    }
    std::vector<std::vector<Point>> expected;
    for (const auto &[r, from] : starts)
        expected.push_back(RoomSweep(floor, range).route(r, from));
    const auto sweepAll = [&](const RoomSweep &sweep, bool backwards, std::vector<std::vector<Point>> &out) {
        out.assign(starts.size(), {});
        for (size_t k = 0; k < starts.size(); ++k) {
            const size_t i = backwards ? starts.size() - 1 - k : k;
            out[i] = sweep.route(starts[i].first, starts[i].second);
        }
    };
    const auto same = [](const std::vector<Point> &a, const std::vector<Point> &b) {
        return a.size() == b.size()
            && std::equal(a.begin(), a.end(), b.begin(), [](const Point &p, const Point &q) { return p.x() == q.x() && p.y() == q.y(); });
    };
    for (int pass = 0; pass < 2; ++pass) { // the first fills the cache, the second reads it
        std::vector<std::vector<Point>> got;
        sweepAll(shared, pass == 1, got);
        for (size_t i = 0; i < starts.size(); ++i)
            QVERIFY2(same(got[i], expected[i]), qPrintable(QStringLiteral("pass %1, %2").arg(pass).arg(QString::fromStdString(floor.regionId(starts[i].first)))));
    }
    const RoomSweep concurrent(floor, range);
    std::vector<std::vector<Point>> forwards, backwards;
    std::thread a([&] { sweepAll(concurrent, false, forwards); });
    std::thread b([&] { sweepAll(concurrent, true, backwards); });
    a.join();
    b.join();
    for (size_t i = 0; i < starts.size(); ++i) {
        QVERIFY(same(forwards[i], expected[i]));
        QVERIFY(same(backwards[i], expected[i]));
    }
}

QTEST_GUILESS_MAIN(TestRoomSweep)
#include "tst_roomsweep.moc"
