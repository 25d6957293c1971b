#include "mainwindow.h"
#include "localeformat.h"

#include "analysis/analysisdocks.h"
#include "analysis/simulationoverlayitem.h"
#include "analysis/simulationpanel.h"
#include "analysis/simulationrun.h"
#include "gettingstarted.h"
#include "homesession.h"
#include "canvas/floorscene.h"
#include "canvas/levelbar.h"
#include "canvas/floorview.h"
#include "canvas/regionitem.h"
#include "canvas/shownlevel.h"
#include "canvas/snapper.h"
#include "canvas/tooloverlay.h"
#include "studiosession.h"
#include "wheelguard.h"
#include "panels/levelspanel.h"
#include "panels/problemspanel.h"
#include "preferencesdialog.h"
#include "panels/propertiespanel.h"
#include "panels/residentspanel.h"
#include "panels/roomclassespanel.h"
#include "panels/scheduleeditor.h"
#include "preview/daysightings.h"
#include "preview/heatlegend.h"
#include "preview/leveloverview.h"
#include "preview/previewactions.h"
#include "preview/previewcontroller.h"
#include "schedules/scheduleimportdialog.h"
#include "preview/previewoverlay.h"
#include "preview/searchpanel.h"
#include "preview/timebar.h"
#include "robot/robotdock.h"
#include "robot/robotpanel.h"
#include "tools/connectortool.h"
#include "tools/doorwaytool.h"
#include "tools/floortoolbars.h"
#include "tools/measuretool.h"
#include "tools/polygontool.h"
#include "tools/rectangletool.h"
#include "tools/selecttool.h"
#include "tools/vertextool.h"

#include "editing/editordocument.h"
#include "document/navmap.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QBoxLayout>
#include <QCheckBox>
#include <QCloseEvent>
#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QScrollArea>
#include <QSettings>
#include <QSlider>
#include <QTabBar>
#include <QStatusBar>
#include <QToolBar>
#include <QUndoView>

#include <algorithm>
#include <utility>

static void initStudioResources()
{
    Q_INIT_RESOURCE(musb_studio);
}

