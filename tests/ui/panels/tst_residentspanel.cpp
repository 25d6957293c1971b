// Adding a resident (issue 15, item 5): a free private room is given at once, or a new one is
// made in the same undo step; the room list offers private rooms only; new rooms get names no
// other room has.

#include "../studiotesthomes.h"
#include "../studiotestsupport.h"

#include "canvas/floorview.h"
#include "editing/additem.h"
#include "editing/editordocument.h"
#include "editing/featureedit.h"
#include "language.h"
#include "mainwindow.h"
#include "panels/residentspanel.h"
#include "tools/rectangletool.h"

#include <QComboBox>
#include <QDockWidget>
#include <QStatusBar>
#include <QSignalSpy>
#include <QTableWidget>
#include <QUndoStack>
#include <QPushButton>
#include <QStandardItemModel>
#include <QStandardPaths>
#include <QTest>

#include <set>

using namespace musb;
using namespace musb::ui;

class TestResidentsPanel : public QObject
{
    Q_OBJECT

    std::unique_ptr<MainWindow> m_window;
    doc::EditorDocument *doc() const { return m_window->document(); }
    const Home &home() const { return doc()->home(); }
    ResidentsPanel *panel() const { return m_window->residentsPanel(); }
    QComboBox *roomList() const { return panel()->findChild<QComboBox *>(QStringLiteral("ResidentRoom")); }
    void clickAdd() { QTest::mouseClick(panel()->findChild<QPushButton *>(QStringLiteral("AddResident")), Qt::LeftButton); }
    const RoomClass *classOf(const std::string &region) const
    {
        const Region *r = home().findRegion(region);
        return r ? home().findClass(r->classId) : nullptr;
    }
    int errorsAbout(const std::string &id) const
    {
        int n = 0;
        for (const Issue &i : doc()->validate())
            n += i.isError() && (i.feature == id || i.message.find(id) != std::string::npos);
        return n;
    }

private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void init()
    {
        m_window = test::shownWindow(QSize(1280, 860));
        QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
        doc::HomeDocument d = test::twoRooms();
        d.home.regions[0].name = "Room 1"; // as p01 in the default home
        doc()->reset(std::move(d));
    }

    void cleanup() { m_window.reset(); }

    // No private room is free ("a" is Alice's): Add makes one, and resident and room are one step.
    void addMakesANewPrivateRoomInOneStep()
    {
        const int before = doc()->undoStack()->index();
        clickAdd();
        QCOMPARE(home().residents.size(), size_t(2));
        QCOMPARE(home().regions.size(), size_t(3));
        const Resident &added = home().residents.back();
        QCOMPARE(added.room, home().regions.back().id);
        QVERIFY(classOf(added.room) && classOf(added.room)->isPrivate);
        QCOMPARE(errorsAbout(added.id), 0);
        QCOMPARE(errorsAbout(added.room), 0); // beside the floor: it overlaps nothing
        QCOMPARE(doc()->undoStack()->index(), before + 1);
        std::set<std::string> names;
        for (const Region &r : home().regions)
            QVERIFY2(names.insert(r.name).second, r.name.c_str());
        doc()->undoStack()->undo();
        QCOMPARE(home().residents.size(), size_t(1));
        QCOMPARE(home().regions.size(), size_t(2));
    }

    void addGivesAFreePrivateRoom()
    {
        Region c = test::rectRegion("c", "private", 0, 4, 4, 8);
        c.name = "Room 7";
        doc()->undoStack()->push(new doc::AddRegion(doc(), c));
        const int before = doc()->undoStack()->index();
        clickAdd();
        QCOMPARE(home().regions.size(), size_t(3)); // nothing new made
        QCOMPARE(home().residents.back().room, std::string("c"));
        QCOMPARE(errorsAbout(home().residents.back().id), 0);
        QCOMPARE(doc()->undoStack()->index(), before + 1);
    }

    // The list holds private rooms only (corridors, showers, the common room are not offered),
    // another resident's room cannot be chosen, and "new private room" is one of the choices.
    void roomListOffersPrivateRoomsOnly()
    {
        clickAdd();
        QComboBox *list = roomList();
        QVERIFY(list);
        QStringList offered;
        for (int i = 0; i < list->count(); ++i)
            offered << list->itemData(i).toString();
        QVERIFY2(!offered.contains(QStringLiteral("b")), qPrintable(offered.join(u',')));
        QVERIFY(offered.contains(QStringLiteral("a")));
        auto *model = qobject_cast<QStandardItemModel *>(list->model());
        QVERIFY(model);
        QVERIFY(!model->item(list->findData(QStringLiteral("a")))->isEnabled()); // Alice's
        for (const QString &id : offered)
            if (!id.isEmpty() && home().findRegion(id.toStdString()))
                QVERIFY(classOf(id.toStdString())->isPrivate);
        // Choosing "new private room" for Alice: one step, her old room left free.
        panel()->setCurrentResident(0);
        const int before = doc()->undoStack()->index();
        const int entry = roomList()->count() - 1;
        roomList()->setCurrentIndex(entry);
        emit roomList()->activated(entry);
        QCOMPARE(doc()->undoStack()->index(), before + 1);
        QVERIFY(home().residents[0].room != "a");
        QVERIFY(classOf(home().residents[0].room)->isPrivate);
    }

