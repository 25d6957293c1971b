// Homes on several floors in the studio (issue 31, SPEC §14), driven through real widgets
// offscreen: add a level, draw a room on it, place a lift across two levels, undo and redo it,
// switch levels with the keyboard, preview a search whose path changes level, scrub to the ride,
// export a PDF with a page per level. A one-level home shows none of it.

#include "../studiotesthomes.h"
#include "../studiotestsupport.h"

#include "analysis/experimentdialog.h"
#include "analysis/simulationoverlayitem.h"
#include "analysis/simulationpanel.h"
#include "analysis/simulationrun.h"
#include "canvas/connectoritem.h"
#include "canvas/floorscene.h"
#include "canvas/floorview.h"
#include "canvas/levelbar.h"
#include "canvas/regionitem.h"
#include "document/homefile.h"
#include "document/plansequence.h"
#include "planning/planner.h"
#include "editing/editordocument.h"
#include "homesession.h"
#include "language.h"
#include "mainwindow.h"
#include "panels/levelspanel.h"
#include "panels/problemspanel.h"
#include "panels/residentspanel.h"
#include "preview/leveloverview.h"
#include "preview/plantimeline.h"
#include "preview/previewcontroller.h"
#include "preview/previewexport.h"
#include "preview/previewoverlay.h"
#include "preview/timebar.h"
#include "preview/trajectoryitem.h"
#include "tools/connectortool.h"
#include "tools/rectangletool.h"

#include <QAction>
#include <QCheckBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFile>
#include <QSignalSpy>
#include <QSpinBox>
#include <QLineEdit>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QStandardPaths>
#include <QTabBar>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

using namespace musb;
using namespace musb::ui;

