// The floor-editing verbs without a widget: shared corners move together, doorway ends follow
// their wall, a vertex inserted into a shared wall goes into both rooms, no room keeps fewer than
// three corners; each verb is one undo step that undoes exactly (QGIS's vertex-tool tests).

#include "editing/editordocument.h"
#include "editing/featureedit.h"
#include "editing/floorrings.h"
#include "editing/floorverbs.h"
#include "model/validation.h"


#include <QTest>

using namespace musb;
using namespace musb::doc;

namespace {

constexpr double kTol = 1e-9;

Region square(const char *id, const char *cls, double x0, double y0, double side)
{
    Region r;
    r.id = id;
    r.name = id;
    r.classId = cls;
    r.polygon.outer() = {{x0, y0}, {x0 + side, y0}, {x0 + side, y0 + side}, {x0, y0 + side}, {x0, y0}};
    return r;
}

/// "a" = [0,4]², "b" = [4,8]×[0,4], sharing the wall x = 4; a doorway on it from (4,1) to (4,2).
HomeDocument twoRooms()
{
    HomeDocument d;
    d.home.name = "Two rooms";
    d.home.classes = {{"private", "Private", 0.05, true, ""}, {"common", "Common", 0.35, false, ""}};
    d.home.regions = {square("a", "private", 0, 0, 4), square("b", "common", 4, 0, 4)};
    d.home.doorways = {{"door-ab", {"a", "b"}, Point(4, 1), Point(4, 2), false}};
    d.home.robotStartRegion = "b";
    return d;
}

bool hasVertex(const Region &r, QPointF p, double tol = 1e-9)
{
    for (QPointF q : openRing(r))
        if (distance(p, q) < tol)
            return true;
    return false;
}

QPointF end(const Doorway &d, int which)
{
    const Point &p = which == 0 ? d.a : d.b;
    return QPointF(p.x(), p.y());
}

bool hasOverlapError(const Home &home)
{
    for (const Issue &i : validate(home))
        if (i.isError() && i.message.find("overlap") != std::string::npos)
            return true;
    return false;
}

} // namespace

class TestFloorVerbs : public QObject
{
    Q_OBJECT

private slots:
    void sharedCornersAreFound()
    {
        EditorDocument doc(twoRooms());
        const VertexSet shared = FloorVerbs(&doc).withShared({{0, 2}}); // a's (4,4)
        QVERIFY(shared == (VertexSet{{0, 2}, {1, 3}}));                 // and b's (4,4)
        QVERIFY(FloorVerbs(&doc).withShared({{0, 0}}) == (VertexSet{{0, 0}}));
    }

    void typedVertexOnSharedWallLeavesNoOverlap()
    {
        EditorDocument doc(twoRooms());
        QVERIFY(FloorVerbs(&doc).moveVertex({0, 2}, QPointF(3.5, 4)));
        const Home &home = doc.home();
        QVERIFY(hasVertex(home.regions[0], QPointF(3.5, 4)));
        QVERIFY(hasVertex(home.regions[1], QPointF(3.5, 4))); // the neighbour's corner followed
        QVERIFY(!hasVertex(home.regions[1], QPointF(4, 4)));
        QVERIFY(!hasOverlapError(home));
        QCOMPARE(doc.undoStack()->index(), 1);
        QCOMPARE(doc.undoStack()->count(), 1);
        doc.undoStack()->undo();
        QCOMPARE(doc.undoStack()->index(), 0);
        QVERIFY(hasVertex(doc.home().regions[0], QPointF(4, 4)));
        QVERIFY(hasVertex(doc.home().regions[1], QPointF(4, 4)));
        QVERIFY(!hasOverlapError(doc.home()));
    }

    void detachedMoveLeavesTheNeighbour()
    {
        EditorDocument doc(twoRooms());
        QVERIFY(FloorVerbs(&doc).moveVertex({0, 2}, QPointF(3.5, 4), true));
        QVERIFY(hasVertex(doc.home().regions[0], QPointF(3.5, 4)));
        QVERIFY(hasVertex(doc.home().regions[1], QPointF(4, 4)));
        QCOMPARE(doc.undoStack()->index(), 1);
    }

