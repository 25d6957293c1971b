// The floor editor driven like a user: synthetic mouse and key events at map coordinates on the
// real canvas, then the model and the undo stack are checked (QGIS's vertex-tool tests).

#include "../studiotesthomes.h"
#include "../studiotestsupport.h"

#include "canvas/floorscene.h"
#include "canvas/floorview.h"
#include "canvas/regionitem.h"
#include "panels/problemspanel.h"
#include "panels/propertiespanel.h"
#include "panels/roomclassespanel.h"
#include "editing/setmapunderlay.h"
#include "canvas/snapper.h"
#include "editing/editordocument.h"
#include "mainwindow.h"
#include "model/floor.h"
#include "tools/doorwaytool.h"
#include "tools/measuretool.h"
#include "tools/polygontool.h"
#include "tools/rectangletool.h"
#include "tools/selecttool.h"
#include "tools/vertextool.h"

#include <boost/geometry/algorithms/area.hpp>

#include <QCheckBox>
#include <QImage>
#include <QLineEdit>
#include <QPushButton>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <memory>

using namespace musb;
using namespace musb::ui;

namespace {
constexpr double kTol = 1e-9;

bool hasVertex(const Region &r, QPointF p, double tol = 1e-6)
{
    return std::any_of(r.polygon.outer().begin(), r.polygon.outer().end(),
                       [&](const Point &q) { return std::abs(q.x() - p.x()) < tol && std::abs(q.y() - p.y()) < tol; });
}
} // namespace

class TestFloorEditor : public QObject
{
    Q_OBJECT

    std::unique_ptr<MainWindow> m_window;
    doc::EditorDocument *doc() const { return m_window->document(); }
    FloorView *view() const { return m_window->view(); }
    QWidget *viewport() const { return view()->viewport(); }
    const Home &home() const { return doc()->home(); }
    int undoIndex() const { return m_window->document()->undoStack()->index(); }
    QPoint at(QPointF map) const { return view()->mapFromScene(map); }

    void click(QPointF map, Qt::KeyboardModifiers mods = {}) { QTest::mouseClick(viewport(), Qt::LeftButton, mods, at(map)); }
    void drag(QPointF from, QPointF to, Qt::KeyboardModifiers mods = {}, bool release = true)
    {
        QTest::mousePress(viewport(), Qt::LeftButton, mods, at(from));
        for (int i = 1; i <= 5; ++i)
            QTest::mouseMove(viewport(), at(from + (to - from) * (i / 5.0)));
        if (release)
            QTest::mouseRelease(viewport(), Qt::LeftButton, mods, at(to));
    }
    void key(Qt::Key k, Qt::KeyboardModifiers mods = {}) { QTest::keyClick(viewport(), k, mods); }
    template <class T> void use() { m_window->setCurrentTool(m_window->tool<T>()); }

private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    // The grid is drawn from a cache: turning it off, or changing its size, draws anew.
    void theGridFollowsItsSettings()
    {
        const QImage on = viewport()->grab().toImage();
        m_window->snapper()->setGridEnabled(false);
        QTest::qWait(20);
        const QImage off = viewport()->grab().toImage();
        QVERIFY(on != off);
        m_window->snapper()->setGridEnabled(true);
        QTest::qWait(20);
        QCOMPARE(viewport()->grab().toImage(), on);
        m_window->snapper()->setGridSize(1.0);
        QTest::qWait(20);
        QVERIFY(viewport()->grab().toImage() != on);
        m_window->snapper()->setGridSize(0.5);
    }

    void init()
    {
        m_window = test::shownWindow(QSize(1280, 860));
        QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
        doc()->reset(test::twoRooms());
        m_window->snapper()->setGridSize(0.5);
        view()->setPixelsPerMetre(40);
        view()->centerOn(QPointF(6, 3));
        viewport()->setFocus();
    }

    void cleanup() { m_window.reset(); }

