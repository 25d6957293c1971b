#include "mainwindow.h"

#include "analysis/analysisdocks.h"
#include "analysis/simulationoverlayitem.h"
#include "analysis/simulationpanel.h"
#include "analysis/simulationrun.h"
#include "autosaver.h"
#include "databasedialog.h"
#include "databasehome.h"
#include "gettingstarted.h"
#include "canvas/floorscene.h"
#include "canvas/floorview.h"
#include "canvas/regionitem.h"
#include "canvas/snapper.h"
#include "canvas/tooloverlay.h"
#include "studiosession.h"
#include "panels/problemspanel.h"
#include "preferencesdialog.h"
#include "panels/propertiespanel.h"
#include "panels/residentspanel.h"
#include "panels/roomclassespanel.h"
#include "panels/scheduleeditor.h"
#include "preview/heatlegend.h"
#include "preview/previewactions.h"
#include "preview/previewcontroller.h"
#include "preview/previewexport.h"
#include "schedules/scheduleimportdialog.h"
#include "preview/previewoverlay.h"
#include "preview/searchpanel.h"
#include "preview/timebar.h"
#include "robot/robotdock.h"
#include "robot/robotpanel.h"
#include "tools/doorwaytool.h"
#include "tools/measuretool.h"
#include "tools/polygontool.h"
#include "tools/rectangletool.h"
#include "tools/selecttool.h"
#include "tools/vertextool.h"

#include "editing/editordocument.h"
#include "document/homefile.h"
#include "document/mapunderlay.h"
#include "document/navmap.h"
#include "editing/setmapunderlay.h"
#include "simulation/floorgenerator.h"
#include "store/homeloader.h"
#include "store/storeerror.h"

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
#include <QInputDialog>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QPrintDialog>
#include <QPrinter>
#include <QScrollArea>
#include <QSettings>
#include <QSlider>
#include <QStatusBar>
#include <QToolBar>
#include <QUndoView>

#include <utility>

static void initStudioResources()
{
    Q_INIT_RESOURCE(musb_studio);
}

