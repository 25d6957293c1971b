// Floor (SPEC §3): areas, rep points, doorway graph, drive paths and steps, distances, line of sight.

#include "floortesthomes.h"
#include "model/floor.h"

#include <QElapsedTimer>
#include <QTest>

#include <cmath>
#include <limits>

using namespace musb;
using namespace musb::floortest;

namespace {

constexpr double kTol = 1e-9;
const double kInf = std::numeric_limits<double>::infinity();
const double kSqrt5 = std::sqrt(5.0);

/// L-shaped, arms 2 m wide: the centroid (3.22, 3.22) lies outside, beyond the reflex corner (2, 2).
Polygon thinL() { return polygon({{0, 0}, {10, 0}, {10, 2}, {2, 2}, {2, 10}, {0, 10}}); }

/// A 10 × 4 block with a 1 m wide arm going up to y = 12 at its west end; centroid (4.25, 3)
/// is inside but cannot see the arm's top: the way there bends at the reflex corner (1, 4).
Home bentHome()
{
    Home h;
    h.classes = standardClasses();
    h.regions = {region("big", "common", polygon({{0, 0}, {10, 0}, {10, 4}, {1, 4}, {1, 12}, {0, 12}})),
                 region("top", "private", rectangle(0, 12, 1, 13))};
    h.doorways = {doorway("d", "big", "top", {0.2, 12}, {0.8, 12})};
    h.robotStartRegion = "big";
    return h;
}

Home lHome()
{
    Home h;
    h.classes = standardClasses();
    h.regions = {region("l", "common", thinL())};
    h.robotStartRegion = "l";
    return h;
}

bool near(const Point &p, double x, double y, double tol = kTol)
{
    return std::abs(p.x() - x) <= tol && std::abs(p.y() - y) <= tol;
}

double polylineLength(const Polyline &line)
{
    double sum = 0;
    for (size_t i = 1; i < line.size(); ++i)
        sum += std::hypot(line[i].x() - line[i - 1].x(), line[i].y() - line[i - 1].y());
    return sum;
}

double bestOf5(const std::function<void()> &work)
{
    double best = kInf;
    for (int i = 0; i < 5; ++i) {
        QElapsedTimer timer;
        timer.start();
        work();
        best = std::min(best, timer.nsecsElapsed() / 1e6);
    }
    return best;
}

} // namespace

class TestFloor : public QObject
{
    Q_OBJECT

private slots:
    void areasAndRepresentativePoints();
    void nonConvexRepresentativePoint();
    void neighboursSortedById();
    void drives_data();
    void drives();
    void shortestOfSeveralDoorways();
    void searchSteps_data();
    void searchSteps();
    void distances();
    void closedDoorway();
    void bendingDrive();
    void pathInsideBendsAtReflexCorner();
    void doorMidpointOffBoundary();
    void robotAllowedAt_data();
    void robotAllowedAt();
    void insideFloor_data();
    void insideFloor();
    void regionAtRepresentativePoints();
    void constructionIsFast();
};

void TestFloor::areasAndRepresentativePoints()
{
    const Floor floor(threeRooms());
    QCOMPARE(floor.regionCount(), 3);
    for (int r = 0; r < 3; ++r) {
        QVERIFY(std::abs(floor.area(r) - 12.0) <= kTol);
        QVERIFY2(near(floor.rep(r), 2 + 4 * r, 1.5), floor.regionId(r).c_str());
    }
    QCOMPARE(floor.indexOf("b"), 1);
    QCOMPARE(floor.indexOf("nowhere"), -1);
    QCOMPARE(floor.classOf(1), 1); // "corridor" is the second class
}

void TestFloor::nonConvexRepresentativePoint()
{
    // A clockwise input must come out with a positive area too.
    Home h = lHome();
    std::reverse(h.regions[0].polygon.outer().begin(), h.regions[0].polygon.outer().end());
    const Floor floor(h);
    QVERIFY(std::abs(floor.area(0) - 36.0) <= kTol); // 10·2 + 2·8
    const Point rep = floor.rep(0);
    QVERIFY(!near(rep, 116.0 / 36, 116.0 / 36, 1e-6)); // not the centroid, which is outside
    const bool inArm = (rep.y() > 0 && rep.y() < 2 && rep.x() > 0 && rep.x() < 10)
                       || (rep.x() > 0 && rep.x() < 2 && rep.y() > 0 && rep.y() < 10);
    QVERIFY2(inArm, "rep must lie strictly inside the L");
    QCOMPARE(floor.regionAt(rep), 0);
}