namespace musb::ui {

MainWindow::MainWindow(QWidget *parent)
    : QMainWindow(parent)
    , m_doc(new doc::EditorDocument(this))
    , m_scene(new FloorScene(m_doc, this))
    , m_view(new FloorView(this))
    , m_snapper(new Snapper(this))
    , m_overlay(new ToolOverlay)
{
    initStudioResources();
    WheelGuard::install();
    setObjectName(QStringLiteral("MainWindow"));
    setWindowIcon(QIcon(QStringLiteral(":/icons/musb-studio.svg")));
    m_scene->addItem(m_overlay);
    m_view->setScene(m_scene);
    m_view->setSnapper(m_snapper);
    setCentralWidget(m_view);
    m_session = new HomeSession(m_doc, this);

    createTools();
    createActions();
    createToolBars();
    createDocks();
    createStatusBar();
    createPreview();

    connect(m_doc, &doc::EditorDocument::modifiedChanged, this, &MainWindow::updateTitle);
    connect(m_doc, &doc::EditorDocument::filePathChanged, this, &MainWindow::updateTitle);
    connect(m_doc, &doc::EditorDocument::changed, this, [this](const doc::ChangeEvent &e) {
        if (e.kind == doc::ChangeEvent::Kind::MapChanged || e.kind == doc::ChangeEvent::Kind::Reset
            || e.kind == doc::ChangeEvent::Kind::LevelsChanged)
            m_session->reloadUnderlay(m_scene->currentLevel());
        if (e.kind == doc::ChangeEvent::Kind::ClassesChanged || e.kind == doc::ChangeEvent::Kind::Reset)
            m_floorBars->refreshClassCombo();
    });
    connect(m_view, &FloorView::zoomChanged, this, [this](double ppm) {
        m_overlay->setPixelSize(1 / ppm);
        updateStatus();
    });
    connect(m_view, &FloorView::cursorMoved, this, [this](QPointF p) {
        m_cursorLabel->setText(tr("x %1 m  y %2 m").arg(localeformat::number(p.x(), 2), localeformat::number(p.y(), 2)));
    });
    connect(m_snapper, &Snapper::changed, this, &MainWindow::updateStatus);
    connect(m_session, &HomeSession::opened, this, &MainWindow::adoptDocument);
    connect(m_session, &HomeSession::message, statusBar(), &QStatusBar::showMessage);
    connect(m_session, &HomeSession::underlayChanged, this, [this](const doc::NavMap *map) {
        m_scene->setUnderlay(map);
        m_floorBars->setUnderlay(map);
    });
    // The preview plans with the open home's learned behaviour; the robot keeps what it sees and
    // plans in the open home's database, whichever that is.
    connect(m_session, &HomeSession::storeChanged, this, [this] { m_preview->setLearnedBehaviour(m_session->learned()); });

    readSettings();
    updateTitle();
    updateStatus();
    m_overlay->setPixelSize(1 / m_view->pixelsPerMetre());
}

MainWindow::~MainWindow()
{
    // The document is a child destroyed after this body: its undo stack's last cleanChanged
    // must not reach updateTitle() on a MainWindow that is no longer one (UBSan: vptr).
    disconnect(m_doc, nullptr, this, nullptr);
    // Closing the window hides the docks, and a dock's toggle reaches connectSimulation()'s
    // lambdas, which use this MainWindow (UBSan: vptr).
    for (QDockWidget *dock : findChildren<QDockWidget *>())
        disconnect(dock->toggleViewAction(), nullptr, this, nullptr);
}

void MainWindow::createTools()
{
    EditorContext ctx{m_doc, m_scene, m_view, m_snapper, m_overlay, &m_settings};
    m_tools = {new SelectTool(ctx, this), new PolygonTool(ctx, this), new RectangleTool(ctx, this),
               new VertexTool(ctx, this), new DoorwayTool(ctx, this), new MeasureTool(ctx, this),
               new ConnectorTool(ctx, musb::Connector::Kind::Lift, this),
               new ConnectorTool(ctx, musb::Connector::Kind::Stairs, this)};
    for (AbstractTool *t : m_tools)
        connect(t, &AbstractTool::statusMessage, this, [this](const QString &m) { statusBar()->showMessage(m, 8000); });
}

void MainWindow::setCurrentTool(AbstractTool *tool)
{
    m_view->setTool(tool);
    for (QAction *a : m_toolGroup->actions())
        if (a->data().value<QObject *>() == tool)
            a->setChecked(true);
    statusBar()->showMessage(tool->name(), 3000);
}

void MainWindow::createActions()
{
    QMenu *file = menuBar()->addMenu(tr("&File"));
    file->addAction(QIcon::fromTheme(QStringLiteral("document-new")), tr("&New home"), QKeySequence::New, m_session, &HomeSession::newHome);
    file->addAction(QIcon::fromTheme(QStringLiteral("document-open")), tr("&Open home file…"), QKeySequence::Open, m_session, &HomeSession::open);
    m_recentMenu = file->addMenu(tr("Open &recent"));
    file->addAction(tr("Open the care home &database"), this, [this] {
        if (m_session->maybeSave())
            m_session->openDefault();
    });
    file->addAction(QIcon::fromTheme(QStringLiteral("network-server-database")), tr("Open from data&base…"),
                    QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_O), m_session, &HomeSession::openFromDatabase)
        ->setToolTip(tr("A SQLite file, or a PostgreSQL database that several workstations share"));
    file->addSeparator();
    file->addAction(QIcon::fromTheme(QStringLiteral("document-save")), tr("&Save"), QKeySequence::Save, m_session, &HomeSession::save);
    file->addAction(QIcon::fromTheme(QStringLiteral("document-save-as")), tr("Save &as home file…"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S), m_session, &HomeSession::saveAs);
    file->addSeparator();
    m_openUnderlayAction = file->addAction(tr("Open map &underlay (nav2 map.yaml)…"), m_session, &HomeSession::openUnderlay);
    m_removeUnderlayAction = file->addAction(tr("Remove map underlay"), m_session, &HomeSession::removeUnderlay);
    file->addSeparator();
    file->addAction(tr("&Import schedules from calendars (.ics, .csv)…"), this, [this] {
        const QStringList files = QFileDialog::getOpenFileNames(this, tr("Import schedules"), {},
                                                                tr("Calendars (*.ics *.csv);;All files (*)"));
        if (!files.isEmpty())
            ScheduleImportDialog(m_doc, files, this).exec();
    });
    file->addAction(tr("E&xport schedules (.ics, .csv)…"), this,
                    [this] { ScheduleImportDialog::exportSchedules(this, m_doc->document()); });
    file->addSeparator();
    file->addAction(QIcon::fromTheme(QStringLiteral("application-exit")), tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);

    QMenu *edit = menuBar()->addMenu(tr("&Edit"));
    QAction *undo = m_doc->undoStack()->createUndoAction(this, tr("&Undo"));
    undo->setShortcut(QKeySequence::Undo);
    QAction *redo = m_doc->undoStack()->createRedoAction(this, tr("&Redo"));
    redo->setShortcut(QKeySequence::Redo);
    edit->addAction(undo);
    edit->addAction(redo);
    edit->addSeparator();
    edit->addAction(tr("Select &all rooms"), QKeySequence::SelectAll, this, [this] {
        QSet<QString> all;
        for (const musb::Region &r : m_doc->home().regions)
            if (shownLevel(m_doc->home(), r.level, m_scene->currentLevel()))
                all.insert(QString::fromStdString(r.id));
        m_scene->setSelection(all, {});
    });
    edit->addAction(tr("&Delete selection"), this, [this] { tool<SelectTool>()->deleteSelection(); });
    edit->addSeparator();
    edit->addAction(tr("&Preferences…"), QKeySequence::Preferences, this, [this] {
        PreferencesDialog dialog(this);
        if (dialog.exec() == QDialog::Accepted && dialog.apply())
            statusBar()->showMessage(tr("The new language takes effect when the studio is started again."), 10000);
    });