namespace musb::ui {

namespace {

/// "feature: message" per fault.
QStringList issueLines(const musb::Issues &issues)
{
    QStringList lines;
    for (const musb::Issue &i : issues)
        lines << (i.feature.empty() ? QString::fromStdString(i.message)
                                    : QStringLiteral("%1: %2").arg(QString::fromStdString(i.feature), QString::fromStdString(i.message)));
    return lines;
}

QString issuesText(const musb::Issues &issues)
{
    return issueLines(issues).join(QLatin1Char('\n'));
}

} // namespace

MainWindow::MainWindow(QWidget *parent)
    : QMainWindow(parent)
    , m_doc(new doc::EditorDocument(this))
    , m_scene(new FloorScene(m_doc, this))
    , m_view(new FloorView(this))
    , m_snapper(new Snapper(this))
    , m_overlay(new ToolOverlay)
{
    initStudioResources();
    setObjectName(QStringLiteral("MainWindow"));
    setWindowIcon(QIcon(QStringLiteral(":/icons/musb-studio.svg")));
    m_scene->addItem(m_overlay);
    m_view->setScene(m_scene);
    m_view->setSnapper(m_snapper);
    setCentralWidget(m_view);
    m_autosaver = new Autosaver(m_doc, this);

    createTools();
    createActions();
    createToolBars();
    createDocks();
    createStatusBar();
    createPreview();

    connect(m_doc, &doc::EditorDocument::modifiedChanged, this, &MainWindow::updateTitle);
    connect(m_doc, &doc::EditorDocument::filePathChanged, this, &MainWindow::updateTitle);
    connect(m_doc, &doc::EditorDocument::changed, this, [this](const doc::ChangeEvent &e) {
        if (e.kind == doc::ChangeEvent::Kind::MapChanged || e.kind == doc::ChangeEvent::Kind::Reset)
            reloadUnderlay();
        if (e.kind == doc::ChangeEvent::Kind::ClassesChanged || e.kind == doc::ChangeEvent::Kind::Reset)
            refreshClassCombo();
    });
    connect(m_view, &FloorView::zoomChanged, this, [this](double ppm) {
        m_overlay->setPixelSize(1 / ppm);
        updateStatus();
    });
    connect(m_view, &FloorView::cursorMoved, this, [this](QPointF p) {
        m_cursorLabel->setText(tr("x %1 m  y %2 m").arg(p.x(), 0, 'f', 2).arg(p.y(), 0, 'f', 2));
    });
    connect(m_snapper, &Snapper::changed, this, &MainWindow::updateStatus);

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
               new VertexTool(ctx, this), new DoorwayTool(ctx, this), new MeasureTool(ctx, this)};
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
    file->addAction(QIcon::fromTheme(QStringLiteral("document-new")), tr("&New home"), QKeySequence::New, this, &MainWindow::newHome);
    file->addAction(QIcon::fromTheme(QStringLiteral("document-open")), tr("&Open home file…"), QKeySequence::Open, this, &MainWindow::open);
    m_recentMenu = file->addMenu(tr("Open &recent"));
    file->addAction(tr("Open the care home &database"), this, [this] { if (maybeSave()) openDefault(); });
    file->addAction(QIcon::fromTheme(QStringLiteral("network-server-database")), tr("Open from data&base…"),
                    QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_O), this, &MainWindow::openFromDatabase)
        ->setToolTip(tr("A SQLite file, or a PostgreSQL database that several workstations share"));
    file->addSeparator();
    file->addAction(QIcon::fromTheme(QStringLiteral("document-save")), tr("&Save"), QKeySequence::Save, this, &MainWindow::save);
    file->addAction(QIcon::fromTheme(QStringLiteral("document-save-as")), tr("Save &as home file…"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S), this, &MainWindow::saveAs);
    file->addSeparator();
    m_openUnderlayAction = file->addAction(tr("Open map &underlay (nav2 map.yaml)…"), this, &MainWindow::openUnderlay);
    m_removeUnderlayAction = file->addAction(tr("Remove map underlay"), this, &MainWindow::removeUnderlay);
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

    QToolBar *snap = addToolBar(tr("Snapping"));
    snap->setObjectName(QStringLiteral("SnappingToolBar"));
    auto toggle = [&](const QString &icon, const QString &text, bool on, auto setter) {
        QAction *a = snap->addAction(QIcon(icon), text);
        a->setCheckable(true);
        a->setChecked(on);
        connect(a, &QAction::toggled, m_snapper, setter);
        return a;
    };
    m_snapAction = toggle(QStringLiteral(":/icons/snap.svg"), tr("Snapping (hold Ctrl to invert)"), m_snapper->isEnabled(), &Snapper::setEnabled);
    m_snapAction->setShortcut(QKeySequence(Qt::Key_N));
    toggle(QStringLiteral(":/icons/snap-grid.svg"), tr("Snap to grid"), m_snapper->gridEnabled(), &Snapper::setGridEnabled);
    toggle(QStringLiteral(":/icons/snap-vertex.svg"), tr("Snap to vertices"), m_snapper->vertexEnabled(), &Snapper::setVertexEnabled);
    toggle(QStringLiteral(":/icons/snap-edge.svg"), tr("Snap to edges"), m_snapper->edgeEnabled(), &Snapper::setEdgeEnabled);
    m_gridSize = new QDoubleSpinBox;
    m_gridSize->setRange(0.01, 10);
    m_gridSize->setDecimals(2);
    m_gridSize->setSingleStep(0.05);
    m_gridSize->setSuffix(tr(" m"));
    m_gridSize->setValue(m_snapper->gridSize());
    m_gridSize->setToolTip(tr("Grid size"));
    connect(m_gridSize, &QDoubleSpinBox::valueChanged, m_snapper, &Snapper::setGridSize);
    snap->addWidget(m_gridSize);

    QToolBar *room = addToolBar(tr("New features"));
    room->setObjectName(QStringLiteral("FeatureToolBar"));
    room->addWidget(new QLabel(tr(" New room: ")));
    m_classCombo = new QComboBox;
    m_classCombo->setToolTip(tr("The class of the rooms you draw"));
    connect(m_classCombo, &QComboBox::currentIndexChanged, this,
            [this] { m_settings.newRoomClass = m_classCombo->currentData().toString(); });
    room->addWidget(m_classCombo);
    room->addWidget(new QLabel(tr(" Doorway: ")));
    m_doorWidth = new QDoubleSpinBox;
    m_doorWidth->setRange(0.3, 5);
    m_doorWidth->setDecimals(2);
    m_doorWidth->setSingleStep(0.1);
    m_doorWidth->setSuffix(tr(" m"));
    m_doorWidth->setValue(m_settings.doorWidth);
    m_doorWidth->setToolTip(tr("Width of a doorway placed with a click"));
    connect(m_doorWidth, &QDoubleSpinBox::valueChanged, this, [this](double w) { m_settings.doorWidth = w; });
    room->addWidget(m_doorWidth);

    QToolBar *underlay = addToolBar(tr("Map underlay"));
    underlay->setObjectName(QStringLiteral("UnderlayToolBar"));
    underlay->addAction(QIcon(QStringLiteral(":/icons/underlay.svg")), tr("Open map underlay…"), this, &MainWindow::openUnderlay);
    underlay->addWidget(new QLabel(tr(" Opacity ")));
    m_underlayOpacity = new QSlider(Qt::Horizontal);
    m_underlayOpacity->setRange(0, 100);
    m_underlayOpacity->setValue(60);
    m_underlayOpacity->setMaximumWidth(110);
    connect(m_underlayOpacity, &QSlider::valueChanged, this, [this](int v) { m_scene->setUnderlayOpacity(v / 100.0); });
    underlay->addWidget(m_underlayOpacity);
    m_underlayLock = new QCheckBox(tr("Lock"));
    m_underlayLock->setToolTip(tr("A locked underlay cannot be replaced, removed or faded by accident"));
    connect(m_underlayLock, &QCheckBox::toggled, this, [this](bool locked) {
        m_underlayOpacity->setEnabled(!locked);
        m_openUnderlayAction->setEnabled(!locked);
        m_removeUnderlayAction->setEnabled(!locked && m_scene->hasUnderlay());
    });
    underlay->addWidget(m_underlayLock);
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
    auto *history = new QUndoView(m_doc->undoStack());
    history->setEmptyLabel(tr("<opened>"));

    QDockWidget *props = dock(m_properties, tr("Properties"), QStringLiteral("PropertiesDock"), Qt::RightDockWidgetArea);
    QDockWidget *classes = dock(m_classes, tr("Room classes"), QStringLiteral("ClassesDock"), Qt::RightDockWidgetArea);
    QDockWidget *hist = dock(history, tr("History"), QStringLiteral("HistoryDock"), Qt::RightDockWidgetArea);
    tabifyDockWidget(props, classes);
    tabifyDockWidget(classes, hist);
    props->raise();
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
}