    void drawPolygonRoom()
    {
        use<PolygonTool>();
        for (QPointF p : {QPointF(10, 0), QPointF(14, 0), QPointF(14, 3), QPointF(10, 3)})
            click(p);
        QCOMPARE(home().regions.size(), size_t(2)); // not closed yet
        click(QPointF(10.05, 0.05));                 // on the first corner: closes
        QCOMPARE(home().regions.size(), size_t(3));
        QCOMPARE(undoIndex(), 1);
        const Region &r = home().regions.back();
        QCOMPARE(r.polygon.outer().size(), size_t(5)); // 4 corners, closed
        for (QPointF p : {QPointF(10, 0), QPointF(14, 0), QPointF(14, 3), QPointF(10, 3)})
            QVERIFY(hasVertex(r, p));
        QCOMPARE(boost::geometry::area(r.polygon), 12.0); // 4 m × 3 m, counter-clockwise
        QCOMPARE(QString::fromStdString(r.classId), m_window->toolSettings().newRoomClass);

        doc()->undoStack()->undo();
        QCOMPARE(home().regions.size(), size_t(2));
        QCOMPARE(undoIndex(), 0);
        doc()->undoStack()->redo();
        QCOMPARE(home().regions.size(), size_t(3));
    }

    void polygonEnterBackspaceEsc()
    {
        use<PolygonTool>();
        for (QPointF p : {QPointF(10, 0), QPointF(13, 0), QPointF(13, 4), QPointF(12, 6)})
            click(p);
        key(Qt::Key_Backspace); // drops (12, 6)
        key(Qt::Key_Return);
        QCOMPARE(home().regions.size(), size_t(3));
        QCOMPARE(boost::geometry::area(home().regions.back().polygon), 6.0); // the triangle 3 × 4 / 2

        click(QPointF(20, 0));
        click(QPointF(22, 0));
        key(Qt::Key_Escape);
        QVERIFY(m_window->tool<PolygonTool>()->points().isEmpty());
        key(Qt::Key_Return); // nothing left to close
        QCOMPARE(home().regions.size(), size_t(3));
        QCOMPARE(undoIndex(), 1);
    }

    void drawRectangle()
    {
        use<RectangleTool>();
        drag(QPointF(10, 5), QPointF(13, 7));
        QCOMPARE(home().regions.size(), size_t(3));
        QCOMPARE(boost::geometry::area(home().regions.back().polygon), 6.0);
        QVERIFY(hasVertex(home().regions.back(), QPointF(13, 7)));
        // Click–click works as well.
        click(QPointF(20, 0));
        click(QPointF(21, 2));
        QCOMPARE(home().regions.size(), size_t(4));
        QCOMPARE(boost::geometry::area(home().regions.back().polygon), 2.0);
        QCOMPARE(undoIndex(), 2);
    }

    void moveSharedVertexMovesBothRooms()
    {
        use<VertexTool>();
        drag(QPointF(4, 4), QPointF(4.5, 5));
        const Region &a = home().regions[0], &b = home().regions[1];
        QVERIFY(hasVertex(a, QPointF(4.5, 5)));
        QVERIFY(hasVertex(b, QPointF(4.5, 5)));
        QVERIFY(!hasVertex(a, QPointF(4, 4)));
        QVERIFY(!hasVertex(b, QPointF(4, 4)));
        QCOMPARE(undoIndex(), 1); // five mouse moves, one undo step
        QCOMPARE(doc()->undoStack()->count(), 1);
        doc()->undoStack()->undo();
        QVERIFY(hasVertex(home().regions[0], QPointF(4, 4)));
        QVERIFY(hasVertex(home().regions[1], QPointF(4, 4)));
        QCOMPARE(undoIndex(), 0);
    }