void TestFloor::neighboursSortedById()
{
    // Index order z, m, a; id order a, m, z.
    Home h;
    h.classes = standardClasses();
    h.regions = {region("z", "common", rectangle(0, 0, 4, 3)), region("m", "common", rectangle(4, 0, 8, 3)),
                 region("a", "common", rectangle(8, 0, 12, 3))};
    h.doorways = {doorway("d1", "z", "m", {4, 1}, {4, 2}), doorway("d2", "m", "a", {8, 1}, {8, 2}),
                  doorway("d3", "m", "z", {4, 2}, {4, 3})}; // a second z–m door: no duplicate neighbour
    const Floor floor(h);
    QCOMPARE(floor.neighbours(1), (std::vector<RegionIndex>{2, 0}));
    QCOMPARE(floor.neighbours(0), (std::vector<RegionIndex>{1}));
    QCOMPARE(floor.drives(1).size(), size_t(2));
    QCOMPARE(floor.drives(1)[0].to, 2);
    QCOMPARE(floor.drives(1)[1].to, 0);
}

void TestFloor::drives_data()
{
    QTest::addColumn<double>("speed");
    QTest::addColumn<double>("dt");
    QTest::addColumn<int>("from");
    QTest::addColumn<int>("to");
    QTest::addColumn<double>("length");
    QTest::addColumn<double>("cross");
    QTest::addColumn<int>("steps");
    QTest::addColumn<int>("crossSteps");
    // a→b: (2,1.5) → (4,1.5) → (6,1.5): 2 + 2. b→c: (6,1.5) → (8,0.5) → (10,1.5): √5 + √5.
    // Defaults: 6 m per step.
    QTest::newRow("a-b default") << 0.6 << 10.0 << 0 << 1 << 4.0 << 2.0 << 1 << 0;
    QTest::newRow("b-c default") << 0.6 << 10.0 << 1 << 2 << 2 * kSqrt5 << kSqrt5 << 1 << 0;
    // 2 m per step: 4 m is exactly 2 steps, 2 m exactly 1 crossing step (no jump from rounding).
    QTest::newRow("a-b exact") << 0.2 << 10.0 << 0 << 1 << 4.0 << 2.0 << 2 << 1;
    QTest::newRow("b-a exact") << 0.2 << 10.0 << 1 << 0 << 4.0 << 2.0 << 2 << 1;
    QTest::newRow("b-c 2m") << 0.2 << 10.0 << 1 << 2 << 2 * kSqrt5 << kSqrt5 << 3 << 1;
    // 1.5 m per step: ⌈4/1.5⌉ = 3, ⌊2/1.5⌋ = 1; ⌈4.472/1.5⌉ = 3, ⌊2.236/1.5⌋ = 1.
    QTest::newRow("a-b slow") << 0.15 << 10.0 << 0 << 1 << 4.0 << 2.0 << 3 << 1;
    QTest::newRow("c-b slow") << 0.15 << 10.0 << 2 << 1 << 2 * kSqrt5 << kSqrt5 << 3 << 1;
    // 0.5 m per step: ⌈8.944⌉ = 9, ⌊4.472⌋ = 4.
    QTest::newRow("b-c fine") << 0.1 << 5.0 << 1 << 2 << 2 * kSqrt5 << kSqrt5 << 9 << 4;
}

void TestFloor::drives()
{
    QFETCH(double, speed);
    QFETCH(double, dt);
    QFETCH(int, from);
    QFETCH(int, to);
    QFETCH(double, length);
    QFETCH(double, cross);
    QFETCH(int, steps);
    QFETCH(int, crossSteps);
    Home h = threeRooms();
    h.params.robotSpeed = speed;
    h.params.dt = dt;
    const Floor floor(h);
    const DrivePath *d = floor.drive(from, to);
    QVERIFY(d);
    QCOMPARE(d->from, from);
    QCOMPARE(d->to, to);
    QVERIFY2(std::abs(d->length - length) <= kTol, std::to_string(d->length).c_str());
    QVERIFY2(std::abs(d->cross - cross) <= kTol, std::to_string(d->cross).c_str());
    QCOMPARE(d->steps, steps);
    QCOMPARE(d->crossSteps, crossSteps);
    QCOMPARE(d->path.size(), size_t(3)); // convex rooms: rep, door midpoint, rep
    QVERIFY(near(d->path.front(), floor.rep(from).x(), floor.rep(from).y()));
    QVERIFY(near(d->path.back(), floor.rep(to).x(), floor.rep(to).y()));
    const bool ab = (from == 0 || to == 0);
    QVERIFY(near(d->path[1], ab ? 4 : 8, ab ? 1.5 : 0.5));
}