    m_viewMenu = menuBar()->addMenu(tr("&View"));
    m_viewMenu->addAction(QIcon(QStringLiteral(":/icons/zoom-fit.svg")), tr("&Fit to floor"), QKeySequence(Qt::Key_F), this, &MainWindow::fitToFloor);
    m_viewMenu->addAction(tr("Zoom &in"), QKeySequence::ZoomIn, this, [this] { m_view->zoomBy(1.25, m_view->viewport()->rect().center()); });
    m_viewMenu->addAction(tr("Zoom &out"), QKeySequence::ZoomOut, this, [this] { m_view->zoomBy(0.8, m_view->viewport()->rect().center()); });
    m_viewMenu->addSeparator();
    // Page Up / Page Down go up and down the building (SPEC §14); a one-level home has one level.
    m_viewMenu->addAction(tr("Level &up"), QKeySequence(Qt::Key_PageUp), this,
                          [this] { m_scene->setCurrentLevel(m_scene->currentLevel() + 1); });
    m_viewMenu->addAction(tr("Level &down"), QKeySequence(Qt::Key_PageDown), this,
                          [this] { m_scene->setCurrentLevel(m_scene->currentLevel() - 1); });
    m_onionAction = m_viewMenu->addAction(tr("Show &other levels faintly"));
    m_onionAction->setCheckable(true);
    connect(m_onionAction, &QAction::toggled, m_scene, &FloorScene::setOnionSkin);
    m_viewMenu->addSeparator();

    QMenu *tools = menuBar()->addMenu(tr("&Tools"));
    m_toolGroup = new QActionGroup(this);
    for (AbstractTool *t : m_tools) {
        QAction *a = tools->addAction(t->icon(), t->name());
        a->setShortcut(t->shortcut());
        a->setCheckable(true);
        a->setData(QVariant::fromValue<QObject *>(t));
        a->setToolTip(tr("%1 (%2)").arg(t->name(), t->shortcut().toString(QKeySequence::NativeText)));
        m_toolGroup->addAction(a);
        connect(a, &QAction::triggered, this, [this, t] { setCurrentTool(t); });
    }
    m_toolGroup->actions().front()->setChecked(true);
    m_view->setTool(m_tools.front());
}

void MainWindow::createToolBars()
{
    QToolBar *tools = addToolBar(tr("Tools"));
    tools->setObjectName(QStringLiteral("ToolsToolBar"));
    tools->addActions(m_toolGroup->actions());
    tools->addSeparator();
    tools->addAction(m_viewMenu->actions().front());

    m_floorBars = new FloorToolBars(this, m_doc, m_scene, m_snapper, &m_settings, m_openUnderlayAction,
                                    m_removeUnderlayAction);
    connect(m_floorBars, &FloorToolBars::underlayOpenRequested, m_session, &HomeSession::openUnderlay);
}

// A panel taller than a 768-pixel screen leaves scroll bars rather than a window taller than it.
static QWidget *scrollable(QWidget *panel)
{
    auto *scroll = new QScrollArea;
    scroll->setWidget(panel);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    return scroll;
}