    void movingToTheSamePlaceIsNoStep()
    {
        EditorDocument doc(twoRooms());
        QVERIFY(!FloorVerbs(&doc).moveVertex({0, 2}, QPointF(4, 4)));
        QVERIFY(!FloorVerbs(&doc).moveVertex({0, 9}, QPointF(1, 1))); // no such vertex
        QVERIFY(!FloorVerbs(&doc).moveVertex({5, 0}, QPointF(1, 1)));
        QCOMPARE(doc.undoStack()->count(), 0);
    }

    void doorwayEndsFollowTheirWall()
    {
        EditorDocument doc(twoRooms());
        // (4,4) to (5,4): the wall (4,0)–(4,4) becomes (4,0)–(5,4); the ends keep t = 1/4, 1/2.
        QVERIFY(FloorVerbs(&doc).moveVertex({0, 2}, QPointF(5, 4)));
        const Doorway &d = doc.home().doorways[0];
        QVERIFY(distance(end(d, 0), QPointF(4.25, 1)) < kTol);
        QVERIFY(distance(end(d, 1), QPointF(4.5, 2)) < kTol);
        QCOMPARE(doc.undoStack()->count(), 1); // rooms and doorway in one step
        doc.undoStack()->undo();
        QVERIFY(distance(end(doc.home().doorways[0], 0), QPointF(4, 1)) < kTol);
        QVERIFY(distance(end(doc.home().doorways[0], 1), QPointF(4, 2)) < kTol);
    }

    void doorwayEndOnAMovedCornerMovesWithIt()
    {
        HomeDocument d = twoRooms();
        d.home.doorways[0].b = Point(4, 4);
        EditorDocument doc(std::move(d));
        QVERIFY(FloorVerbs(&doc).moveVertex({1, 3}, QPointF(4, 5))); // b's (4,4), from b's side
        QVERIFY(distance(end(doc.home().doorways[0], 1), QPointF(4, 5)) < kTol);
        QVERIFY(hasVertex(doc.home().regions[0], QPointF(4, 5)));
    }

    void dragStepsMergeAndABackStepVanishes()
    {
        EditorDocument doc(twoRooms());
        const FloorVerbs verbs(&doc);
        const VertexMove move = verbs.beginMove({{0, 2}});
        QCOMPARE(move.vertices().size(), size_t(2));
        const int key = FeatureEdit::newMergeKey();
        for (int i = 1; i <= 5; ++i)
            verbs.moveBy(move, QPointF(0.1 * i, 0.2 * i), key);
        QCOMPARE(doc.undoStack()->count(), 1);
        QVERIFY(hasVertex(doc.home().regions[1], QPointF(4.5, 5), 1e-9));
        verbs.moveBy(move, QPointF(), key); // Esc: back to the start, the step disappears
        QCOMPARE(doc.undoStack()->count(), 0);
        QVERIFY(hasVertex(doc.home().regions[0], QPointF(4, 4)));
    }

    void insertIntoASharedWallGoesIntoBothRooms()
    {
        EditorDocument doc(twoRooms());
        const std::optional<VertexRef> v = FloorVerbs(&doc).insertVertexNear(QPointF(4.02, 3), 0.1);
        QVERIFY(v.has_value());
        QCOMPARE(v->first, 0);
        QCOMPARE(openRing(doc.home().regions[0]).at(v->second), QPointF(4, 3));
        QCOMPARE(openRing(doc.home().regions[0]).size(), 5);
        QCOMPARE(openRing(doc.home().regions[1]).size(), 5);
        QVERIFY(hasVertex(doc.home().regions[1], QPointF(4, 3)));
        QCOMPARE(doc.undoStack()->index(), 1);
        // The new corner is shared: moving it moves both rooms' wall.
        QVERIFY(FloorVerbs(&doc).moveVertex(*v, QPointF(5, 3)));
        QVERIFY(hasVertex(doc.home().regions[1], QPointF(5, 3)));
        QVERIFY(!hasOverlapError(doc.home()));
        doc.undoStack()->undo();
        doc.undoStack()->undo();
        QCOMPARE(openRing(doc.home().regions[1]).size(), 4);
        QCOMPARE(doc.undoStack()->index(), 0);
    }