void TestFloor::shortestOfSeveralDoorways()
{
    Home h = threeRooms();
    h.doorways.push_back(doorway("d-ab2", "a", "b", {4, 0}, {4, 1})); // via (4,0.5): 2√5 > 4
    {
        const Floor floor(h);
        QCOMPARE(floor.drive(0, 1)->doorway, 0);
        QVERIFY(std::abs(floor.drive(0, 1)->length - 4) <= kTol);
        QCOMPARE(floor.neighbours(0), (std::vector<RegionIndex>{1}));
    }
    h.doorways[0].closed = true; // the robot must take the longer one; residents still the shorter
    const Floor floor(h);
    QCOMPARE(floor.drive(0, 1)->doorway, 2);
    QVERIFY(std::abs(floor.drive(0, 1)->length - 2 * kSqrt5) <= kTol);
    QVERIFY(std::abs(floor.distance(0, 1) - 4) <= kTol);
    QVERIFY(std::abs(floor.robotDistance(0, 1) - 2 * kSqrt5) <= kTol);
}

void TestFloor::searchSteps_data()
{
    QTest::addColumn<double>("secondsPerM2");
    QTest::addColumn<double>("dt");
    QTest::addColumn<int>("steps");
    // A = 12 m².
    QTest::newRow("default") << 1.0 << 10.0 << 2;  // ⌈1.2⌉
    QTest::newRow("exact") << 1.0 << 12.0 << 1;    // ⌈1⌉, not 2
    QTest::newRow("short dt") << 1.0 << 4.0 << 3;  // ⌈3⌉
    QTest::newRow("fast") << 0.5 << 10.0 << 1;     // ⌈0.6⌉
    QTest::newRow("tiny") << 0.001 << 10.0 << 1;   // max(1, ·)
}

void TestFloor::searchSteps()
{
    QFETCH(double, secondsPerM2);
    QFETCH(double, dt);
    QFETCH(int, steps);
    Home h = threeRooms();
    h.params.searchSecondsPerM2 = secondsPerM2;
    h.params.dt = dt;
    const Floor floor(h);
    for (int r = 0; r < floor.regionCount(); ++r)
        QCOMPARE(floor.searchSteps(r), steps);
}

void TestFloor::distances()
{
    Home h = threeRooms();
    h.regions.push_back(region("d", "common", rectangle(20, 0, 24, 3))); // no doorway
    const Floor floor(h);
    const double expected[4][4] = {{0, 4, 4 + 2 * kSqrt5, kInf},
                                   {4, 0, 2 * kSqrt5, kInf},
                                   {4 + 2 * kSqrt5, 2 * kSqrt5, 0, kInf},
                                   {kInf, kInf, kInf, 0}};
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
            const double e = expected[i][j];
            const double d = floor.distance(i, j);
            QVERIFY2(std::isinf(e) ? std::isinf(d) && d > 0 : std::abs(d - e) <= kTol,
                     qPrintable(QString("d(%1,%2) = %3").arg(i).arg(j).arg(d)));
            QCOMPARE(floor.distances()(i, j), d);
            QCOMPARE(floor.robotDistance(i, j), d); // no closed doors here
        }
    QCOMPARE(floor.components(), (std::vector<int>{0, 0, 0, 1}));
}

void TestFloor::closedDoorway()
{
    Home h = threeRooms();
    h.doorways[1].closed = true; // b–c
    const Floor floor(h);
    QCOMPARE(floor.neighbours(1), (std::vector<RegionIndex>{0, 2}));
    QCOMPARE(floor.neighbours(2), (std::vector<RegionIndex>{1}));
    QVERIFY(floor.drive(1, 2) == nullptr);
    QVERIFY(floor.drive(2, 1) == nullptr);
    QVERIFY(floor.drives(2).empty());
    QCOMPARE(floor.drives(1).size(), size_t(1));
    QVERIFY(std::abs(floor.distance(1, 2) - 2 * kSqrt5) <= kTol);
    QVERIFY(std::abs(floor.distance(0, 2) - 4 - 2 * kSqrt5) <= kTol);
    QVERIFY(std::isinf(floor.robotDistance(1, 2)));
    QVERIFY(std::isinf(floor.robotDistance(0, 2)));
    QVERIFY(std::abs(floor.robotDistance(0, 1) - 4) <= kTol);
    QCOMPARE(floor.components(), (std::vector<int>{0, 0, 0}));
}