    void detachModifierMovesOneRoom()
    {
        use<VertexTool>();
        // Pressed just inside "a": a's corner is the one pulled out of the shared corner.
        drag(QPointF(3.97, 3.97), QPointF(3.47, 4.97), Qt::ControlModifier | Qt::ShiftModifier);
        QVERIFY(hasVertex(home().regions[0], QPointF(3.5, 5)));
        QVERIFY(hasVertex(home().regions[1], QPointF(4, 4)));
        QCOMPARE(undoIndex(), 1);
    }

    void escAbortsVertexDrag()
    {
        use<VertexTool>();
        drag(QPointF(4, 4), QPointF(5, 6), {}, false);
        QVERIFY(hasVertex(home().regions[0], QPointF(5, 6)));
        key(Qt::Key_Escape);
        QTest::mouseRelease(viewport(), Qt::LeftButton, {}, at(QPointF(5, 6)));
        QVERIFY(hasVertex(home().regions[0], QPointF(4, 4)));
        QVERIFY(hasVertex(home().regions[1], QPointF(4, 4)));
        QCOMPARE(doc()->undoStack()->count(), 0); // the aborted drag left no step behind
    }

    void insertAndDeleteVertexOnSharedWall()
    {
        use<VertexTool>();
        QTest::mouseDClick(viewport(), Qt::LeftButton, {}, at(QPointF(4, 1)));
        QCOMPARE(home().regions[0].polygon.outer().size(), size_t(6));
        QCOMPARE(home().regions[1].polygon.outer().size(), size_t(6));
        QVERIFY(hasVertex(home().regions[0], QPointF(4, 1), 0.03));
        QVERIFY(hasVertex(home().regions[1], QPointF(4, 1), 0.03));
        QCOMPARE(undoIndex(), 1);
        key(Qt::Key_Delete); // the new vertex is selected; its twin goes too
        QCOMPARE(home().regions[0].polygon.outer().size(), size_t(5));
        QCOMPARE(home().regions[1].polygon.outer().size(), size_t(5));
        QCOMPARE(undoIndex(), 2);
    }

    void placeDoorwayJoinsNeighbours()
    {
        use<DoorwayTool>();
        m_window->toolSettings().doorWidth = 0.9;
        click(QPointF(4.02, 2));
        QCOMPARE(home().doorways.size(), size_t(1));
        const Doorway &d = home().doorways.front();
        QCOMPARE(QSet<QString>({QString::fromStdString(d.between[0]), QString::fromStdString(d.between[1])}),
                 QSet<QString>({QStringLiteral("a"), QStringLiteral("b")}));
        // Centred at the cursor's place along the wall: y = 2 ± 0.45, on x = 4.
        QVERIFY(std::abs(d.a.x() - 4) < kTol && std::abs(d.b.x() - 4) < kTol);
        QCOMPARE(std::min(d.a.y(), d.b.y()), 1.55);
        QCOMPARE(std::max(d.a.y(), d.b.y()), 2.45);
        QCOMPARE(undoIndex(), 1);
        Floor floor(home());
        QCOMPARE(floor.neighbours(floor.indexOf("a")), std::vector<RegionIndex>{floor.indexOf("b")});
        QCOMPARE(floor.neighbours(floor.indexOf("b")), std::vector<RegionIndex>{floor.indexOf("a")});
        doc()->undoStack()->undo();
        QVERIFY(home().doorways.empty());
    }

    void shiftClickOpensWholeEdge()
    {
        use<DoorwayTool>();
        click(QPointF(4, 3), Qt::ShiftModifier);
        QCOMPARE(home().doorways.size(), size_t(1));
        const Doorway &d = home().doorways.front();
        QCOMPARE(std::min(d.a.y(), d.b.y()), 0.0);
        QCOMPARE(std::max(d.a.y(), d.b.y()), 4.0);
        click(QPointF(2, 2)); // inside a room, no shared wall: nothing
        QCOMPARE(home().doorways.size(), size_t(1));
    }