void MainWindow::createDocks()
{
    auto dock = [&](QWidget *w, const QString &title, const QString &name, Qt::DockWidgetArea area) {
        auto *d = new QDockWidget(title, this);
        d->setObjectName(name);
        d->setWidget(scrollable(w));
        addDockWidget(area, d);
        m_viewMenu->addAction(d->toggleViewAction());
        return d;
    };
    m_properties = new PropertiesPanel(m_doc, m_scene);
    m_classes = new RoomClassesPanel(m_doc, this);
    m_residents = new ResidentsPanel(m_doc, m_scene);
    m_schedule = new ScheduleEditor(m_doc);
    m_problems = new ProblemsPanel(m_doc, m_scene);
    m_levelsPanel = new LevelsPanel(m_doc, m_scene);
    auto *history = new QUndoView(m_doc->undoStack());
    history->setEmptyLabel(tr("<opened>"));

    QDockWidget *props = dock(m_properties, tr("Properties"), QStringLiteral("PropertiesDock"), Qt::RightDockWidgetArea);
    QDockWidget *classes = dock(m_classes, tr("Room classes"), QStringLiteral("ClassesDock"), Qt::RightDockWidgetArea);
    QDockWidget *hist = dock(history, tr("History"), QStringLiteral("HistoryDock"), Qt::RightDockWidgetArea);
    QDockWidget *levels = dock(m_levelsPanel, tr("Levels"), QStringLiteral("LevelsDock"), Qt::RightDockWidgetArea);
    tabifyDockWidget(props, classes);
    tabifyDockWidget(classes, levels);
    tabifyDockWidget(classes, hist);
    props->raise();
    // Five tabs (with the robot's) side by side need more than the dock's width, in German most:
    // along its outer edge each title has room to be read whole.
    setTabPosition(Qt::RightDockWidgetArea, QTabWidget::East);
    QDockWidget *residents = dock(m_residents, tr("Residents"), QStringLiteral("ResidentsDock"), Qt::LeftDockWidgetArea);
    QDockWidget *schedule = dock(m_schedule, tr("Schedule"), QStringLiteral("ScheduleDock"), Qt::BottomDockWidgetArea);
    QDockWidget *problems = dock(m_problems, tr("Problems"), QStringLiteral("ProblemsDock"), Qt::BottomDockWidgetArea);
    splitDockWidget(schedule, problems, Qt::Horizontal);
    Q_UNUSED(residents);

    connect(m_problems, &ProblemsPanel::featureActivated, this, &MainWindow::showFeature);
    connect(m_residents, &ResidentsPanel::currentResidentChanged, m_schedule, &ScheduleEditor::setResident);
    connect(m_schedule, &ScheduleEditor::message, this, [this](const QString &m) { statusBar()->showMessage(m, 10000); });
    connect(m_residents, &ResidentsPanel::message, this, [this](const QString &m) { statusBar()->showMessage(m, 10000); });
    connect(m_properties, &PropertiesPanel::message, this, [this](const QString &m) { statusBar()->showMessage(m, 10000); });
    connect(m_classes, &RoomClassesPanel::message, this, [this](const QString &m) { statusBar()->showMessage(m, 10000); });
    connect(m_levelsPanel, &LevelsPanel::message, this, [this](const QString &m) { statusBar()->showMessage(m, 10000); });
}

// The current level: the switcher, the snapper, the underlay and the panels follow the scene's.
void MainWindow::connectLevels()
{
    connect(m_scene, &FloorScene::currentLevelChanged, this, [this](int level) {
        m_snapper->setLevel(level);
        m_session->reloadUnderlay(level);
        statusBar()->showMessage(tr("Level: %1").arg(QString::fromStdString(m_doc->home().levelName(level))), 4000);
    });
    connect(m_problems, &ProblemsPanel::validated, m_levelBar, &LevelBar::setIssues);
    connect(m_levelBar->onionSkin(), &QCheckBox::toggled, m_onionAction, &QAction::setChecked);
    connect(m_onionAction, &QAction::toggled, m_levelBar->onionSkin(), &QCheckBox::setChecked);
    const QList<AbstractTool *> all = m_tools;
    for (AbstractTool *t : all)
        if (auto *place = qobject_cast<ConnectorTool *>(t))
            connect(m_levelsPanel, place->kind() == musb::Connector::Kind::Lift ? &LevelsPanel::placeLiftRequested
                                                                                : &LevelsPanel::placeStairsRequested,
                    this, [this, place] { setCurrentTool(place); });
    // Lifts and stairs join levels: their tools show once the home has two.
    auto showConnectorTools = [this] {
        const bool building = m_doc->home().levelCount() > 1;
        for (QAction *a : m_toolGroup->actions())
            if (qobject_cast<ConnectorTool *>(a->data().value<QObject *>()))
                a->setVisible(building);
    };
    connect(m_doc, &doc::EditorDocument::changed, this, showConnectorTools);
    showConnectorTools();
    // The overview of all levels is there while the home has several, as a tab beside the schedule.
    auto *overview = findChild<QDockWidget *>(QStringLiteral("LevelOverviewDock"));
    auto showOverview = [this, overview](const doc::ChangeEvent &e) {
        if (e.kind != doc::ChangeEvent::Kind::Reset && e.kind != doc::ChangeEvent::Kind::LevelsChanged)
            return;
        // isHidden, not isVisible: a home opened before the window is shown (the studio's start)
        // must hide it too, or a one-level home shows an "All levels" tab.
        const bool building = m_doc->home().levelCount() > 1;
        if (building == overview->isHidden())
            overview->setVisible(building);
    };
    connect(m_doc, &doc::EditorDocument::changed, this, showOverview);
    showOverview(doc::ChangeEvent{});
}