    void insertNeedsAnEdgeAndNoVertexThere()
    {
        EditorDocument doc(twoRooms());
        QVERIFY(!FloorVerbs(&doc).insertVertexNear(QPointF(2, 2), 0.1)); // far from every wall
        QVERIFY(!FloorVerbs(&doc).insertVertex(0, 1, QPointF(4, 4)));     // a corner is there
        QVERIFY(!FloorVerbs(&doc).insertVertex(0, 7, QPointF(4, 2)));
        QCOMPARE(doc.undoStack()->count(), 0);
        const auto v = FloorVerbs(&doc).insertVertex(0, 0, QPointF(2, 0)); // an outer wall: one room
        QVERIFY(v.has_value());
        QCOMPARE(openRing(doc.home().regions[0]).size(), 5);
        QCOMPARE(openRing(doc.home().regions[1]).size(), 4);
    }

    void removeTakesTheSharedTwin()
    {
        EditorDocument doc(twoRooms());
        const auto v = FloorVerbs(&doc).insertVertexNear(QPointF(4, 3), 0.1);
        QVERIFY(v.has_value());
        const VertexRemoval removal = FloorVerbs(&doc).removeVertices({*v});
        QVERIFY(removal.removed);
        QCOMPARE(openRing(doc.home().regions[0]).size(), 4);
        QCOMPARE(openRing(doc.home().regions[1]).size(), 4);
        QCOMPARE(doc.undoStack()->index(), 2);
        doc.undoStack()->undo();
        QCOMPARE(openRing(doc.home().regions[1]).size(), 5);
    }

    void threeCornersAtLeast()
    {
        EditorDocument doc(twoRooms());
        QVERIFY(FloorVerbs(&doc).removeVertices({{0, 0}}).removed); // a: a triangle now
        QCOMPARE(openRing(doc.home().regions[0]).size(), 3);
        const VertexRemoval refused = FloorVerbs(&doc).removeVertices({{0, 0}});
        QVERIFY(!refused.removed);
        QVERIFY(refused.tooFewCorners == "a");
        QCOMPARE(openRing(doc.home().regions[0]).size(), 3);
        QCOMPARE(doc.undoStack()->count(), 1); // the refusal left no step
        // Two of b's four corners at once would leave two.
        QVERIFY(!FloorVerbs(&doc).removeVertices({{1, 1}, {1, 2}}).removed);
        QCOMPARE(openRing(doc.home().regions[1]).size(), 4);
    }

    void doorwayEndsReturnToTheWallWhenACornerGoes()
    {
        EditorDocument doc(twoRooms());
        const FloorVerbs verbs(&doc);
        const auto v = verbs.insertVertexNear(QPointF(4, 3), 0.1);
        QVERIFY(verbs.moveVertex(*v, QPointF(5, 3))); // the doorway's wall bends out to (5,3)
        QVERIFY(distance(end(doc.home().doorways[0], 0), QPointF(4 + 1.0 / 3, 1)) < kTol);
        QVERIFY(verbs.removeVertices({*v}).removed);   // straight again: the ends go back onto it
        QVERIFY(distance(end(doc.home().doorways[0], 0), QPointF(4, 1)) < kTol);
        QVERIFY(distance(end(doc.home().doorways[0], 1), QPointF(4, 2)) < kTol);
        doc.undoStack()->undo();
        QVERIFY(distance(end(doc.home().doorways[0], 0), QPointF(4 + 1.0 / 3, 1)) < kTol);
    }
};

QTEST_GUILESS_MAIN(TestFloorVerbs)
#include "tst_floorverbs.moc"
