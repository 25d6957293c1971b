#include "analysisdocks.h"

#include "experimentdialog.h"
#include "plotspanel.h"
#include "preview/previewcontroller.h"
#include "simulationpanel.h"

#include <QDockWidget>
#include <QMainWindow>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QTimer>

#include <memory>

namespace musb::ui {

namespace {

/// The menu bar's menu titled title (ignoring the & of its shortcut), created if missing.
QMenu *menuNamed(QMainWindow &window, const QString &title)
{
    for (QAction *action : window.menuBar()->actions())
        if (action->menu() && action->text().remove(QLatin1Char('&')) == QString(title).remove(QLatin1Char('&')))
            return action->menu();
    return window.menuBar()->addMenu(title);
}

QDockWidget *addDock(QMainWindow &window, const QString &title, const QString &name, QWidget *content)
{
    auto *dock = new QDockWidget(title, &window);
    dock->setObjectName(name); // saveState() keys on it
    dock->setWidget(content);
    window.addDockWidget(Qt::BottomDockWidgetArea, dock);
    dock->hide();
    return dock;
}

void openExperiment(QMainWindow &window, PreviewController &preview)
{
    const SnapshotPtr snapshot = preview.current();
    if (!snapshot || !snapshot->pre) {
        QMessageBox::information(&window, QObject::tr("Experiment"),
                                 QObject::tr("The home has not been prepared for planning yet; try again in a moment."));
        return;
    }
    auto *dialog = new ExperimentDialog(snapshot->pre, &window);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->show();
}

} // namespace

void installAnalysisDocks(QMainWindow &window, FloorScene &scene, PreviewController &preview)
{
    auto *plots = new PlotsPanel;
    auto *simulation = new SimulationPanel(&scene);
    QDockWidget *plotsDock = addDock(window, QObject::tr("Plots"), QStringLiteral("plotsDock"), plots);
    QDockWidget *simulationDock = addDock(window, QObject::tr("Simulation"), QStringLiteral("simulationDock"), simulation);
    window.tabifyDockWidget(plotsDock, simulationDock);
    // Tabbed beside the schedule at the bottom, the plots would open a few dozen pixels high: the
    // area grows while they show, and gives the room back to the canvas and the side docks after.
    auto lowered = std::make_shared<int>(0); // the area's height before the plots grew it
    QObject::connect(plotsDock, &QDockWidget::visibilityChanged, plotsDock, [&window, plotsDock, lowered](bool visible) {
        if (plotsDock->isFloating())
            return;
        if (visible && plotsDock->height() < PlotsPanel::kReadableHeight) {
            *lowered = plotsDock->height();
            window.resizeDocks({plotsDock}, {PlotsPanel::kReadableHeight}, Qt::Vertical);
        } else if (!visible && *lowered > 0) {
            QTimer::singleShot(0, plotsDock, [&window, plotsDock, lowered] {
                for (QDockWidget *other : window.tabifiedDockWidgets(plotsDock))
                    if (other->isVisible() && !other->visibleRegion().isEmpty()) {
                        window.resizeDocks({other}, {*lowered}, Qt::Vertical);
                        break;
                    }
                *lowered = 0;
            });
        }
    });

    QObject::connect(&preview, &PreviewController::snapshotChanged, plots, &PlotsPanel::setSnapshot);
    QObject::connect(&preview, &PreviewController::snapshotChanged, simulation, &SimulationPanel::setSnapshot);
    QObject::connect(&preview, &PreviewController::timeChanged, plots, &PlotsPanel::setTime);
    QObject::connect(&preview, &PreviewController::timeChanged, simulation, &SimulationPanel::setTime);
    QObject::connect(plots, &PlotsPanel::timeRequested, &preview, &PreviewController::setTime);
    plots->setSnapshot(preview.current());
    simulation->setSnapshot(preview.current());
    plots->setTime(preview.time());

    QMenu *view = menuNamed(window, QObject::tr("&View"));
    view->addSeparator();
    view->addAction(plotsDock->toggleViewAction());
    view->addAction(simulationDock->toggleViewAction());

    QMenu *menu = menuNamed(window, QObject::tr("&Simulation"));
    QAction *run = menu->addAction(QObject::tr("&Run the Query in the Simulator"));
    QObject::connect(run, &QAction::triggered, simulation, [simulationDock, simulation] {
        simulationDock->show();
        simulationDock->raise();
        simulation->runSimulation();
    });
    QAction *experiment = menu->addAction(QObject::tr("&Experiment…"));
    experiment->setObjectName(QStringLiteral("experimentAction"));
    QObject::connect(experiment, &QAction::triggered, &window, [&window, &preview] { openExperiment(window, preview); });
}

} // namespace musb::ui