void MainWindow::createPreview()
{
    m_preview = new PreviewController(m_doc, this);
    m_previewOverlay = new PreviewOverlay(m_preview, m_scene, m_view, this);
    m_search = new SearchPanel(m_preview, m_scene);
    m_timeBar = new TimeBar(m_preview);
    // The legend with the scale bar, the time bar and the plan's timeline sit under the canvas,
    // never over the floor, so that Fit to floor has the whole canvas.
    auto *centre = new QWidget;
    auto *column = new QVBoxLayout(centre);
    column->setContentsMargins(0, 0, 0, 0);
    column->setSpacing(0);
    m_gettingStarted = new GettingStarted(m_doc);
    column->addWidget(m_gettingStarted);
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
    connect(actions, &PreviewActions::exportRequested, this, &MainWindow::exportPreview);
    connect(actions, &PreviewActions::printRequested, this, &MainWindow::printPreview);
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
    QDockWidget *robot = installRobotDock(*this, *m_scene, *m_preview);
    if (auto *panel = robot->findChild<RobotPanel *>())
        connect(panel, &RobotPanel::robotRegionChanged, m_search, &SearchPanel::setRobotRegion);
    arrangeFirstScreen();
    connectSimulation();

    connect(m_gettingStarted, &GettingStarted::drawRoomRequested, this, [this] { setCurrentTool(tool<RectangleTool>()); });
    connect(m_gettingStarted, &GettingStarted::openFileRequested, this, &MainWindow::open);
    connect(m_gettingStarted, &GettingStarted::openDatabaseRequested, this, [this] {
        if (maybeSave())
            openDefault();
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
    resizeDocks({dock("SearchDock"), props}, {320, 320}, Qt::Horizontal);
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
}

void MainWindow::exportPreview()
{
    const SnapshotPtr s = m_preview->current();
    if (!s || !s->plan) {
        report(tr("Nothing to export"), tr("Choose the residents to find in the Search panel first."));
        return;
    }
    QSettings settings;
    const QString path = QFileDialog::getSaveFileName(this, tr("Export the preview"),
                                                      QDir(settings.value(QStringLiteral("lastDir")).toString()).filePath(QStringLiteral("plan.png")),
                                                      tr("PNG image (*.png);;SVG drawing (*.svg);;PDF document (*.pdf)"));
    if (path.isEmpty())
        return;
    settings.setValue(QStringLiteral("lastDir"), QFileInfo(path).absolutePath());
    QString error;
    if (!PreviewExport::write(*s, m_preview->time(), path, PreviewExport::formatOf(path), &error,
                              &m_previewOverlay->heat()))
        report(tr("Cannot export %1").arg(QFileInfo(path).fileName()), error);
    else
        statusBar()->showMessage(tr("Exported %1").arg(QDir::toNativeSeparators(path)), 5000);
}

void MainWindow::printPreview()
{
    const SnapshotPtr s = m_preview->current();
    if (!s || !s->plan) {
        report(tr("Nothing to print"), tr("Choose the residents to find in the Search panel first."));
        return;
    }
    QPrinter printer(QPrinter::HighResolution);
    printer.setPageOrientation(QPageLayout::Landscape);
    QPrintDialog dialog(&printer, this);
    if (dialog.exec() == QDialog::Accepted && !PreviewExport::print(*s, m_preview->time(), printer, &m_previewOverlay->heat()))
        report(tr("Cannot print"), tr("The printer could not be opened."));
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
    m_zoomLabel->setText(tr("zoom %1 px/m").arg(m_view->pixelsPerMetre(), 0, 'f', 1));
    m_snapLabel->setText(tr("snap: %1").arg(m_snapper->describe()));
    if (m_gridSize && m_gridSize->value() != m_snapper->gridSize())
        m_gridSize->setValue(m_snapper->gridSize());
}

void MainWindow::updateTitle()
{
    setWindowTitle(tr("%1[*] — M-USB Studio").arg(m_doc->displayName()));
    setWindowModified(m_doc->isModified());
}

void MainWindow::refreshClassCombo()
{
    const QString keep = m_settings.newRoomClass;
    QSignalBlocker block(m_classCombo);
    m_classCombo->clear();
    for (const musb::RoomClass &c : m_doc->home().classes)
        m_classCombo->addItem(QString::fromStdString(c.name.empty() ? c.id : c.name), QString::fromStdString(c.id));
    int index = m_classCombo->findData(keep);
    if (index < 0)
        index = std::max(0, m_classCombo->findData(QStringLiteral("common")));
    m_classCombo->setCurrentIndex(index);
    m_settings.newRoomClass = m_classCombo->currentData().toString();
}

void MainWindow::report(const QString &title, const QString &message)
{
    if (m_interactive)
        QMessageBox::warning(this, title, message);
    else
        qWarning("%s: %s", qPrintable(title), qPrintable(message));
    statusBar()->showMessage(message, 15000);
}

void MainWindow::adoptDocument(const QString &path)
{
    if (!path.isEmpty())
        addRecentFile(path);
    fitToFloor();
    const QList<QVariant> last = QSettings().value(QStringLiteral("view/") + QString::fromUtf8(m_doc->displayName().toUtf8().toBase64())).toList();
    if (last.size() == 3) {
        m_view->setPixelsPerMetre(last[2].toDouble());
        m_view->centerOn(last[0].toDouble(), last[1].toDouble());
    }
    m_autosaver->setSourcePath(path);
    // The preview plans with what the database learned of this home (Eq. 5–6), as musb plan --db
    // and the robot link do; a home file carries no L_l.
    if (m_preview)
        m_preview->setLearnedBehaviour(m_database ? m_database->learned(m_doc->home()) : m_doc->learnedBehaviour());
}

bool MainWindow::openFile(const QString &path)
{
    doc::LoadResult loaded = doc::loadHomeFile(path);
    const QStringList faults = issueLines(loaded.issues);
    if (!loaded.document) {
        report(tr("Cannot open %1").arg(QFileInfo(path).fileName()), faults.join(QLatin1Char('\n')));
        return false;
    }
    forgetDatabase();
    m_doc->reset(std::move(*loaded.document), QFileInfo(path).absoluteFilePath());
    adoptDocument(m_doc->filePath());
    StudioSession::rememberFile(m_doc->filePath());
    if (!faults.isEmpty())
        report(tr("%1 has faults").arg(QFileInfo(path).fileName()),
               tr("The home was opened as far as it could be read; fix these and save:\n%1")
                   .arg(faults.mid(0, 30).join(QLatin1Char('\n'))));
    else
        statusBar()->showMessage(tr("Opened %1").arg(QDir::toNativeSeparators(path)), 5000);
    return true;
}

bool MainWindow::saveToFile(const QString &path)
{
    QString error;
    doc::HomeDocument saved = m_doc->document();
    if (!doc::placeMapFor(saved, m_doc->filePath(), path, &error) || !doc::saveHomeFile(saved, path, &error)) {
        report(tr("Cannot save %1").arg(QFileInfo(path).fileName()), error);
        return false;
    }
    forgetDatabase();
    m_doc->setFilePath(QFileInfo(path).absoluteFilePath());
    // The map now lies beside the file, or is named from it; a home file refers to its map by
    // that path alone, so a later save never writes a carried copy over the user's map files.
    if (saved.mapPath != m_doc->document().mapPath || m_doc->document().map)
        m_doc->setMapUnderlay(saved.mapPath, std::nullopt);
    m_doc->markSaved();
    m_autosaver->discard();
    m_autosaver->setSourcePath(m_doc->filePath());
    addRecentFile(m_doc->filePath());
    StudioSession::rememberFile(m_doc->filePath());
    statusBar()->showMessage(tr("Saved %1").arg(QDir::toNativeSeparators(path)), 5000);
    return true;
}

bool MainWindow::openDefault()
{
    forgetDatabase();
    store::HomeRead fromDb = store::HomeLoader::readDatabase({}, {});
    if (fromDb.home) {
        m_doc->reset(std::move(fromDb.home->document), fromDb.home->location);
        m_doc->setLearnedBehaviour(fromDb.home->learned);
        adoptDocument({});
        StudioSession::rememberDatabase(store::HomeLoader::defaultDatabase());
        statusBar()->showMessage(tr("Opened %1 from the database %2")
                                     .arg(m_doc->displayName(), store::HomeLoader::defaultDatabase()), 8000);
        return true;
    }
    const QString error = issuesText(fromDb.issues);
    const QString file = doc::defaultHomeFile();
    if (!file.isEmpty() && openFile(file))
        return true;
    // Nothing on disk: the generated default home (the paper's Fig. 1) still lets the user work.
    m_doc->reset(doc::documentFor(musb::generateDefaultHome()));
    adoptDocument({});
    if (!error.isEmpty())
        statusBar()->showMessage(error, 10000);
    return true;
}

void MainWindow::newHome()
{
    if (!maybeSave())
        return;
    musb::Home home;
    home.name = tr("New home").toStdString();
    home.classes = musb::defaultRoomClasses();
    forgetDatabase();
    m_doc->reset(doc::documentFor(std::move(home)));
    adoptDocument({});
}

void MainWindow::open()
{
    if (!maybeSave())
        return;
    QSettings settings;
    const QString path = QFileDialog::getOpenFileName(this, tr("Open home file"), settings.value(QStringLiteral("lastDir")).toString(),
                                                      tr("Home files (*.json *.geojson);;All files (*)"));
    if (path.isEmpty())
        return;
    settings.setValue(QStringLiteral("lastDir"), QFileInfo(path).absolutePath());
    openFile(path);
}

bool MainWindow::save()
{
    if (m_database) {
        QString error;
        switch (m_database->save(m_doc->document(), &error)) {
        case DatabaseHome::Saved::Yes:
            m_doc->markSaved();
            m_autosaver->discard();
            statusBar()->showMessage(tr("Saved to %1").arg(m_database->display()), 5000);
            return true;
        case DatabaseHome::Saved::Conflict:
            return offerReload(error);
        case DatabaseHome::Saved::Failed:
            report(tr("Cannot save to the database"), error);
            return false;
        }
    }
    if (m_doc->location().isDatabase()) {
        QString error;
        bool conflict = false;
        try {
            m_doc->setLocation(store::HomeLoader::saveToDatabase(m_doc->document(), m_doc->location()));
            m_doc->markSaved();
            m_autosaver->discard();
            statusBar()->showMessage(tr("Saved to the database"), 5000);
            return true;
        } catch (const store::ConflictError &e) {
            conflict = true;
            error = tr("%1 saved this home on %2 since you opened it.")
                        .arg(e.changedBy(), QLocale().toString(e.changedAt(), QLocale::ShortFormat));
        } catch (const store::StoreError &e) {
            error = e.message();
        }
        if (conflict)
            return offerReload(error);
        report(tr("Cannot save to the database"), error);
        return false;
    }
    if (m_doc->filePath().isEmpty())
        return saveAs();
    return saveToFile(m_doc->filePath());
}

// SPEC §8: a save over another workstation's newer change is refused, never merged; the user
// keeps their edits as a copy (a new home in the database, or a file) or takes the stored version.
bool MainWindow::offerReload(const QString &why)
{
    ConflictChoice choice = m_conflictChoice;
    if (m_interactive) {
        QMessageBox box(QMessageBox::Warning, tr("The home changed in the database"),
                        why + u' ' + tr("Your save was refused so that neither change is lost."), QMessageBox::NoButton, this);
        QAbstractButton *copy = m_database ? box.addButton(tr("Save my edits as a copy in the database"), QMessageBox::AcceptRole)
                                           : nullptr;
        QAbstractButton *file = box.addButton(tr("Save my edits to a file…"), QMessageBox::AcceptRole);
        QAbstractButton *reload = box.addButton(tr("Reload and discard my edits"), QMessageBox::DestructiveRole);
        box.addButton(QMessageBox::Cancel);
        box.setDefaultButton(static_cast<QPushButton *>(copy ? copy : file));
        box.exec();
        choice = box.clickedButton() == copy     ? ConflictChoice::CopyInDatabase
                 : box.clickedButton() == file   ? ConflictChoice::CopyToFile
                 : box.clickedButton() == reload ? ConflictChoice::Reload
                                                 : ConflictChoice::Cancel;
    } else {
        statusBar()->showMessage(why, 15000);
    }
    switch (choice) {
    case ConflictChoice::CopyInDatabase:
        if (m_database) {
            QString name, error;
            if (!m_database->saveCopy(m_doc->document(), &name, &error)) {
                report(tr("Cannot save a copy"), error);
                return false;
            }
            doc::HomeDocument renamed = m_doc->document();
            renamed.home.name = name.toStdString();
            m_doc->reset(std::move(renamed));
            adoptDocument({});
            statusBar()->showMessage(tr("Your edits were saved as %1; the other workstation's version is unchanged.").arg(name), 10000);
            return true;
        }
        return m_interactive && saveAs();
    case ConflictChoice::CopyToFile: return m_interactive && saveAs();
    case ConflictChoice::Reload: reloadFromDatabase(); return false;
    case ConflictChoice::Cancel: return false;
    }
    return false;
}

void MainWindow::forgetDatabase()
{
    m_database.reset();
}

void MainWindow::openFromDatabase()
{
    if (!maybeSave())
        return;
    DatabaseDialog dialog(this);
    const StudioSession::Source last = StudioSession::lastSource();
    if (last.kind == StudioSession::Source::Kind::Database)
        dialog.setLocation(last.location);
    if (dialog.exec() != QDialog::Accepted || dialog.location().isEmpty())
        return;
    openDatabase(dialog.location(), dialog.password());
}

bool MainWindow::openDatabase(const QString &location, const QString &password, const QString &homeName)
{
    QString error;
    std::unique_ptr<DatabaseHome> db = DatabaseHome::connect(location, password, &error);
    if (!db) {
        report(tr("Cannot open the database"), error);
        return false;
    }
    const QStringList homes = db->homes();
    QString name = homeName;
    if (name.isEmpty() && homes.size() == 1)
        name = homes.front();
    if (name.isEmpty() && homes.size() > 1 && m_interactive) {
        bool ok = false;
        name = QInputDialog::getItem(this, tr("Open from database"), tr("Home:"), homes, 0, false, &ok);
        if (!ok)
            return false;
    }
    if (name.isEmpty() || !homes.contains(name)) {
        report(tr("Cannot open the database"),
               homes.isEmpty() ? tr("%1 holds no home yet (musb db import puts one there).").arg(db->display())
                               : tr("%1 holds no home named %2.").arg(db->display(), name));
        return false;
    }
    std::optional<doc::HomeDocument> loaded = db->load(name, &error);
    if (!loaded) {
        report(tr("Cannot open the database"), error);
        return false;
    }
    m_database = std::move(db);
    m_doc->reset(std::move(*loaded));
    adoptDocument({});
    StudioSession::rememberDatabase(m_database->display()); // never the password
    statusBar()->showMessage(tr("Opened %1 from %2").arg(name, m_database->display()), 8000);
    return true;
}

bool MainWindow::reloadFromDatabase()
{
    if (m_database) {
        QString error;
        std::optional<doc::HomeDocument> stored = m_database->reload(&error);
        if (!stored) {
            report(tr("Cannot reload from the database"), error);
            return false;
        }
        m_doc->reset(std::move(*stored));
    } else {
        store::HomeRead stored = store::HomeLoader::read(m_doc->location());
        if (!stored.home) {
            report(tr("Cannot reload from the database"), issuesText(stored.issues));
            return false;
        }
        m_doc->reset(std::move(stored.home->document), stored.home->location);
        m_doc->setLearnedBehaviour(stored.home->learned);
    }
    adoptDocument({});
    m_autosaver->discard();
    statusBar()->showMessage(tr("Reloaded %1 from the database").arg(m_doc->displayName()), 8000);
    return true;
}

bool MainWindow::saveAs()
{
    QSettings settings;
    const QString suggested = m_doc->filePath().isEmpty()
                                  ? QDir(settings.value(QStringLiteral("lastDir")).toString()).filePath(m_doc->displayName() + QStringLiteral(".json"))
                                  : m_doc->filePath();
    const QString path = QFileDialog::getSaveFileName(this, tr("Save home file"), suggested, tr("Home files (*.json *.geojson)"));
    if (path.isEmpty())
        return false;
    settings.setValue(QStringLiteral("lastDir"), QFileInfo(path).absolutePath());
    return saveToFile(path);
}

void MainWindow::openUnderlay()
{
    const QString path = QFileDialog::getOpenFileName(this, tr("Open nav2 map"), QFileInfo(m_doc->filePath()).absolutePath(),
                                                      tr("nav2 maps (*.yaml *.yml)"));
    if (!path.isEmpty())
        setUnderlayFile(path);
}

bool MainWindow::setUnderlayFile(const QString &yamlPath)
{
    const QString path = QFileInfo(yamlPath).absoluteFilePath();
    QString why;
    std::optional<doc::MapUnderlay> map = doc::readMapUnderlay(QString(), path, &why);
    if (!map) {
        report(tr("Cannot open the map"), why);
        return false;
    }
    // A home file refers to its map relative to itself (SPEC §9); any other home (from the
    // database, or not saved yet) carries the map's bytes, and the database stores them.
    if (!m_doc->filePath().isEmpty())
        m_doc->undoStack()->push(new doc::SetMapUnderlay(m_doc, QFileInfo(m_doc->filePath()).absoluteDir().relativeFilePath(path)));
    else
        m_doc->undoStack()->push(new doc::SetMapUnderlay(m_doc, QFileInfo(path).fileName(), std::move(map)));
    return true;
}

void MainWindow::removeUnderlay()
{
    if (!m_doc->document().mapPath.isEmpty())
        m_doc->undoStack()->push(new doc::SetMapUnderlay(m_doc, QString()));
}

void MainWindow::reloadUnderlay()
{
    m_scene->setUnderlay(nullptr);
    m_map.reset();
    // A home's own copy of the map (from the database) wherever the studio runs; else the yaml
    // relative to the home file. A fault is also listed in the Problems panel.
    doc::NavMapResult loaded = doc::loadUnderlay(m_doc->document(), m_doc->filePath());
    if (loaded.map) {
        m_map = std::make_unique<doc::NavMap>(std::move(*loaded.map));
        m_scene->setUnderlay(m_map.get());
    } else if (!loaded.error.isEmpty()) {
        statusBar()->showMessage(loaded.error, 10000);
    }
    m_removeUnderlayAction->setEnabled(m_scene->hasUnderlay() && !m_underlayLock->isChecked());
}

bool MainWindow::offerRecovery()
{
    const std::vector<Autosaver::Recovery> left = Autosaver::leftOver();
    if (left.empty() || !m_interactive)
        return false;
    const Autosaver::Recovery &r = left.front();
    const QString what = r.sourcePath.isEmpty() ? tr("an untitled home") : QDir::toNativeSeparators(r.sourcePath);
    const auto answer = QMessageBox::question(this, tr("Recover unsaved changes?"),
                                              tr("M-USB Studio did not close properly. Changes to %1 were saved for "
                                                 "recovery at %2. Open them?")
                                                  .arg(what, QLocale().toString(r.written, QLocale::ShortFormat)),
                                              QMessageBox::Open | QMessageBox::Discard | QMessageBox::Ignore);
    if (answer == QMessageBox::Discard)
        Autosaver::remove(r);
    if (answer != QMessageBox::Open)
        return false;
    doc::LoadResult loaded = doc::loadHomeFile(r.recoveryFile);
    if (!loaded.document) {
        report(tr("Cannot recover"), tr("The recovery file %1 cannot be read.").arg(r.recoveryFile));
        return false;
    }
    m_doc->reset(std::move(*loaded.document), r.sourcePath);
    m_doc->markUnsaved();
    adoptDocument(r.sourcePath);
    Autosaver::remove(r);
    m_autosaver->writeNow();
    return true;
}

bool MainWindow::restoreSession()
{
    // Read the search before opening anything: opening prunes and re-emits the query.
    const std::optional<StudioSession::Search> search = StudioSession::lastSearch();
    const StudioSession::Source source = StudioSession::lastSource();
    bool reopened = false;
    bool openedDefault = false;
    if (source.kind == StudioSession::Source::Kind::File && QFileInfo::exists(source.location))
        reopened = openFile(source.location);
    else if (source.kind == StudioSession::Source::Kind::Database && source.location == store::HomeLoader::defaultDatabase())
        reopened = (openedDefault = openDefault()) && m_doc->location().isDatabase();
    else if (source.kind == StudioSession::Source::Kind::Database) {
        // A password is never remembered: the URL may work without (PGPASSWORD, trust), else ask.
        const bool interactive = std::exchange(m_interactive, false);
        reopened = openDatabase(source.location, QString());
        m_interactive = interactive;
        if (!reopened && m_interactive) {
            DatabaseDialog dialog(this);
            dialog.setLocation(source.location);
            if (dialog.exec() == QDialog::Accepted)
                reopened = openDatabase(dialog.location(), dialog.password());
        }
    }
    if (!reopened && !openedDefault)
        openDefault();
    if (search) {
        m_search->setDeadlineMode(search->afterMinutes ? SearchPanel::DeadlineMode::AfterMinutes
                                                       : SearchPanel::DeadlineMode::AtTime);
        m_preview->setQuery(search->query);
    }
    return reopened;
}

void MainWindow::fitToFloor()
{
    m_view->fitRect(m_scene->floorBounds());
}

void MainWindow::showFeature(const QString &id)
{
    const int region = m_doc->regionIndex(id);
    const int door = m_doc->doorwayIndex(id);
    if (region >= 0) {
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

bool MainWindow::maybeSave()
{
    if (!m_doc->isModified() || !m_interactive)
        return true;
    const auto answer = QMessageBox::warning(this, tr("Unsaved changes"),
                                             tr("%1 has unsaved changes. Save them?").arg(m_doc->displayName()),
                                             QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
    if (answer == QMessageBox::Save)
        return save();
    return answer == QMessageBox::Discard;
}

void MainWindow::closeEvent(QCloseEvent *event)
{
    if (!maybeSave()) {
        event->ignore();
        return;
    }
    writeSettings();
    m_autosaver->discard();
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
            if (maybeSave())
                openFile(path);
        })->setToolTip(path);
    m_recentMenu->setEnabled(!recent.isEmpty());
}

void MainWindow::readSettings()
{
    QSettings settings;
    restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray());
    restoreState(settings.value(QStringLiteral("window/state")).toByteArray());
    m_snapper->setGridSize(settings.value(QStringLiteral("snap/grid"), 0.5).toDouble());
    m_settings.doorWidth = settings.value(QStringLiteral("doorWidth"), 0.9).toDouble();
    m_doorWidth->setValue(m_settings.doorWidth);
    updateRecentMenu();
}

void MainWindow::writeSettings()
{
    QSettings settings;
    settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
    settings.setValue(QStringLiteral("window/state"), saveState());
    settings.setValue(QStringLiteral("snap/grid"), m_snapper->gridSize());
    settings.setValue(QStringLiteral("doorWidth"), m_settings.doorWidth);
    // The last view, per home, so that reopening shows the same part of the floor.
    const QString key = QStringLiteral("view/") + QString::fromUtf8(m_doc->displayName().toUtf8().toBase64());
    const QPointF c = m_view->viewCentre();
    settings.setValue(key, QList<QVariant>{c.x(), c.y(), m_view->pixelsPerMetre()});
}

} // namespace musb::ui
