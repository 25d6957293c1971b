// What a care coordinator meets in a first hour (issue 15, items 2, 7 and 8): the legend and
// the scale bar off the floor and Fit to floor using the whole canvas; every toolbar on screen
// at 1366 and 1920 px (no ">>" overflow); the docks a first hour needs in view, the robot's not
// squeezed; a simulation on the preview's clock instead of over its path; icons that exist in
// any font; History in words; a Save As shortcut; no stale vertex handle after undo; the
// getting-started band; screenshots at 1366×768 and 1920×1080.

#include "../studiotesthomes.h"
#include "../studiotestsupport.h"

#include "analysis/simulationoverlayitem.h"
#include "analysis/simulationpanel.h"
#include "canvas/floorscene.h"
#include "canvas/floorview.h"
#include "canvas/tooloverlay.h"
#include "editing/editordocument.h"
#include "gettingstarted.h"
#include "language.h"
#include "homesession.h"
#include "mainwindow.h"
#include "panels/propertiespanel.h"
#include "preview/heatlegend.h"
#include "preview/previewcontroller.h"
#include "preview/previewoverlay.h"
#include "preview/trajectoryitem.h"
#include "tools/rectangletool.h"
#include "tools/vertextool.h"

#include <QDir>
#include <QDockWidget>
#include <QLabel>
#include <QLineEdit>
#include <QMenuBar>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSlider>
#include <QStandardPaths>
#include <QToolBar>
#include <QToolButton>
#include <QUndoStack>
#include <QTest>

using namespace musb;
using namespace musb::ui;
using musb::test::mondayQuery;
using musb::test::shotsDir;

namespace {

QRect inWindow(const QWidget *w)
{
    return QRect(w->mapTo(w->window(), QPoint(0, 0)), w->size());
}

} // namespace

class TestFirstHour : public QObject
{
    Q_OBJECT

    std::unique_ptr<MainWindow> m_window;
    PreviewController *preview() const { return m_window->preview(); }
    bool waitShown() { return QTest::qWaitFor([&] { return !preview()->isPlanning(); }, 20000); }
    QDockWidget *dock(const char *name) const { return m_window->findChild<QDockWidget *>(QLatin1String(name)); }

    /// Visible, and not hidden behind another tab of its group.
    bool onScreen(QDockWidget *d) const { return d && d->isVisible() && !d->visibleRegion().isEmpty(); }
    bool reachable(QDockWidget *d) const
    {
        if (!d || !d->isVisible())
            return false;
        if (onScreen(d))
            return true;
        for (QDockWidget *other : m_window->tabifiedDockWidgets(d))
            if (onScreen(other))
                return true; // one click on its tab
        return false;
    }