    // A room drawn with the rectangle tool gets id room-1 but not the name "Room 1", which "a" has.
    void drawnRoomsGetUniqueNames()
    {
        m_window->setCurrentTool(m_window->tool<RectangleTool>());
        FloorView *view = m_window->view();
        view->setPixelsPerMetre(40);
        view->centerOn(QPointF(10, 3));
        auto drag = [&](QPointF a, QPointF b) {
            QTest::mousePress(view->viewport(), Qt::LeftButton, {}, view->mapFromScene(a));
            for (int i = 1; i <= 5; ++i)
                QTest::mouseMove(view->viewport(), view->mapFromScene(a + (b - a) * (i / 5.0)));
            QTest::mouseRelease(view->viewport(), Qt::LeftButton, {}, view->mapFromScene(b));
        };
        drag(QPointF(9, 0), QPointF(11, 2));
        drag(QPointF(12, 0), QPointF(14, 2));
        QCOMPARE(home().regions.size(), size_t(4));
        std::set<std::string> names;
        for (const Region &r : home().regions)
            QVERIFY2(names.insert(r.name).second, r.name.c_str());
        QVERIFY(doc()->uniqueRegionName(QStringLiteral("Room %1"), 1) != QStringLiteral("Room 1"));
    }

    // Issue 29, item 6: a From typed past its To was silently undone. The To moves along, the
    // absence keeping its length, and the panel says so; a To before its From is refused, with why.
    void anAbsencesFromPastItsToTakesTheToAlong_data() { test::addLanguageRows(); }
    void anAbsencesFromPastItsToTakesTheToAlong()
    {
        QFETCH(QString, language);
        QCOMPARE(test::useLanguage(language), language);
        m_window = test::shownWindow(QSize(1366, 768)); // in the language
        doc()->reset(test::twoRooms());
        m_window->findChild<QDockWidget *>(QStringLiteral("ResidentsDock"))->raise();
        doc::HomeDocument d = doc()->document();
        d.home.residents[0].absent = {{Date{2024, 3, 4}, Date{2024, 3, 6}, "hospital"}};
        doc()->reset(std::move(d));
        panel()->setCurrentResident(0);
        auto *table = panel()->findChild<QTableWidget *>();
        QVERIFY(table);
        QCOMPARE(table->rowCount(), 1);
        QSignalSpy said(panel(), &ResidentsPanel::message);
        const int steps = doc()->undoStack()->count();
        table->item(0, 0)->setText(QStringLiteral("2024-03-10")); // as typed into the cell
        const Absence &moved = home().residents[0].absent.at(0);
        QCOMPARE(moved.from.toString(), std::string("2024-03-10"));
        QCOMPARE(moved.to.toString(), std::string("2024-03-12"));
        QCOMPARE(moved.reason, std::string("hospital"));
        QCOMPARE(doc()->undoStack()->count(), steps + 1);
        QCOMPARE(table->item(0, 1)->text(), QStringLiteral("2024-03-12"));
        QVERIFY(!said.isEmpty());
        QVERIFY2(said.last().at(0).toString().contains(QStringLiteral("2024-03-12")), qPrintable(said.last().at(0).toString()));
        QCOMPARE(m_window->statusBar()->currentMessage(), said.last().at(0).toString());
        QTest::qWait(30);
        QVERIFY(m_window->grab().save(test::shotsDir() + QStringLiteral("/absence-moved-%1-1366x768.png").arg(language)));
        // an end before the start: refused, the reason given, nothing changed
        table->item(0, 1)->setText(QStringLiteral("2024-03-01"));
        QCOMPARE(home().residents[0].absent.at(0).to.toString(), std::string("2024-03-12"));
        QCOMPARE(doc()->undoStack()->count(), steps + 1);
        const QString refused = QCoreApplication::translate("musb::ui::ResidentsPanel",
                                                            "An absence cannot end before it starts: %1 is before %2. The dates were put back.");
        QCOMPARE(said.last().at(0).toString(), refused.arg(QStringLiteral("2024-03-01"), QStringLiteral("2024-03-10")));
        QCOMPARE(table->item(0, 1)->text(), QStringLiteral("2024-03-12"));
        doc()->undoStack()->undo();
        QCOMPARE(home().residents[0].absent.at(0).from.toString(), std::string("2024-03-04"));
        Language::setChosen(QStringLiteral("en"));
        Language::install(*qApp);
        Language::setChosen(QString());
    }
};

QTEST_MAIN(TestResidentsPanel)
#include "tst_residentspanel.moc"