QMenu *MainWindow::floorMenu(QPointF mapPosition)
{
    const int region = m_scene->regionAt(mapPosition);
    if (region < 0)
        return nullptr;
    const Region &r = m_doc->home().regions[std::size_t(region)];
    const QString id = QString::fromStdString(r.id);
    auto *menu = new QMenu(this);
    menu->setAttribute(Qt::WA_DeleteOnClose);
    menu->addSection(QString::fromStdString(r.name.empty() ? r.id : r.name));
    QAction *seen = menu->addAction(tr("Seen…"), this, [this, id] { m_search->recordSighting(id); });
    seen->setObjectName(QStringLiteral("SeenAction"));
    seen->setToolTip(tr("Record that staff saw a resident in this room"));
    return menu;
}

void MainWindow::showFloorMenu(QPointF mapPosition, QPoint globalPosition)
{
    if (QMenu *menu = floorMenu(mapPosition))
        menu->popup(globalPosition);
}

void MainWindow::createPreview()
{
    m_preview = new PreviewController(m_doc, this);
    m_previewOverlay = new PreviewOverlay(m_preview, m_scene, m_view, this);
    m_search = new SearchPanel(m_preview, m_scene);
    // The day's sightings live in the open home's own database (SPEC §15), as its detections do.
    m_sightings = new DaySightings(m_preview, this);
    m_sightings->setDatabase(m_session->store(), m_session->storeHome());
    connect(m_session, &HomeSession::storeChanged, m_sightings,
            [this] { m_sightings->setDatabase(m_session->store(), m_session->storeHome()); });
    m_search->setSightings(m_sightings);
    connect(m_view, &FloorView::contextMenuRequested, this, &MainWindow::showFloorMenu);
    m_timeBar = new TimeBar(m_preview);
    // The legend with the scale bar, the time bar and the plan's timeline sit under the canvas,
    // never over the floor, so that Fit to floor has the whole canvas.
    auto *centre = new QWidget;
    auto *column = new QVBoxLayout(centre);
    column->setContentsMargins(0, 0, 0, 0);
    column->setSpacing(0);
    m_gettingStarted = new GettingStarted(m_doc);
    column->addWidget(m_gettingStarted);
    m_levelBar = new LevelBar(m_doc, m_scene);
    column->addWidget(m_levelBar);
    column->addWidget(takeCentralWidget(), 1);
    column->addWidget(m_previewOverlay->legend());
    column->addWidget(m_timeBar);
    m_view->setScaleBarShown(false);
    m_previewOverlay->setPixelsPerMetre(m_view->pixelsPerMetre());
    connect(m_view, &FloorView::zoomChanged, m_previewOverlay, &PreviewOverlay::setPixelsPerMetre);
    setCentralWidget(centre);

    auto *dock = new QDockWidget(tr("Search"), this);
    dock->setObjectName(QStringLiteral("SearchDock"));
    dock->setWidget(scrollable(m_search));
    addDockWidget(Qt::LeftDockWidgetArea, dock);
    if (auto *residents = findChild<QDockWidget *>(QStringLiteral("ResidentsDock")))
        tabifyDockWidget(residents, dock);
    dock->raise();
    m_viewMenu->addAction(dock->toggleViewAction());

    auto *actions = new PreviewActions(m_preview, m_previewOverlay, m_timeBar, this);
    menuBar()->addMenu(actions->menu());
    m_previewToolBar = actions->toolBar();
    addToolBar(m_previewToolBar);
    connect(actions, &PreviewActions::failed, this, &MainWindow::report);
    connect(actions, &PreviewActions::message, statusBar(), &QStatusBar::showMessage);
    connect(m_search, &SearchPanel::message, this, [this](const QString &m) { statusBar()->showMessage(m, 10000); });
    // The search is part of the session: a restart without a file shows it again.
    connect(m_preview, &PreviewController::queryChanged, this, [this](const Query &q) {
        StudioSession::Search search;
        search.query = q;
        search.query.seen.clear();
        search.afterMinutes = m_search->deadlineMode() == SearchPanel::DeadlineMode::AfterMinutes;
        StudioSession::rememberSearch(search);
    });

    // The Fig. 2 plots, the simulation playback and the experiment; then the robot link, whose
    // reported position can be the search's start region.
    installAnalysisDocks(*this, *m_scene, *m_preview);
    QDockWidget *robot = installRobotDock(*this, *m_scene, *m_preview, *m_session);
    if (auto *panel = robot->findChild<RobotPanel *>()) {
        connect(panel, &RobotPanel::robotRegionChanged, m_search, &SearchPanel::setRobotRegion);
        connect(m_sightings, &DaySightings::sightingRecorded, panel, &RobotPanel::addSighting);
        connect(m_sightings, &DaySightings::sightingRemoved, panel, &RobotPanel::removeSighting);
        connect(panel, &RobotPanel::robotDetected, m_sightings, &DaySightings::noteRobotDetection);
        // One robot on the floor: once the live one connects or is sent a search, a finished
        // simulation's steps aside; the path it was sent (each replan's) is in the legend.
        auto liveRobot = [this] {
            if (auto *simulation = findChild<SimulationPanel *>())
                simulation->stepAside();
        };
        connect(panel, &RobotPanel::linkLive, this, [liveRobot](bool live) {
            if (live)
                liveRobot();
        });
        connect(panel, &RobotPanel::robotPathChanged, this, [this, liveRobot](const QPolygonF &path) {
            m_previewOverlay->legend()->setRobotPathShown(path.size() >= 2);
            if (path.size() >= 2)
                liveRobot();
        });
    }
    auto *overview = new LevelOverview(m_preview, m_previewOverlay);
    auto *overviewDock = new QDockWidget(tr("All levels"), this);
    overviewDock->setObjectName(QStringLiteral("LevelOverviewDock"));
    overviewDock->setWidget(overview);
    addDockWidget(Qt::BottomDockWidgetArea, overviewDock);
    if (auto *schedule = findChild<QDockWidget *>(QStringLiteral("ScheduleDock")))
        tabifyDockWidget(schedule, overviewDock);
    m_viewMenu->addAction(overviewDock->toggleViewAction());
    connect(overview, &LevelOverview::levelRequested, m_scene, &FloorScene::setCurrentLevel);
    arrangeFirstScreen();
    connectSimulation();
    connectLevels();

    connect(m_gettingStarted, &GettingStarted::drawRoomRequested, this, [this] { setCurrentTool(tool<RectangleTool>()); });
    connect(m_gettingStarted, &GettingStarted::openFileRequested, m_session, &HomeSession::open);
    connect(m_gettingStarted, &GettingStarted::openDatabaseRequested, this, [this] {
        if (m_session->maybeSave())
            m_session->openDefault();
    });
    QMenu *help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("&Getting started"), m_gettingStarted, &GettingStarted::showTour);
}