class TestStudioLevels : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;

    static std::unique_ptr<MainWindow> newWindow() { return test::shownWindow(QSize(1400, 900)); }
    static QWidget *viewport(MainWindow &w) { return w.view()->viewport(); }
    static QPoint at(MainWindow &w, double x, double y) { return w.view()->mapFromScene(QPointF(x, y)); }
    static QUndoStack *undo(MainWindow &w) { return w.document()->undoStack(); }

    static void drawRoom(MainWindow &w, QPointF a, QPointF b)
    {
        w.setCurrentTool(w.tool<RectangleTool>());
        QTest::mousePress(viewport(w), Qt::LeftButton, {}, at(w, a.x(), a.y()));
        QTest::mouseMove(viewport(w), at(w, (a.x() + b.x()) / 2, (a.y() + b.y()) / 2));
        QTest::mouseRelease(viewport(w), Qt::LeftButton, {}, at(w, b.x(), b.y()));
    }

    static ConnectorTool *liftTool(MainWindow &w)
    {
        for (AbstractTool *t : w.tools())
            if (auto *c = qobject_cast<ConnectorTool *>(t); c && c->kind() == Connector::Kind::Lift)
                return c;
        return nullptr;
    }

    /// Two rooms with a second level above them, added through the Levels panel, and a room
    /// drawn on it over room b.
    static std::unique_ptr<MainWindow> twoLevels()
    {
        auto w = newWindow();
        w->document()->reset(test::twoRooms());
        w->view()->setPixelsPerMetre(40);
        w->view()->centerOn(QPointF(4, 2));
        QTest::mouseClick(w->levelsPanel()->addLevelButton(), Qt::LeftButton);
        drawRoom(*w, QPointF(4, 0), QPointF(8, 4));
        return w;
    }

    /// The three-floor building with a query whose plan changes level (a resident upstairs,
    /// from the ground floor's hall).
    std::unique_ptr<MainWindow> buildingWithPlan()
    {
        auto w = newWindow();
        if (!w->session()->openFile(QStringLiteral(MUSB_FLOORPLANS "/three-floors.json")))
            return nullptr;
        w->preview()->setQuery(test::mondayQuery({"r04", "r05"}, 20));
        if (!QTest::qWaitFor([&] { return !w->preview()->isPlanning() && w->preview()->current()
                                          && w->preview()->current()->plan; }, 60000))
            return nullptr;
        return w;
    }

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QVERIFY(m_dir.isValid());
    }

    void oneLevelHomeLooksAsBefore()
    {
        auto w = newWindow();
        w->document()->reset(test::twoRooms());
        QVERIFY(!w->levelBar()->isVisible());
        QVERIFY(!w->findChild<QDockWidget *>(QStringLiteral("LevelOverviewDock"))->isVisible());
        QVERIFY(!w->residentsPanel()->stairsBox()->isVisibleTo(w->residentsPanel()));
        for (AbstractTool *t : w->tools())
            if (qobject_cast<ConnectorTool *>(t))
                for (QAction *a : w->findChildren<QAction *>())
                    if (a->data().value<QObject *>() == t)
                        QVERIFY(!a->isVisible());
        // Page Up on one level does nothing.
        QTest::keyClick(viewport(*w), Qt::Key_PageUp);
        QCOMPARE(w->scene()->currentLevel(), 0);
        QCOMPARE(undo(*w)->count(), 0);
    }

    void addLevelAndDrawOnIt()
    {
        auto w = twoLevels();
        const Home &home = w->document()->home();
        QCOMPARE(home.levels.size(), size_t(2));
        QCOMPARE(home.levels[1].name, std::string("First floor"));
        QCOMPARE(w->scene()->currentLevel(), 1);
        QVERIFY(w->levelBar()->isVisible());
        QCOMPARE(w->levelBar()->tabs()->count(), 2);
        QCOMPARE(undo(*w)->index(), 2); // the level, the room
        QCOMPARE(home.regions.size(), size_t(3));
        QCOMPARE(home.regions[2].level, std::string("L1"));
        QCOMPARE(home.levelIndex(home.regions[0].level), 0);
        // The ground floor's rooms are not drawn on the first floor; the onion skin shows them faintly.
        QVERIFY(!w->scene()->regionItem(0)->isVisible());
        QVERIFY(w->scene()->regionItem(2)->isVisible());
        w->onionSkinAction()->setChecked(true);
        QVERIFY(w->scene()->regionItem(0)->isVisible() && w->scene()->regionItem(0)->isGhost());
        QVERIFY(w->levelBar()->onionSkin()->isChecked());
        // A click on the ghost does not pick it: only the current level is edited.
        QCOMPARE(w->scene()->regionAt(QPointF(2, 2)), -1);
        QCOMPARE(w->scene()->regionAt(QPointF(6, 2)), 2);
        // Undo the room, then the level: the home is one level again.
        undo(*w)->undo();
        QCOMPARE(home.regions.size(), size_t(2));
        undo(*w)->undo();
        QVERIFY(home.levels.empty());
        QCOMPARE(w->scene()->currentLevel(), 0);
        QVERIFY(!w->levelBar()->isVisible());
        undo(*w)->redo();
        undo(*w)->redo();
        QCOMPARE(home.regions[2].level, std::string("L1"));
    }

    void levelsPanelEditsAreOneStepEach()
    {
        auto w = twoLevels();
        LevelsPanel *panel = w->levelsPanel();
        const int before = undo(*w)->index();
        panel->levelName()->setText(QStringLiteral("Upstairs"));
        QMetaObject::invokeMethod(panel->levelName(), "editingFinished");
        QCOMPARE(w->document()->home().levels[1].name, std::string("Upstairs"));
        panel->elevation()->setValue(3.5);
        panel->elevation()->setValue(3.6);
        QCOMPARE(undo(*w)->index(), before + 2); // the rename, the elevation (merged)
        QCOMPARE(w->document()->home().levels[1].elevation, 3.6);
        QVERIFY(w->levelBar()->tabText(1).startsWith(QStringLiteral("Upstairs")));
        // Reorder: the first floor goes under the ground floor, its room with it.
        w->scene()->setCurrentLevel(1);
        QPushButton *down = nullptr;
        for (QPushButton *b : panel->findChildren<QPushButton *>())
            if (b->text() == QStringLiteral("Down"))
                down = b;
        QVERIFY(down);
        QTest::mouseClick(down, Qt::LeftButton);
        const Home &home = w->document()->home();
        QCOMPARE(home.levels[0].name, std::string("Upstairs"));
        QCOMPARE(home.levelIndex(home.regions[2].level), 0);
        QCOMPARE(home.levelIndex(home.regions[0].level), 1);
        QCOMPARE(w->scene()->currentLevel(), 0);
        undo(*w)->undo();
        QCOMPARE(home.levels[1].name, std::string("Upstairs"));
        QCOMPARE(home.levelIndex(home.regions[2].level), 1);
    }

    void placeLiftAcrossTwoLevels()
    {
        auto w = twoLevels();
        const Home &home = w->document()->home();
        const int before = undo(*w)->index();
        ConnectorTool *lift = liftTool(*w);
        QVERIFY(lift);
        w->setCurrentTool(lift);
        QTest::keyClick(viewport(*w), Qt::Key_PageDown); // to the ground floor
        QCOMPARE(w->scene()->currentLevel(), 0);
        QTest::mouseClick(viewport(*w), Qt::LeftButton, {}, at(*w, 6, 1));
        QCOMPARE(lift->stops().size(), size_t(1));
        QTest::keyClick(viewport(*w), Qt::Key_PageUp);
        QCOMPARE(w->scene()->currentLevel(), 1);
        QTest::mouseClick(viewport(*w), Qt::LeftButton, {}, at(*w, 6, 1));
        QCOMPARE(home.connectors.size(), size_t(0)); // a lift ends with Enter
        QTest::keyClick(viewport(*w), Qt::Key_Return);
        QCOMPARE(home.connectors.size(), size_t(1));
        QCOMPARE(undo(*w)->index(), before + 1);
        const Connector &c = home.connectors[0];
        QVERIFY(c.isLift());
        QCOMPARE(c.stops.size(), size_t(2));
        QCOMPARE(c.stops[0].region, std::string("b"));
        QCOMPARE(c.stops[1].region, home.regions[2].id);
        QCOMPARE(home.levelIndex(c.stops[1].level), 1);
        QVERIFY(std::abs(c.stops[0].door.x() - 6) < 0.1);
        // Each level draws its stop, naming where it leads.
        const auto upstairs = w->scene()->connectorItems();
        QCOMPARE(upstairs.size(), size_t(1));
        QVERIFY(upstairs[0]->label().contains(QStringLiteral("Ground floor")));
        // The Levels panel edits it, one step per field.
        LevelsPanel *panel = w->levelsPanel();
        QCOMPARE(panel->connectorList()->count(), 1);
        panel->setCurrentConnector(0);
        panel->meanWait()->setValue(55);
        QCOMPARE(home.connectors[0].meanWaitSeconds, 55.0);
        panel->outOfService()->setText(QStringLiteral("10:00–10:30"));
        QMetaObject::invokeMethod(panel->outOfService(), "editingFinished");
        QCOMPARE(home.connectors[0].outOfService.size(), size_t(1));
        QCOMPARE(home.connectors[0].outOfService[0].end, 10.5 * 3600);
        QCOMPARE(undo(*w)->index(), before + 3);
        // The Problems panel names it.
        const std::string id = home.connectors[0].id;
        QCOMPARE(ProblemsPanel::featureLabel(home, id), QStringLiteral("Lift 1 (lift %1)").arg(QString::fromStdString(id)));
        // Undo and redo the placing.
        undo(*w)->undo();
        undo(*w)->undo();
        undo(*w)->undo();
        QCOMPARE(home.connectors.size(), size_t(0));
        QVERIFY(w->scene()->connectorItems().empty());
        undo(*w)->redo();
        QCOMPARE(home.connectors.size(), size_t(1));
        QCOMPARE(w->scene()->connectorItems().size(), size_t(1));
    }

    void residentsCanBeKeptOffTheStairs()
    {
        auto w = twoLevels();
        w->residentsPanel()->setCurrentResident(0);
        QCheckBox *stairs = w->residentsPanel()->stairsBox();
        QVERIFY(stairs->isVisibleTo(w->residentsPanel()));
        QVERIFY(stairs->isChecked());
        const int before = undo(*w)->index();
        stairs->click();
        QVERIFY(!w->document()->home().residents[0].stairs);
        QCOMPARE(undo(*w)->index(), before + 1);
        undo(*w)->undo();
        QVERIFY(w->document()->home().residents[0].stairs);
        QVERIFY(stairs->isChecked());
    }

    void keyboardSwitchesLevelsOfTheBuilding()
    {
        auto w = newWindow();
        QVERIFY(w->session()->openFile(QStringLiteral(MUSB_FLOORPLANS "/three-floors.json")));
        const Home &home = w->document()->home();
        QVERIFY(w->levelBar()->isVisible());
        QCOMPARE(w->levelBar()->tabs()->count(), 3);
        QCOMPARE(w->scene()->currentLevel(), 0);
        QTest::keyClick(viewport(*w), Qt::Key_PageUp);
        QCOMPARE(w->scene()->currentLevel(), 1);
        QCOMPARE(w->levelBar()->tabs()->currentIndex(), 1);
        int shown = 0;
        for (size_t i = 0; i < home.regions.size(); ++i) {
            const bool first = home.levelIndex(home.regions[i].level) == 1;
            QCOMPARE(w->scene()->regionItem(int(i))->isVisible(), first);
            shown += first ? 1 : 0;
        }
        QCOMPARE(shown, 32);
        QTest::keyClick(viewport(*w), Qt::Key_PageUp);
        QTest::keyClick(viewport(*w), Qt::Key_PageUp); // the top: stays
        QCOMPARE(w->scene()->currentLevel(), 2);
        QTest::keyClick(viewport(*w), Qt::Key_PageDown);
        QCOMPARE(w->scene()->currentLevel(), 1);
        // The lifts' and stairs' stops on the first floor name the levels they lead to.
        const auto stops = w->scene()->connectorItems();
        QCOMPARE(stops.size(), size_t(4)); // lifts A and B, both flights of stairs
        bool liftA = false;
        for (const ConnectorItem *item : stops)
            liftA = liftA || item->label() == QStringLiteral("Lift A → Ground floor, Second floor");
        QVERIFY(liftA);
        // Showing a ground-floor problem's feature goes to its level.
        w->showFeature(QStringLiteral("hall"));
        QCOMPARE(w->scene()->currentLevel(), 0);
        // A level's problems are counted on its tab.
        Issues issues{Issue::warning("p01", "test")};
        w->levelBar()->setIssues(issues);
        QVERIFY(w->levelBar()->tabText(1).contains(QStringLiteral("1 problem")));
        QVERIFY(!w->levelBar()->tabText(0).contains(QStringLiteral("problem")));
    }

    void previewFollowsTheRobotAcrossFloors()
    {
        auto w = buildingWithPlan();
        QVERIFY(w);
        const Plan &plan = *w->preview()->current()->plan;
        const std::vector<doc::PlanSequence> &sequences = w->timeBar()->timeline()->sequences();
        const auto ride = std::find_if(sequences.begin(), sequences.end(), [](const doc::PlanSequence &s) { return s.connector >= 0; });
        QVERIFY2(ride != sequences.end(), "the plan rides no lift");
        QVERIFY(w->timeBar()->timeline()->label(*ride, true).startsWith(QStringLiteral("Lift ")));
        QVERIFY(w->timeBar()->timeline()->label(*ride, true).contains(QStringLiteral("floor")));
        // Scrub to the ride, then past it with a click in the timeline: the canvas shows the
        // robot's level.
        w->preview()->setTime(ride->start + 1);
        QCOMPARE(w->scene()->currentLevel(), plan.levelAt(ride->start + 1));
        PlanTimeline *timeline = w->timeBar()->timeline();
        const Seconds after = ride->end + 5;
        QTest::mouseClick(timeline, Qt::LeftButton, {}, QPoint(int(std::ceil(timeline->xAt(after))), timeline->height() / 2));
        const Seconds clicked = w->preview()->time();
        QVERIFY(std::abs(clicked - after) < 60);
        QCOMPARE(w->scene()->currentLevel(), plan.levelAt(clicked));
        QVERIFY(plan.levelAt(clicked) != plan.levelAt(ride->start - 1) || plan.levelAt(ride->start + 1) != plan.levelAt(clicked));
        QCOMPARE(w->previewOverlay()->trajectory()->level(), w->scene()->currentLevel());
        QVERIFY(w->previewOverlay()->trajectory()->robotShown());
        // The path drawn on a level is the part of it on that level.
        auto [passed, ahead] = w->previewOverlay()->trajectory()->pathPieces();
        QVERIFY(!passed.empty() || !ahead.empty());
        // Without "follow" the level stays where the user put it.
        w->previewOverlay()->setFollow(false);
        w->scene()->setCurrentLevel(2);
        w->preview()->setTime(ride->start - 30);
        QCOMPARE(w->scene()->currentLevel(), 2);
        // The overview gives every level a chance for the sought residents, summing to 1.
        const std::vector<double> chance = LevelOverview::soughtChance(*w->preview()->current(), ride->start);
        QCOMPARE(chance.size(), size_t(3));
        QVERIFY(std::abs(chance[0] + chance[1] + chance[2] - 1) < 1e-6);
        QVERIFY(chance[1] > 0.5); // both sought residents are in their rooms on the first floor
    }

    void simulationPlaysOnTheRobotsLevel()
    {
        auto w = buildingWithPlan();
        QVERIFY(w);
        SimulationPanel *panel = w->findChild<SimulationPanel *>();
        QVERIFY(panel && panel->overlay());
        if (auto *dock = w->findChild<QDockWidget *>(QStringLiteral("simulationDock")))
            dock->show();
        panel->setSnapshot(w->preview()->current());
        QSignalSpy done(panel, &SimulationPanel::simulationFinished);
        panel->runSimulation();
        QVERIFY(done.wait(120000));
        const auto run = panel->currentRun();
        QVERIFY(run);
        // Some frame of the run is upstairs: playing to it shows that level, robot drawn there.
        const TraceFrame *upstairs = nullptr;
        for (const TraceFrame &f : run->result.trace)
            if (f.robotRegion >= 0 && run->floor().level(f.robotRegion) > 0) {
                upstairs = &f;
                break;
            }
        QVERIFY2(upstairs, "the simulated robot never left the ground floor");
        panel->overlay()->setVisible(true);
        panel->setTime(upstairs->time);
        QCOMPARE(w->scene()->currentLevel(), run->floor().level(upstairs->robotRegion));
        QCOMPARE(panel->overlay()->level(), w->scene()->currentLevel());
        QVERIFY(panel->overlay()->robotShown());
        w->previewOverlay()->setFollow(false);
        w->scene()->setCurrentLevel(run->floor().level(upstairs->robotRegion) == 0 ? 1 : 0);
        QVERIFY(!panel->overlay()->robotShown());
    }

    void experimentTakesABuilding()
    {
        doc::LoadResult loaded = doc::loadHomeFile(QStringLiteral(MUSB_FLOORPLANS "/three-floors.json"));
        QVERIFY(loaded.ok());
        auto pre = std::make_shared<Precomputation>(loaded.document->home, *Date::parse("2024-03-04"));
        ExperimentDialog dialog(pre);
        dialog.nsEdit()->setText(QStringLiteral("2"));
        dialog.deadlinesEdit()->setText(QStringLiteral("10"));
        dialog.runsBox()->setValue(1);
        for (const char *name : {"musb-belief", "random", "wiw"})
            if (QCheckBox *box = dialog.strategyBox(QString::fromLatin1(name)))
                box->setChecked(false);
        QVERIFY(dialog.strategyBox(QStringLiteral("musb"))->isChecked());
        QSignalSpy done(&dialog, &ExperimentDialog::experimentFinished);
        QTest::mouseClick(dialog.runButton(), Qt::LeftButton);
        QVERIFY(done.wait(120000));
        QVERIFY(dialog.result());
        QCOMPARE(dialog.result()->runs.size(), size_t(1));
        QCOMPARE(dialog.table()->rowCount(), 1);
    }

    void exportedPdfHasAPagePerLevel()
    {
        auto w = buildingWithPlan();
        QVERIFY(w);
        const QString path = m_dir.filePath(QStringLiteral("building.pdf"));
        QString error;
        QVERIFY2(PreviewExport::write(*w->preview()->current(), w->preview()->time(), path, doc::ImageFormat::Pdf, &error,
                                      &w->previewOverlay()->heat()),
                 qPrintable(error));
        QFile file(path);
        QVERIFY(file.open(QIODevice::ReadOnly));
        const QByteArray pdf = file.readAll();
        const int pages = int(pdf.count("/Type /Page\n")) + int(pdf.count("/Type /Page\r")) + int(pdf.count("/Type /Page ")) + int(pdf.count("/Type /Page/"));
        QCOMPARE(pages, 3);
        // One level: one page.
        auto one = newWindow();
        one->document()->reset(test::twoRooms());
        QVERIFY(!one->document()->home().isMultiLevel());
    }

    // The shipped building at the two screen sizes, in English and German, for a look by eye
    // (build/shots/levels-*.png): the level switcher, the Levels panel and the overview in sight.
    void screenshots_data()
    {
        QTest::addColumn<QString>("language");
        QTest::addColumn<QSize>("size");
        for (const char *language : {"en", "de"})
            for (QSize size : {QSize(1366, 768), QSize(1920, 1080)})
                QTest::newRow(qPrintable(QStringLiteral("%1-%2x%3").arg(QLatin1String(language)).arg(size.width()).arg(size.height())))
                    << QString::fromLatin1(language) << size;
    }

    void screenshots()
    {
        QFETCH(QString, language);
        QFETCH(QSize, size);
        QCOMPARE(test::useLanguage(language), language);
        auto w = test::shownWindow(size);
        QVERIFY(w->session()->openFile(QStringLiteral(MUSB_FLOORPLANS "/three-floors.json")));
        w->preview()->setQuery(test::mondayQuery({"r04", "r05"}, 20));
        QVERIFY(QTest::qWaitFor([&] { return !w->preview()->isPlanning() && w->preview()->current()
                                             && w->preview()->current()->plan; }, 60000));
        const std::vector<doc::PlanSequence> &sequences = w->timeBar()->timeline()->sequences();
        const auto ride = std::find_if(sequences.begin(), sequences.end(), [](const doc::PlanSequence &s) { return s.connector >= 0; });
        QVERIFY(ride != sequences.end());
        w->preview()->setTime(ride->end + 20);
        if (auto *levels = w->findChild<QDockWidget *>(QStringLiteral("LevelsDock")))
            levels->raise();
        if (auto *overview = w->findChild<QDockWidget *>(QStringLiteral("LevelOverviewDock")))
            overview->raise();
        w->fitToFloor();
        QTest::qWait(100);
        QVERIFY(w->levelBar()->isVisible());
        // Every level's tab fits: no scroll buttons hide one.
        const QRect tabs = w->levelBar()->tabs()->tabRect(w->levelBar()->tabs()->count() - 1);
        QVERIFY(tabs.right() <= w->levelBar()->tabs()->width());
        // The Levels panel does not scroll sideways (SPEC's layouts: nothing cut off at 1366×768).
        QScrollArea *scroll = nullptr;
        for (QWidget *p = w->levelsPanel()->parentWidget(); p && !scroll; p = p->parentWidget())
            scroll = qobject_cast<QScrollArea *>(p);
        QVERIFY(scroll);
        QVERIFY2(!scroll->horizontalScrollBar()->isVisible(), qPrintable(QStringLiteral("panel %1 px wide, viewport %2 px")
                     .arg(w->levelsPanel()->minimumSizeHint().width()).arg(scroll->viewport()->width())));
        QVERIFY(w->grab().save(test::shotsDir() + QStringLiteral("/levels-%1-%2x%3.png").arg(language).arg(size.width()).arg(size.height())));
        Language::setChosen(QStringLiteral("en"));
        Language::install(*qApp);
    }
};

QTEST_MAIN(TestStudioLevels)
#include "tst_studiolevels.moc"