    void doorwayEndDragsAlongWall()
    {
        use<DoorwayTool>();
        click(QPointF(4, 2));
        const Doorway before = home().doorways.front();
        const QPointF top = before.a.y() > before.b.y() ? QPointF(before.a.x(), before.a.y()) : QPointF(before.b.x(), before.b.y());
        drag(top, QPointF(4.6, 3.5)); // off the wall: projected back onto x = 4
        const Doorway &d = home().doorways.front();
        QCOMPARE(std::max(d.a.y(), d.b.y()), 3.5);
        QVERIFY(std::abs(d.a.x() - 4) < kTol && std::abs(d.b.x() - 4) < kTol);
        QCOMPARE(undoIndex(), 2);
    }

    void selectMoveNudgeDelete()
    {
        use<SelectTool>();
        click(QPointF(6, 2));
        QCOMPARE(m_window->scene()->selectedRegions(), QSet<QString>{QStringLiteral("b")});
        drag(QPointF(6, 2), QPointF(7, 3));
        QVERIFY(hasVertex(home().regions[1], QPointF(5, 1)));
        QVERIFY(hasVertex(home().regions[1], QPointF(9, 5)));
        QVERIFY(hasVertex(home().regions[0], QPointF(4, 4))); // "a" stays
        QCOMPARE(undoIndex(), 1);
        key(Qt::Key_Right); // one grid step
        QVERIFY(hasVertex(home().regions[1], QPointF(5.5, 1)));
        QCOMPARE(undoIndex(), 2);
        click(QPointF(2, 2), Qt::ShiftModifier);
        QCOMPARE(m_window->scene()->selectedRegions().size(), 2);
        key(Qt::Key_Delete);
        QVERIFY(home().regions.empty());
        doc()->undoStack()->undo();
        QCOMPARE(home().regions.size(), size_t(2));
        QCOMPARE(home().regions[0].id, std::string("a"));
    }

    void rubberBandSelects()
    {
        use<SelectTool>();
        drag(QPointF(-1, -1), QPointF(9, 5));
        QCOMPARE(m_window->scene()->selectedRegions().size(), 2);
        key(Qt::Key_Escape);
        QVERIFY(m_window->scene()->selectedRegions().isEmpty());
        QCOMPARE(undoIndex(), 0);
    }

    void measureDistance()
    {
        use<MeasureTool>();
        drag(QPointF(10.1, 0.1), QPointF(12.9, 4.1)); // away from the rooms: the grid, (10, 0) and (13, 4)
        QCOMPARE(m_window->tool<MeasureTool>()->length(), 5.0);
        QCOMPARE(undoIndex(), 0);
        key(Qt::Key_Escape);
        QCOMPARE(m_window->tool<MeasureTool>()->length(), 0.0);
    }

    void snappingToggleAndModifier()
    {
        use<RectangleTool>();
        m_window->snapper()->setEnabled(false);
        drag(QPointF(10.13, 5.07), QPointF(12.13, 6.07));
        QVERIFY(!hasVertex(home().regions.back(), QPointF(10, 5), 1e-3)); // off: where the cursor was
        m_window->snapper()->setEnabled(true);
        drag(QPointF(20.13, 5.07), QPointF(22.13, 6.07), Qt::ControlModifier); // Ctrl inverts: off again
        QVERIFY(!hasVertex(home().regions.back(), QPointF(20, 5), 1e-3));
        drag(QPointF(30.13, 5.07), QPointF(32.13, 6.07)); // on: the grid
        QVERIFY(hasVertex(home().regions.back(), QPointF(30, 5)));
        QVERIFY(hasVertex(home().regions.back(), QPointF(32, 6)));
    }