// Every dock a first hour needs is on screen, as a tab where space is short: the robot beside
// the properties (not squeezed under them), the plots and the simulation beside the schedule.
void MainWindow::arrangeFirstScreen()
{
    auto dock = [this](const char *name) { return findChild<QDockWidget *>(QLatin1String(name)); };
    QDockWidget *schedule = dock("ScheduleDock");
    QDockWidget *history = dock("HistoryDock");
    QDockWidget *props = dock("PropertiesDock");
    if (QDockWidget *robot = dock("RobotDock"); robot && history)
        tabifyDockWidget(history, robot);
    for (const char *name : {"plotsDock", "simulationDock"})
        if (QDockWidget *d = dock(name); d && d->widget())
            d->setWidget(scrollable(d->widget()));
    QDockWidget *previous = schedule;
    for (const char *name : {"plotsDock", "simulationDock"})
        if (QDockWidget *d = dock(name); d && previous) {
            d->show();
            tabifyDockWidget(previous, d);
            previous = d;
        }
    if (schedule)
        schedule->raise();
    if (props)
        props->raise();
    if (QDockWidget *search = dock("SearchDock"))
        search->raise();
}

// The docks' first sizes, set once the window has its own (before, the layout has no room to
// share out and the side docks opened about 110 px wide): the side docks as wide as their
// content asks, within a third of the window each, the bottom ones a few rows high.
void MainWindow::sizeFirstScreenDocks()
{
    auto dock = [this](const char *name) { return findChild<QDockWidget *>(QLatin1String(name)); };
    QList<QDockWidget *> sides;
    QList<int> widths;
    // A dock's tabs when it shares its place (Properties, Room classes, …, Robot) count too.
    auto tabsWidth = [this](const QDockWidget *d) {
        for (const QTabBar *bar : findChildren<QTabBar *>(QString(), Qt::FindDirectChildrenOnly))
            for (int i = 0; i < bar->count(); ++i)
                if (bar->tabText(i) == d->windowTitle())
                    return bar->sizeHint().width();
        return 0;
    };
    for (const char *name : {"SearchDock", "PropertiesDock"})
        if (QDockWidget *d = dock(name)) {
            sides << d;
            widths << std::clamp(std::max(d->widget()->sizeHint().width() + 24, tabsWidth(d)), 340, width() / 3);
        }
    resizeDocks(sides, widths, Qt::Horizontal);
    if (QDockWidget *schedule = dock("ScheduleDock"))
        resizeDocks({schedule}, {170}, Qt::Vertical);
}