void TestFloor::bendingDrive()
{
    Home h = bentHome();
    const Floor floor(h);
    QVERIFY(near(floor.rep(0), 4.25, 3.0)); // centroid ((40·5 + 8·0.5)/48, (40·2 + 8·8)/48)
    QVERIFY(near(floor.rep(1), 0.5, 12.5));
    const DrivePath *d = floor.drive(0, 1);
    QVERIFY(d);
    // (4.25,3) → reflex corner (1,4) → door midpoint (0.5,12) → (0.5,12.5)
    const double leg = std::sqrt(3.25 * 3.25 + 1) + std::sqrt(0.25 + 64);
    QVERIFY2(std::abs(d->cross - leg) <= kTol, std::to_string(d->cross).c_str());
    QVERIFY2(std::abs(d->length - leg - 0.5) <= kTol, std::to_string(d->length).c_str());
    QCOMPARE(d->path.size(), size_t(4));
    QVERIFY(near(d->path[1], 1, 4));
    QVERIFY(near(d->path[2], 0.5, 12));
    QVERIFY(std::abs(polylineLength(d->path) - d->length) <= kTol);
    // The way back is the same path reversed; its first leg is the half metre in "top".
    const DrivePath *back = floor.drive(1, 0);
    QVERIFY(std::abs(back->length - d->length) <= kTol);
    QVERIFY(std::abs(back->cross - 0.5) <= kTol);
    QVERIFY(near(back->path[2], 1, 4));
    // Every leg of the path is line of sight inside the floor: no wall crossed.
    for (size_t i = 1; i < d->path.size(); ++i)
        QVERIFY(floor.insideFloor(d->path[i - 1], d->path[i]));
}

void TestFloor::pathInsideBendsAtReflexCorner()
{
    const Floor floor(lHome());
    const Polyline p = floor.pathInside(0, Point(6, 1), Point(1, 6));
    QCOMPARE(p.size(), size_t(3));
    QVERIFY(near(p[1], 2, 2));
    QVERIFY(std::abs(polylineLength(p) - 2 * std::sqrt(17.0)) <= kTol);
    const Polyline straight = floor.pathInside(0, Point(6, 1), Point(1, 1.5));
    QCOMPARE(straight.size(), size_t(2));
    // Along the outer wall is inside the closed polygon: straight too.
    QCOMPARE(floor.pathInside(0, Point(0, 0), Point(0, 10)).size(), size_t(2));
    // Across the inner corner exactly: touching (2,2) is allowed.
    QCOMPARE(floor.pathInside(0, Point(3, 1), Point(1, 3)).size(), size_t(2));
}

void TestFloor::doorMidpointOffBoundary()
{
    // The door lies 0.03 m inside b (within the 0.05 m tolerance): the path steps onto a's
    // boundary first, and stays within the tolerance of the floor.
    Home h = threeRooms();
    h.doorways[0].a = Point(4.03, 1);
    h.doorways[0].b = Point(4.03, 2);
    const Floor floor(h);
    const DrivePath *d = floor.drive(0, 1);
    QVERIFY(std::abs(d->length - 4) <= kTol); // 2 + 0.03 + 1.97
    QVERIFY(std::abs(d->cross - 2.03) <= kTol);
    QVERIFY(near(d->path[1], 4, 1.5));
    QVERIFY(near(d->path[2], 4.03, 1.5));
}

void TestFloor::robotAllowedAt_data()
{
    QTest::addColumn<int>("region");
    QTest::addColumn<double>("time");
    QTest::addColumn<bool>("allowed");
    // b quiet [01:00, 02:00) and [22:00, 24:00); c never.
    QTest::newRow("a any time") << 0 << 3600.0 << true;
    QTest::newRow("b before") << 1 << 3599.0 << true;
    QTest::newRow("b start") << 1 << 3600.0 << false;
    QTest::newRow("b inside") << 1 << 5000.0 << false;
    QTest::newRow("b end") << 1 << 7200.0 << true;
    QTest::newRow("b night") << 1 << 23.5 * 3600 << false;
    QTest::newRow("b evening") << 1 << 21.9 * 3600 << true;
    QTest::newRow("c never") << 2 << 12.0 * 3600 << false;
}

void TestFloor::robotAllowedAt()
{
    QFETCH(int, region);
    QFETCH(double, time);
    QFETCH(bool, allowed);
    Home h = threeRooms();
    h.regions[1].robotQuiet = {{3600, 7200}, {22 * 3600, 24 * 3600}};
    h.regions[2].robotAllowed = false;
    const Floor floor(h);
    QCOMPARE(floor.robotAllowedAt(region, time), allowed);
}