    void propertiesPanelEditsVerticesAndFlags()
    {
        use<SelectTool>();
        click(QPointF(2, 2));
        PropertiesPanel *panel = m_window->propertiesPanel();
        QTableWidget *table = panel->vertexTable();
        QCOMPARE(table->rowCount(), 4);
        // The row holding (4, 4): set its x to 3.5 by typing.
        int row = -1;
        for (int i = 0; i < table->rowCount(); ++i)
            if (table->item(i, 0)->text().toDouble() == 4 && table->item(i, 1)->text().toDouble() == 4)
                row = i;
        QVERIFY(row >= 0);
        table->item(row, 0)->setText(QStringLiteral("3.5"));
        QVERIFY(hasVertex(home().regions[0], QPointF(3.5, 4)));
        QVERIFY(hasVertex(home().regions[1], QPointF(3.5, 4))); // the shared corner follows, as in a drag
        QCOMPARE(undoIndex(), 1);
        panel->robotAllowedBox()->setChecked(false);
        QVERIFY(!home().regions[0].robotAllowed);
        panel->quietEdit()->setText(QStringLiteral("22:00-24:00, 00:00-07:30"));
        QMetaObject::invokeMethod(panel->quietEdit(), "editingFinished");
        QCOMPARE(home().regions[0].robotQuiet.size(), size_t(2));
        QCOMPARE(home().regions[0].robotQuiet[1].end, 7.5 * 3600);
        QCOMPARE(undoIndex(), 3);
        QCOMPARE(PropertiesPanel::parseWindows(QStringLiteral("07:00-06:00")).has_value(), false);
    }

    // Issue 17: a typed coordinate goes through the same verb as a drag: the neighbour's shared
    // corner and the doorway ends follow, one undo step, and no overlap appears.
    void typedVertexOnSharedWallLeavesNoOverlap()
    {
        use<DoorwayTool>();
        click(QPointF(4.02, 2)); // a doorway in the shared wall x = 4, centred on y = 2
        QCOMPARE(home().doorways.size(), size_t(1));
        const Doorway door = home().doorways[0];
        use<SelectTool>();
        click(QPointF(2, 2));
        QTableWidget *table = m_window->propertiesPanel()->vertexTable();
        int row = -1;
        for (int i = 0; i < table->rowCount(); ++i)
            if (table->item(i, 0)->text().toDouble() == 4 && table->item(i, 1)->text().toDouble() == 4)
                row = i;
        QVERIFY(row >= 0);
        const int before = undoIndex();
        table->item(row, 1)->setText(QStringLiteral("5"));  // (4,4) → (4,5)
        table->item(row, 0)->setText(QStringLiteral("4.8")); // → (4.8,5): the wall leans into "b"
        QVERIFY(hasVertex(home().regions[0], QPointF(4.8, 5)));
        QVERIFY(hasVertex(home().regions[1], QPointF(4.8, 5)));
        QCOMPARE(undoIndex(), before + 2); // one step per typed number
        m_window->problemsPanel()->validateNow();
        for (const Issue &i : m_window->problemsPanel()->issues())
            QVERIFY2(!(i.isError() && i.message.find("overlap") != std::string::npos), i.message.c_str());
        // The doorway stayed in its wall: both ends on the line from (4,0) to (4.8,5).
        const Doorway &moved = home().doorways[0];
        for (const Point &end : {moved.a, moved.b})
            QVERIFY(std::abs(end.x() - 4 - 0.8 * end.y() / 5) < 1e-9);
        // ... at the same share of its length: the wall grew from 4 m high to 5 m.
        QVERIFY(std::abs(moved.a.y() - 1.25 * door.a.y()) < 1e-9 && std::abs(moved.b.y() - 1.25 * door.b.y()) < 1e-9);
        doc()->undoStack()->undo();
        doc()->undoStack()->undo();
        QCOMPARE(undoIndex(), before);
        QVERIFY(hasVertex(home().regions[0], QPointF(4, 4)));
        QVERIFY(hasVertex(home().regions[1], QPointF(4, 4)));
        QVERIFY(std::abs(home().doorways[0].a.x() - door.a.x()) < 1e-12 && std::abs(home().doorways[0].a.y() - door.a.y()) < 1e-12);
    }