// One robot and one clock on the floor: a simulated run drawn there follows the preview's time
// (and moves it when played), and the plan's own path steps aside while it is shown.
void MainWindow::connectSimulation()
{
    auto *simulation = findChild<SimulationPanel *>();
    QDockWidget *dock = findChild<QDockWidget *>(QStringLiteral("simulationDock"));
    if (!simulation || !simulation->overlay())
        return;
    connect(simulation, &SimulationPanel::playbackTimeChanged, m_preview, &PreviewController::setTime);
    // Playback on a building shows the level the simulated robot is on (after the preview has
    // followed its plan's robot: the simulated one may be elsewhere).
    connect(simulation, &SimulationPanel::playbackTimeChanged, this, [this, simulation] {
        const auto run = simulation->currentRun();
        if (!m_previewOverlay->follows() || !run || run->floor().levelCount() < 2 || !simulation->overlay()->isVisible())
            return;
        if (const TraceFrame *f = simulation->overlay()->frame(); f && f->robotRegion >= 0)
            m_scene->setCurrentLevel(run->floor().level(f->robotRegion));
    });
    auto follow = [this, simulation] {
        const auto run = simulation->currentRun();
        const bool shown = simulation->overlay() && simulation->overlay()->isVisible() && run;
        m_previewOverlay->setSimulationShown(
            shown ? tr("%1, seed %2").arg(QString::fromStdString(run->strategy)).arg(run->seed) : QString());
    };
    connect(simulation->overlay(), &QGraphicsObject::visibleChanged, this, follow);
    connect(simulation, &SimulationPanel::simulationFinished, this, follow);
    if (dock)
        connect(dock->toggleViewAction(), &QAction::toggled, this, [simulation, follow](bool open) {
            if (simulation->overlay())
                simulation->overlay()->setVisible(open && simulation->currentRun());
            follow();
        });
}

// The toolbars take two rows only when one is too narrow for them all, so that the preview's
// (heatmap, Play, Export) never lands in the ">>" overflow.
void MainWindow::fitToolBars()
{
    if (!m_previewToolBar || toolBarArea(m_previewToolBar) != Qt::TopToolBarArea)
        return;
    int needed = 0;
    for (QToolBar *bar : findChildren<QToolBar *>(QString(), Qt::FindDirectChildrenOnly))
        if (bar->isVisible() && toolBarArea(bar) == Qt::TopToolBarArea)
            needed += bar->sizeHint().width() + 12;
    const bool broken = toolBarBreak(m_previewToolBar);
    // The bars' hints undercount their handles and spacing: break well before they touch.
    const bool wanted = needed + 300 > width();
    if (wanted && !broken)
        insertToolBarBreak(m_previewToolBar);
    else if (!wanted && broken)
        removeToolBarBreak(m_previewToolBar);
}

void MainWindow::resizeEvent(QResizeEvent *event)
{
    QMainWindow::resizeEvent(event);
    fitToolBars();
}

void MainWindow::showEvent(QShowEvent *event)
{
    QMainWindow::showEvent(event);
    fitToolBars(); // the bars' sizes are known once shown
    if (!std::exchange(m_shownBefore, true) && !m_stateRestored)
        sizeFirstScreenDocks();
}

void MainWindow::createStatusBar()
{
    m_cursorLabel = new QLabel;
    m_zoomLabel = new QLabel;
    m_snapLabel = new QLabel;
    m_cursorLabel->setMinimumWidth(190);
    statusBar()->addPermanentWidget(m_cursorLabel);
    statusBar()->addPermanentWidget(m_zoomLabel);
    statusBar()->addPermanentWidget(m_snapLabel);
}

void MainWindow::updateStatus()
{
    m_zoomLabel->setText(tr("zoom %1 px/m").arg(localeformat::number(m_view->pixelsPerMetre(), 1)));
    m_snapLabel->setText(tr("snap: %1").arg(m_snapper->describe()));
    if (m_floorBars)
        m_floorBars->syncGridSize();
}

void MainWindow::updateTitle()
{
    setWindowTitle(tr("%1[*] — M-USB Studio").arg(m_doc->displayName()));
    setWindowModified(m_doc->isModified());
}

void MainWindow::setInteractive(bool interactive)
{
    m_session->setInteractive(interactive);
}

void MainWindow::report(const QString &title, const QString &message)
{
    if (m_session->isInteractive())
        QMessageBox::warning(this, title, message);
    else
        qWarning("%s: %s", qPrintable(title), qPrintable(message));
    statusBar()->showMessage(message, 15000);
}

// A home was opened, recovered or replaced: the whole floor, fitted to the canvas once the
// window is shown (a home opened before it would be fitted to a canvas a few pixels wide).
void MainWindow::adoptDocument(const QString &path)
{
    if (!path.isEmpty())
        addRecentFile(path);
    fitToFloor();
}

bool MainWindow::restoreSession()
{
    // Read the search before opening anything: opening prunes and re-emits the query.
    const std::optional<StudioSession::Search> search = StudioSession::lastSearch();
    const bool reopened = m_session->reopenLast();
    showSearch(search);
    return reopened;
}