void TestFloor::insideFloor_data()
{
    QTest::addColumn<int>("home"); // 0: three rooms, 1: the thin L, 2: three rooms with a–b closed
    QTest::addColumn<double>("ax");
    QTest::addColumn<double>("ay");
    QTest::addColumn<double>("bx");
    QTest::addColumn<double>("by");
    QTest::addColumn<bool>("inside");
    QTest::newRow("through a door") << 0 << 2.0 << 1.5 << 6.0 << 1.5 << true;
    QTest::newRow("through two doors") << 0 << 2.0 << 1.5 << 10.0 << 0.5 << true;
    QTest::newRow("through a wall") << 0 << 2.0 << 2.5 << 6.0 << 2.5 << false;
    QTest::newRow("through the wall beside a jamb") << 0 << 2.0 << 0.0 << 6.0 << 1.9 << false;
    QTest::newRow("touching the lower jamb") << 0 << 2.0 << 0.0 << 6.0 << 2.0 << true;
    QTest::newRow("touching the upper jamb") << 0 << 2.0 << 3.0 << 6.0 << 1.0 << true;
    QTest::newRow("within one room") << 0 << 1.0 << 1.0 << 3.0 << 2.0 << true;
    QTest::newRow("along the outer wall") << 0 << 0.5 << 0.0 << 3.5 << 0.0 << true;
    QTest::newRow("along a wall, corner to corner") << 0 << 0.0 << 0.0 << 0.0 << 3.0 << true;
    QTest::newRow("along the whole facade") << 0 << 0.0 << 0.0 << 12.0 << 0.0 << true;
    QTest::newRow("end outside") << 0 << 2.0 << 1.5 << 2.0 << 4.0 << false;
    QTest::newRow("both outside") << 0 << -1.0 << -1.0 << -2.0 << 5.0 << false;
    QTest::newRow("out and back in") << 1 << 6.0 << 1.0 << 1.0 << 6.0 << false;
    QTest::newRow("through the reflex corner") << 1 << 3.0 << 1.0 << 1.0 << 3.0 << true;
    QTest::newRow("L along arm") << 1 << 1.0 << 1.0 << 1.0 << 9.0 << true;
    QTest::newRow("closed door") << 2 << 2.0 << 1.5 << 6.0 << 1.5 << false;
    QTest::newRow("open door of that home") << 2 << 6.0 << 1.5 << 10.0 << 0.5 << true;
}

void TestFloor::insideFloor()
{
    QFETCH(int, home);
    QFETCH(double, ax);
    QFETCH(double, ay);
    QFETCH(double, bx);
    QFETCH(double, by);
    QFETCH(bool, inside);
    Home h = home == 1 ? lHome() : threeRooms();
    if (home == 2)
        h.doorways[0].closed = true;
    const Floor floor(h);
    QCOMPARE(floor.insideFloor(Point(ax, ay), Point(bx, by)), inside);
    QCOMPARE(floor.insideFloor(Point(bx, by), Point(ax, ay)), inside); // symmetric
}

void TestFloor::regionAtRepresentativePoints()
{
    for (const Home &h : {threeRooms(), careHome(), lHome(), bentHome(), gridHome(7, 9)}) {
        const Floor floor(h);
        for (int r = 0; r < floor.regionCount(); ++r)
            QCOMPARE(floor.regionAt(floor.rep(r)), r);
    }
    const Floor floor(threeRooms());
    QCOMPARE(floor.regionAt(Point(-1, 1)), -1);
    QCOMPARE(floor.regionAt(Point(13, 1)), -1);
    QCOMPARE(floor.regionAt(Point(0, 0)), 0); // on the boundary: covered
}

void TestFloor::constructionIsFast()
{
    const Home h = gridHome(5, 10); // 50 regions, 85 doorways
    QCOMPARE(int(h.regions.size()), 50);
    const double ms = bestOf5([&] { const Floor floor(h); QVERIFY(floor.regionCount() == 50); });
    qInfo("Floor of 50 regions built in %.3f ms (best of 5)", ms);
    const Floor floor(h);
    // Far corner: 9 east drives of 4 m, 4 north drives of 3 m (Manhattan through door midpoints).
    QVERIFY(std::abs(floor.distance(0, 49) - (9 * 4 + 4 * 3)) <= 1e-9);
    const Home big = gridHome(20, 25);
    const double bigMs = bestOf5([&] { const Floor f(big); QVERIFY(f.regionCount() == 500); });
    qInfo("Floor of 500 regions built in %.3f ms (best of 5)", bigMs);
}

QTEST_GUILESS_MAIN(TestFloor)
#include "tst_floor.moc"
