// The main window as a document editor: save, reopen, compare; the modified marker; the
// autosave recovery file; a screenshot of the default home as a test artefact.

#include "../studiotesthomes.h"
#include "../studiotestsupport.h"

#include "autosaver.h"
#include "canvas/floorgeometry.h"
#include "canvas/floorscene.h"
#include "canvas/floorview.h"
#include "editing/editordocument.h"
#include "document/homefile.h"
#include "document/homelocation.h"
#include "homesession.h"
#include "mainwindow.h"
#include "simulation/floorgenerator.h"
#include "store/store.h"
#include "tools/doorwaytool.h"
#include "tools/rectangletool.h"

#include <QDir>
#include <QFile>
#include <QImage>
#include <QSet>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include "canvas/regionitem.h"

using namespace musb;
using namespace musb::ui;

class TestMainWindow : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;

    std::unique_ptr<MainWindow> newWindow() { return test::shownWindow(QSize(1400, 900)); }

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QVERIFY(m_dir.isValid());
    }

    void saveReopenCompare()
    {
        const QString path = m_dir.filePath(QStringLiteral("edited.json"));
        auto w = newWindow();
        w->document()->reset(test::twoRooms());
        w->view()->setPixelsPerMetre(40);
        w->view()->centerOn(QPointF(6, 3));
        QVERIFY(!w->isWindowModified());
        // Edit with the tools: a doorway and a new room.
        w->setCurrentTool(w->tool<DoorwayTool>());
        QTest::mouseClick(w->view()->viewport(), Qt::LeftButton, {}, w->view()->mapFromScene(QPointF(4, 2)));
        w->setCurrentTool(w->tool<RectangleTool>());
        QTest::mousePress(w->view()->viewport(), Qt::LeftButton, {}, w->view()->mapFromScene(QPointF(8, 0)));
        QTest::mouseMove(w->view()->viewport(), w->view()->mapFromScene(QPointF(9, 2)));
        QTest::mouseRelease(w->view()->viewport(), Qt::LeftButton, {}, w->view()->mapFromScene(QPointF(10, 4)));
        QCOMPARE(w->document()->undoStack()->index(), 2);
        QVERIFY(w->isWindowModified());
        QVERIFY(w->windowTitle().contains(QStringLiteral("[*]")));

        QVERIFY(w->session()->saveToFile(path));
        QVERIFY(!w->isWindowModified());
        QVERIFY(!w->document()->isModified());
        const QByteArray saved = doc::serializeHome(w->document()->document());

        auto reopened = newWindow();
        QVERIFY(reopened->session()->openFile(path));
        const Home &a = w->document()->home();
        const Home &b = reopened->document()->home();
        QCOMPARE(b.regions.size(), size_t(3));
        QCOMPARE(b.doorways.size(), size_t(1));
        QCOMPARE(b.doorways[0].between[0], a.doorways[0].between[0]);
        QCOMPARE(b.regions[2].polygon.outer().size(), a.regions[2].polygon.outer().size());
        QCOMPARE(doc::serializeHome(reopened->document()->document()), saved);
        QVERIFY(!reopened->isWindowModified());
        QCOMPARE(reopened->document()->filePath(), QFileInfo(path).absoluteFilePath());
    }

    void autosaveWritesRecovery()
    {
        auto w = newWindow();
        w->document()->reset(test::twoRooms(), m_dir.filePath(QStringLiteral("source.json")));
        Autosaver saver(w->document());
        saver.setSourcePath(w->document()->filePath());
        QVERIFY(!saver.writeNow()); // nothing unsaved yet
        w->setCurrentTool(w->tool<DoorwayTool>());
        w->view()->setPixelsPerMetre(40);
        w->view()->centerOn(QPointF(4, 2));
        QTest::mouseClick(w->view()->viewport(), Qt::LeftButton, {}, w->view()->mapFromScene(QPointF(4, 2)));
        QVERIFY(w->document()->isModified());
        QVERIFY(saver.writeNow());
        bool found = false;
        for (const Autosaver::Recovery &r : Autosaver::leftOver())
            if (r.sourcePath == w->document()->filePath()) {
                found = true;
                doc::LoadResult loaded = doc::loadHomeFile(r.recoveryFile);
                QVERIFY(loaded.document);
                QCOMPARE(loaded.document->home.doorways.size(), size_t(1));
            }
        QVERIFY(found);
        saver.discard();
        for (const Autosaver::Recovery &r : Autosaver::leftOver())
            QVERIFY(r.sourcePath != w->document()->filePath());
    }

    // SPEC §8: a save over another workstation's newer change is refused, and the studio can
    // reload the stored version instead of merging.
    void aRefusedSharedSaveCanBeReloaded()
    {
        auto w = newWindow();
        QVERIFY(w->session()->openDefault());
        const QString storedName = QString::fromStdString(w->document()->home().name);
        const std::string original = w->document()->home().regions.front().name;

        // Another workstation renames the first region and saves first.
        {
            const auto other = store::Store::openDefault(doc::defaultHomeFile());
            store::StoredHome theirs = other->loadHome(storedName);
            theirs.document.home.regions.front().name = "Their name";
            other->saveHome(storedName, theirs.document, theirs.version);
        }

        // Our edit of the same home, then a save: refused, our edit kept in the window.
        musb::Region mine = w->document()->home().regions.front();
        mine.name = "My name";
        w->document()->setRegion(0, mine);
        w->document()->markUnsaved();
        QVERIFY(!w->session()->save());
        QCOMPARE(w->document()->home().regions.front().name, std::string("My name"));
        QVERIFY(w->document()->isModified());
        {
            const auto check = store::Store::openDefault(doc::defaultHomeFile());
            QCOMPARE(check->loadHome(storedName).document.home.regions.front().name, std::string("Their name"));
        }

        // Reloading shows their version, and a save after it succeeds (no conflict any more).
        QVERIFY(w->session()->reloadFromDatabase());
        QCOMPARE(w->document()->home().regions.front().name, std::string("Their name"));
        QVERIFY(!w->document()->isModified());
        mine = w->document()->home().regions.front();
        mine.name = original;
        w->document()->setRegion(0, mine);
        w->document()->markUnsaved();
        QVERIFY(w->session()->save());
    }

    void screenshotOfDefaultHome()
    {
        auto w = newWindow();
        QVERIFY(w->session()->openDefault());
        QVERIFY(w->document()->home().regions.size() >= 10);
        QTest::qWait(50);
        const QImage shot = w->grab().toImage();
        const QString dir = QStringLiteral(MUSB_BINARY_DIR) + QStringLiteral("/test-artefacts");
        QDir().mkpath(dir);
        QVERIFY(shot.save(dir + QStringLiteral("/studio-main-window.png")));
        // Not blank: many colours, and the canvas is not one flat background.
        QSet<QRgb> colours;
        for (int y = 0; y < shot.height(); y += 3)
            for (int x = 0; x < shot.width(); x += 3)
                colours.insert(shot.pixel(x, y));
        QVERIFY2(colours.size() > 40, qPrintable(QString::number(colours.size())));
        const QImage canvas = w->view()->viewport()->grab().toImage();
        const QRgb background = canvas.pixel(2, 2);
        int other = 0, total = 0;
        for (int y = 0; y < canvas.height(); y += 4)
            for (int x = 0; x < canvas.width(); x += 4, ++total)
                other += canvas.pixel(x, y) != background;
        QVERIFY2(other > total / 5, qPrintable(QStringLiteral("%1 of %2").arg(other).arg(total)));
    }

    void buildingShowsItsFirstLevel()
    {
        // SPEC §14 until the studio learns levels: a building opens as a one-level home does,
        // showing its ground floor; the upper floors are kept, not drawn, and cannot be picked.
        auto w = newWindow();
        QVERIFY(w->session()->openFile(QStringLiteral(MUSB_FLOORPLANS "/three-floors.json")));
        const musb::Home &home = w->document()->home();
        QVERIFY(home.levels.size() == 3);
        int shown = 0, hidden = 0;
        for (size_t i = 0; i < home.regions.size(); ++i) {
            const bool ground = home.levelIndex(home.regions[i].level) == 0;
            QCOMPARE(w->scene()->regionItem(static_cast<int>(i))->isVisible(), ground);
            (ground ? shown : hidden) += 1;
        }
        QVERIFY(shown >= 15 && hidden >= 60);
        const int p01 = home.regionIndex("p01"); // first floor, above the dining hall
        QVERIFY(p01 >= 0);
        const musb::Point inside = w->document()->home().regions[static_cast<size_t>(p01)].polygon.outer().front();
        const int picked = w->scene()->regionAt(QPointF(inside.x() + 0.5, inside.y() - 0.5));
        QVERIFY(picked < 0 || home.levelIndex(home.regions[static_cast<size_t>(picked)].level) == 0);
        // The wall between rooms 101 and 102 upstairs lies inside the dining hall below: no door
        // can go there on the ground floor's drawing; the corridor's walls below can take one.
        QVERIFY(!musb::ui::sharedWallNear(home, 0, QPointF(3.5, 9.5), 0.3));
        const auto corridor = musb::ui::sharedWallNear(home, 0, QPointF(3.25, 5.0), 0.3);
        QVERIFY(corridor);
        QCOMPARE(home.levelIndex(home.regions[static_cast<size_t>(corridor->a)].level), 0);
        QCOMPARE(home.levelIndex(home.regions[static_cast<size_t>(corridor->b)].level), 0);
        QTest::qWait(50);
        const QString dir = QStringLiteral(MUSB_BINARY_DIR) + QStringLiteral("/test-artefacts");
        QDir().mkpath(dir);
        QVERIFY(w->grab().toImage().save(dir + QStringLiteral("/studio-building.png")));
    }
};

QTEST_MAIN(TestMainWindow)
#include "tst_mainwindow.moc"