bool MainWindow::offerRecovery()
{
    const std::optional<StudioSession::Search> search = StudioSession::lastSearch(); // as above
    if (!m_session->offerRecovery())
        return false;
    showSearch(search);
    return true;
}

void MainWindow::showSearch(const std::optional<StudioSession::Search> &search)
{
    if (!search)
        return;
    m_search->setDeadlineMode(search->afterMinutes ? SearchPanel::DeadlineMode::AfterMinutes
                                                   : SearchPanel::DeadlineMode::AtTime);
    m_preview->setQuery(search->query);
}

void MainWindow::fitToFloor()
{
    m_view->fitRect(m_scene->floorBounds());
}

void MainWindow::showFeature(const QString &id)
{
    const int region = m_doc->regionIndex(id);
    const int door = m_doc->doorwayIndex(id);
    const musb::Home &home = m_doc->home();
    if (region >= 0)
        m_scene->setCurrentLevel(levelOf(home, home.regions[static_cast<size_t>(region)].level));
    else if (door >= 0)
        m_scene->setCurrentLevel(levelOf(home, home.doorways[static_cast<size_t>(door)].level));
    if (const musb::Connector *c = home.findConnector(id.toStdString()); c && !c->stops.empty()) {
        m_levelsPanel->setCurrentConnector(static_cast<int>(c - home.connectors.data()));
        const musb::ConnectorStop &stop = c->stops.front();
        m_scene->setCurrentLevel(levelOf(home, stop.level));
        m_view->fitRect(QRectF(stop.door.x() - 5, stop.door.y() - 5, 10, 10));
        if (auto *levels = findChild<QDockWidget *>(QStringLiteral("LevelsDock")))
            levels->raise();
    } else if (region >= 0) {
        m_scene->setSelection({id}, {});
        m_view->fitRect(m_scene->regionItem(region)->boundingRect().adjusted(-3, -3, 3, 3));
    } else if (door >= 0) {
        m_scene->setSelection({}, {id});
        const musb::Doorway &d = m_doc->home().doorways[static_cast<size_t>(door)];
        m_view->fitRect(QRectF(QPointF(d.a.x(), d.a.y()), QPointF(d.b.x(), d.b.y())).normalized().adjusted(-4, -4, 4, 4));
    } else if (m_doc->residentIndex(id) >= 0) {
        m_residents->setCurrentResident(m_doc->residentIndex(id));
    }
}

void MainWindow::childEvent(QChildEvent *event)
{
    QMainWindow::childEvent(event);
    // A tab bar of docks sharing a place (the right-hand five along the edge) elides its titles
    // once the docks are short, as they are when a bottom dock is raised high: "Eigenscha…". Whole
    // titles with scroll arrows read better. Polished, the layout has set the bar up already.
    if (event->type() == QEvent::ChildPolished)
        if (auto *bar = qobject_cast<QTabBar *>(event->child())) {
            bar->setElideMode(Qt::ElideNone);
            bar->setUsesScrollButtons(true);
        }
}

void MainWindow::closeEvent(QCloseEvent *event)
{
    if (!m_session->maybeSave()) {
        event->ignore();
        return;
    }
    writeSettings();
    m_session->closed();
    event->accept();
}

void MainWindow::addRecentFile(const QString &path)
{
    QSettings settings;
    QStringList recent = settings.value(QStringLiteral("recentFiles")).toStringList();
    recent.removeAll(path);
    recent.prepend(path);
    settings.setValue(QStringLiteral("recentFiles"), recent.mid(0, 10));
    updateRecentMenu();
}

void MainWindow::updateRecentMenu()
{
    m_recentMenu->clear();
    const QStringList recent = QSettings().value(QStringLiteral("recentFiles")).toStringList();
    for (const QString &path : recent)
        m_recentMenu->addAction(QFileInfo(path).fileName(), this, [this, path] {
            if (m_session->maybeSave())
                m_session->openFile(path);
        })->setToolTip(path);
    m_recentMenu->setEnabled(!recent.isEmpty());
}

void MainWindow::readSettings()
{
    QSettings settings;
    restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray());
    m_stateRestored = restoreState(settings.value(QStringLiteral("window/state")).toByteArray());
    m_snapper->setGridSize(settings.value(QStringLiteral("snap/grid"), 0.5).toDouble());
    m_settings.doorWidth = settings.value(QStringLiteral("doorWidth"), 0.9).toDouble();
    m_floorBars->syncDoorWidth();
    updateRecentMenu();
}

void MainWindow::writeSettings()
{
    QSettings settings;
    settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
    settings.setValue(QStringLiteral("window/state"), saveState());
    settings.setValue(QStringLiteral("snap/grid"), m_snapper->gridSize());
    settings.setValue(QStringLiteral("doorWidth"), m_settings.doorWidth);
}

} // namespace musb::ui