    void vertexRowsAreInsertedAndRemovedByTheToolsRules()
    {
        use<SelectTool>();
        click(QPointF(2, 2));
        PropertiesPanel *panel = m_window->propertiesPanel();
        QTableWidget *table = panel->vertexTable();
        // The row of (4,0): its wall runs to (4,4), the wall "b" shares.
        int row = -1;
        for (int i = 0; i < table->rowCount(); ++i)
            if (table->item(i, 0)->text().toDouble() == 4 && table->item(i, 1)->text().toDouble() == 0)
                row = i;
        QVERIFY(row >= 0);
        table->setCurrentCell(row, 0);
        panel->insertVertexButton()->click();
        QCOMPARE(table->rowCount(), 5);
        QVERIFY(hasVertex(home().regions[0], QPointF(4, 2)));
        QVERIFY(hasVertex(home().regions[1], QPointF(4, 2))); // into the shared wall: both rooms
        QCOMPARE(undoIndex(), 1);
        QCOMPARE(table->item(table->currentRow(), 1)->text().toDouble(), 2.0); // the new row is current
        panel->removeVertexButton()->click();
        QCOMPARE(home().regions[0].polygon.outer().size(), size_t(5));
        QCOMPARE(home().regions[1].polygon.outer().size(), size_t(5)); // its twin went too
        QCOMPARE(undoIndex(), 2);
        // Down to three corners, then no further.
        QSignalSpy message(panel, &PropertiesPanel::message);
        table->setCurrentCell(0, 0);
        panel->removeVertexButton()->click();
        QCOMPARE(table->rowCount(), 3);
        table->setCurrentCell(0, 0);
        panel->removeVertexButton()->click();
        QCOMPARE(table->rowCount(), 3);
        QCOMPARE(message.count(), 1);
        QVERIFY(message.front().at(0).toString().contains(u"three"));
        QCOMPARE(undoIndex(), 3);
    }

    void polygonCornersCanBeTyped()
    {
        use<PolygonTool>();
        auto type = [this](const char *text) {
            QTest::keyClicks(viewport(), QString::fromLatin1(text));
            key(Qt::Key_Return);
        };
        type("10,0");   // x, y
        type("@4,0");   // from the last corner
        type("3<90");   // a length and an angle
        QCOMPARE(m_window->tool<PolygonTool>()->points().size(), 3);
        QTest::keyClicks(viewport(), QStringLiteral("9,9"));
        key(Qt::Key_Escape); // drops the typing, not the polygon
        QCOMPARE(m_window->tool<PolygonTool>()->typed(), QString());
        QCOMPARE(m_window->tool<PolygonTool>()->points().size(), 3);
        type("10; 3");  // x; y
        key(Qt::Key_Return); // nothing typed: closes the room
        QCOMPARE(home().regions.size(), size_t(3));
        const Region &r = home().regions.back();
        for (QPointF p : {QPointF(10, 0), QPointF(14, 0), QPointF(14, 3), QPointF(10, 3)})
            QVERIFY2(hasVertex(r, p, 1e-9), qPrintable(QStringLiteral("%1, %2").arg(p.x()).arg(p.y())));
        QCOMPARE(undoIndex(), 1);
    }

    void typedCornerSyntax_data()
    {
        QTest::addColumn<QString>("text");
        QTest::addColumn<bool>("ok");
        QTest::addColumn<QPointF>("expected");
        QTest::newRow("x, y") << "3.5, -2" << true << QPointF(3.5, -2);
        QTest::newRow("x;y decimal commas") << "3,5; -2,25" << true << QPointF(3.5, -2.25);
        QTest::newRow("relative") << "@1, 2" << true << QPointF(2, 3);
        QTest::newRow("polar") << "2<0" << true << QPointF(3, 1);
        QTest::newRow("polar 180") << "@2<180" << true << QPointF(-1, 1);
        QTest::newRow("one number") << "3" << false << QPointF();
        QTest::newRow("three numbers") << "1, 2, 3" << false << QPointF();
        QTest::newRow("not a number") << "a, 2" << false << QPointF();
        QTest::newRow("infinite") << "1e400, 2" << false << QPointF();
    }