    void openDefaultWithPlan(QSize size)
    {
        m_window = test::shownWindow(size);
        QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
        QVERIFY(m_window->session()->openFile(QStringLiteral(MUSB_FLOORPLANS "/default-home.json")));
        preview()->setQuery(mondayQuery({"r01", "r04", "r09"}, 45));
        QVERIFY(waitShown());
        QVERIFY(preview()->current()->hasPlan());
        preview()->setTime(preview()->query().start + 14 * 60);
        QTest::qWait(50);
        m_window->fitToFloor();
        QTest::qWait(50);
    }

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        // As the studio starts (English here): its plural forms, "120 rooms entered".
        Language::setChosen(QStringLiteral("en"));
        QCOMPARE(Language::install(*qApp), QStringLiteral("en"));
    }
    void cleanup() { m_window.reset(); }

    void firstScreen_data()
    {
        QTest::addColumn<QSize>("size");
        QTest::newRow("1366x768") << QSize(1366, 768);
        QTest::newRow("1600x1000") << QSize(1600, 1000);
        QTest::newRow("1920x1080") << QSize(1920, 1080);
    }

    void firstScreen()
    {
        QFETCH(QSize, size);
        openDefaultWithPlan(size);

        // The window fits the screen it is made for, and the canvas is not squeezed.
        QVERIFY2(m_window->height() <= size.height(), qPrintable(QString::number(m_window->height())));
        QVERIFY2(m_window->view()->viewport()->height() >= size.height() / 4,
                 qPrintable(QString::number(m_window->view()->viewport()->height())));
        // Item 2: the legend is not on the canvas, and Fit to floor shows the whole floor there.
        HeatLegend *legend = m_window->previewOverlay()->legend();
        QWidget *viewport = m_window->view()->viewport();
        QVERIFY(legend->isVisible());
        QVERIFY(!viewport->isAncestorOf(legend) && !m_window->view()->isAncestorOf(legend));
        QVERIFY2(!inWindow(legend).intersects(inWindow(viewport)), "the legend covers the canvas");
        const QRect floor = m_window->view()->mapFromScene(m_window->scene()->floorBounds()).boundingRect();
        QVERIFY2(viewport->rect().contains(floor), "Fit to floor leaves part of the floor out");
        QVERIFY(floor.width() > viewport->width() * 0.8 || floor.height() > viewport->height() * 0.8);

        // Item 7: no toolbar overflows; the preview's heatmap, Play and Export are on screen.
        for (QToolBar *bar : m_window->findChildren<QToolBar *>()) {
            if (!bar->isVisible())
                continue;
            auto *more = bar->findChild<QToolButton *>(QStringLiteral("qt_toolbar_ext_button"));
            QVERIFY2(!more || !more->isVisible(), qPrintable(bar->windowTitle() + QStringLiteral(" overflows")));
        }
        QToolBar *previewBar = m_window->previewToolBar();
        QVERIFY(previewBar && previewBar->isVisible());
        for (QAction *a : previewBar->actions())
            if (QWidget *w = previewBar->widgetForAction(a); w && a->isVisible())
                QVERIFY2(w->isVisible() && inWindow(w).right() <= m_window->width(), qPrintable(a->text()));
        // The docks a first hour needs are on screen or one tab away, the robot's among them
        // with room for more than two rows.
        for (const char *name : {"SearchDock", "ResidentsDock", "ScheduleDock", "ProblemsDock", "PropertiesDock",
                                 "plotsDock", "simulationDock", "RobotDock"})
            QVERIFY2(reachable(dock(name)), name);
        QDockWidget *robot = dock("RobotDock");
        robot->raise();
        QTest::qWait(20);
        QVERIFY2(robot->height() > size.height() / 3, qPrintable(QString::number(robot->height())));

        // The search panel fits its dock: nothing scrolls sideways, the deadline's "at" field included.
        dock("SearchDock")->raise();
        QTest::qWait(20);
        auto *area = qobject_cast<QScrollArea *>(dock("SearchDock")->widget());
        QVERIFY(area && area->widget());
        QVERIFY2(area->horizontalScrollBar()->maximum() == 0, qPrintable(QString::number(area->horizontalScrollBar()->maximum())));
        for (const char *name : {"SearchStart", "DeadlineMinutes", "DeadlineTime", "SearchFrom", "SearchStatus"}) {
            auto *field = area->widget()->findChild<QWidget *>(QLatin1String(name));
            QVERIFY2(field, name);
            const QRect r(field->mapTo(area->viewport(), QPoint()), field->size());
            QVERIFY2(r.left() >= 0 && r.right() < area->viewport()->width(), name);
        }

        const QString shot = shotsDir() + QStringLiteral("/studio-%1x%2.png").arg(size.width()).arg(size.height());
        dock("SearchDock")->raise();
        dock("PropertiesDock")->raise();
        QTest::qWait(50);
        QVERIFY(m_window->grab().save(shot));
    }

    // Item 7: a simulated run is shown on the preview's clock; the plan's path steps aside and
    // the legend says which is shown; closing the Simulation panel brings the plan back.
    void simulationSharesThePreviewClock()
    {
        openDefaultWithPlan(QSize(1366, 768));
        auto *simulation = m_window->findChild<SimulationPanel *>();
        QVERIFY(simulation);
        TrajectoryItem *path = m_window->previewOverlay()->trajectory();
        QVERIFY(path->isVisible());
        simulation->runSimulation();
        QVERIFY(QTest::qWaitFor([&] { return simulation->currentRun() != nullptr; }, 30000));
        QVERIFY(simulation->overlay()->isVisible());
        QVERIFY(m_window->previewOverlay()->isSimulationShown());
        QVERIFY(!path->isVisible());
        QVERIFY2(m_window->previewOverlay()->legend()->note().contains(QLatin1String("Simulation")),
                 qPrintable(m_window->previewOverlay()->legend()->note()));
        // one clock: moving either moves the other
        const Seconds t = (simulation->slider()->minimum() + simulation->slider()->maximum()) / 2;
        simulation->setTime(t);
        QCOMPARE(preview()->time(), t);
        preview()->setTime(t + 60);
        QCOMPARE(simulation->overlay()->time(), t + 60);
        dock("simulationDock")->toggleViewAction()->trigger(); // closed
        QVERIFY(!simulation->overlay()->isVisible());
        QVERIFY(path->isVisible());
        QVERIFY(!m_window->previewOverlay()->isSimulationShown());
    }

    // Item 8, the small ones.
    void smallThings()
    {
        m_window = test::shownWindow(QSize(1366, 768));
        QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
        doc::EditorDocument *doc = m_window->document();
        doc->reset(test::twoRooms());

        // Save As has a shortcut.
        bool saveAs = false;
        for (QAction *a : m_window->menuBar()->actions().front()->menu()->actions())
            if (a->text().contains(QLatin1String("as home file")))
                saveAs = !a->shortcut().isEmpty();
        QVERIFY(saveAs);

        // History in words: "Move 1 vertex", "Move 2 vertices"; one rename is one step.
        FloorView *view = m_window->view();
        view->setPixelsPerMetre(40);
        view->centerOn(QPointF(4, 2));
        m_window->setCurrentTool(m_window->tool<VertexTool>());
        auto drag = [&](QPointF a, QPointF b) {
            QTest::mousePress(view->viewport(), Qt::LeftButton, {}, view->mapFromScene(a));
            for (int i = 1; i <= 5; ++i)
                QTest::mouseMove(view->viewport(), view->mapFromScene(a + (b - a) * (i / 5.0)));
            QTest::mouseRelease(view->viewport(), Qt::LeftButton, {}, view->mapFromScene(b));
        };
        QUndoStack *undo = doc->undoStack();
        drag(QPointF(0, 0), QPointF(-0.5, -0.5));
        QCOMPARE(undo->text(undo->index() - 1), QStringLiteral("Move 1 vertex"));
        QTest::mouseClick(view->viewport(), Qt::LeftButton, {}, view->mapFromScene(QPointF(2, 2))); // deselect
        drag(QPointF(4, 4), QPointF(4.5, 4.5)); // the shared corner: both rooms' vertices
        QCOMPARE(undo->text(undo->index() - 1), QStringLiteral("Move 2 vertices"));

        // No stale handle after undo: every handle the tool shows is on a vertex of the floor.
        undo->undo();
        ToolOverlay *overlay = nullptr;
        for (QGraphicsItem *item : m_window->scene()->items())
            if (auto *o = dynamic_cast<ToolOverlay *>(item))
                overlay = o;
        QVERIFY(overlay);
        QVERIFY(!overlay->handles().empty());
        for (const ToolOverlay::Handle &h : overlay->handles()) {
            bool onVertex = false;
            for (const Region &r : doc->home().regions)
                for (const Point &p : r.polygon.outer())
                    onVertex |= std::abs(p.x() - h.point.x()) < 1e-9 && std::abs(p.y() - h.point.y()) < 1e-9;
            QVERIFY2(onVertex, qPrintable(QStringLiteral("stale handle at %1, %2").arg(h.point.x()).arg(h.point.y())));
        }

        m_window->scene()->setSelection({QStringLiteral("a")}, {});
        QLineEdit *name = m_window->propertiesPanel()->nameEdit();
        QVERIFY(name->isEnabled());
        const int before = undo->index();
        name->setText(QStringLiteral("Kitchen"));
        emit name->editingFinished(); // Return
        emit name->editingFinished(); // and the focus leaving the field
        QCOMPARE(undo->index(), before + 1);
        QCOMPARE(undo->count(), before + 1);
        QCOMPARE(doc->home().regions[0].name, std::string("Kitchen"));

        // The problem icons are images (DejaVu has no ⛔), and long messages wrap, not cut.
        QVERIFY(!QIcon(QStringLiteral(":/icons/error.svg")).pixmap(16).isNull());
        QVERIFY(!QIcon(QStringLiteral(":/icons/warning.svg")).pixmap(16).isNull());
        for (QLabel *label : m_window->findChildren<QLabel *>())
            QVERIFY2(!label->text().contains(QChar(0x26D4)), qPrintable(label->text()));
    }

    // The getting-started band: on an empty home it says how to begin (and its buttons work);
    // with a home it shows the four steps until "Got it"; it never covers the floor.
    void gettingStarted()
    {
        m_window = test::shownWindow(QSize(1366, 768));
        QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
        GettingStarted *band = m_window->gettingStarted();
        m_window->session()->newHome();
        QCOMPARE(band->page(), GettingStarted::Page::EmptyHome);
        QVERIFY(band->isVisible());
        QVERIFY(!inWindow(band).intersects(inWindow(m_window->view()->viewport())));
        auto *text = band->findChild<QLabel *>(QStringLiteral("GettingStartedText"));
        QVERIFY(text->text().contains(QLatin1String("no rooms")));
        for (QPushButton *b : band->findChildren<QPushButton *>())
            if (b->text() == QLatin1String("Draw a room"))
                b->click();
        QCOMPARE(m_window->view()->tool(), static_cast<AbstractTool *>(m_window->tool<RectangleTool>()));
        m_window->document()->reset(test::twoRooms());
        QVERIFY(band->page() == GettingStarted::Page::Tour || GettingStarted::tourDone());
        if (band->page() == GettingStarted::Page::Tour) {
            for (QPushButton *b : band->findChildren<QPushButton *>())
                if (b->text() == QLatin1String("Got it"))
                    b->click();
            QCOMPARE(band->page(), GettingStarted::Page::None);
            QVERIFY(!band->isVisible());
            QVERIFY(GettingStarted::tourDone());
        }
        band->showTour(); // Help → Getting started
        QCOMPARE(band->page(), GettingStarted::Page::Tour);
    }
};

QTEST_MAIN(TestFirstHour)
#include "tst_firsthour.moc"