    void typedCornerSyntax()
    {
        QFETCH(QString, text);
        QFETCH(bool, ok);
        QFETCH(QPointF, expected);
        const std::optional<QPointF> p = PolygonTool::parseCorner(text, QPointF(1, 1));
        QCOMPARE(p.has_value(), ok);
        if (ok) {
            QVERIFY(std::abs(p->x() - expected.x()) < 1e-12);
            QVERIFY(std::abs(p->y() - expected.y()) < 1e-12);
        }
        QVERIFY(!PolygonTool::parseCorner(QStringLiteral("@1, 2"), std::nullopt)); // nothing to measure from
        QVERIFY(!PolygonTool::parseCorner(QStringLiteral("2<90"), std::nullopt));
    }

    void roomClassInUseIsNotRemoved()
    {
        RoomClassesPanel *panel = m_window->roomClassesPanel();
        QSignalSpy message(panel, &RoomClassesPanel::message);
        QVERIFY(!panel->removeClass(0)); // "private" holds room "a"
        QCOMPARE(message.count(), 1);
        QVERIFY(message.front().at(0).toString().contains(QStringLiteral("a")));
        panel->addClass();
        QCOMPARE(home().classes.size(), size_t(3));
        QVERIFY(panel->removeClass(2));
        QCOMPARE(home().classes.size(), size_t(2));
        QCOMPARE(undoIndex(), 2);
        // Normalised over the classes present: private has one room only (the own room), so
        // common 0.35 / (0.35 + own 0.4).
        QCOMPARE(panel->table()->item(1, RoomClassesPanel::Normalised)->text(), QString::number(0.35 / 0.75, 'f', 3));
    }

    void mapUnderlayIsDrawnUnderTheFloor()
    {
        QTemporaryDir dir;
        QImage image(40, 20, QImage::Format_Grayscale8);
        image.fill(254);
        QVERIFY(image.save(dir.filePath(QStringLiteral("map.pgm"))));
        QFile yaml(dir.filePath(QStringLiteral("map.yaml")));
        QVERIFY(yaml.open(QIODevice::WriteOnly));
        yaml.write("image: map.pgm\nresolution: 0.25\norigin: [-1, -1, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
        yaml.close();
        doc()->undoStack()->push(new doc::SetMapUnderlay(doc(), yaml.fileName()));
        QVERIFY(m_window->scene()->hasUnderlay());
        // 40 × 20 px at 0.25 m from (−1, −1): the floor's bounds now reach (9, 4).
        QCOMPARE(m_window->scene()->floorBounds(), QRectF(-1, -1, 10, 5));
        doc()->undoStack()->undo();
        QVERIFY(!m_window->scene()->hasUnderlay());
    }

    void invalidFeatureDrawnAndListed()
    {
        use<SelectTool>();
        click(QPointF(6, 2));
        drag(QPointF(6, 2), QPointF(4, 2)); // "b" now overlaps "a" by 2 m × 4 m
        m_window->problemsPanel()->validateNow();
        bool listed = false;
        for (const Issue &i : m_window->problemsPanel()->issues())
            listed = listed || (i.isError() && (i.feature == "a" || i.feature == "b"));
        QVERIFY(listed);
        const auto *item = m_window->scene()->regionItem(1);
        const auto *other = m_window->scene()->regionItem(0);
        QVERIFY(item->problem() == RegionItem::Problem::Error || other->problem() == RegionItem::Problem::Error);
    }
};

QTEST_MAIN(TestFloorEditor)
#include "tst_flooreditor.moc"
