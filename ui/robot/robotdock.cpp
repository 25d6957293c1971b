#include "robotdock.h"

#include "canvas/floorscene.h"
#include "homesession.h"
#include "robotpanel.h"
#include "robotplanitem.h"
#include "robotposeitem.h"

#include <QCoreApplication>
#include <QDockWidget>
#include <QMainWindow>
#include <QMenu>
#include <QMenuBar>
#include <QScrollArea>

namespace musb::ui {

namespace {

QMenu *viewMenu(QMainWindow &window)
{
    for (QAction *a : window.menuBar()->actions())
        if (a->menu() && a->text().remove(u'&') == QCoreApplication::translate("musb::ui::MainWindow", "View").remove(u'&'))
            return a->menu();
    for (QAction *a : window.menuBar()->actions())
        if (a->menu() && a->text().remove(u'&') == QLatin1String("View")) // notr: the untranslated studio
            return a->menu();
    return nullptr;
}

} // namespace

QDockWidget *installRobotDock(QMainWindow &window, FloorScene &scene, PreviewController &preview, HomeSession &session)
{
    auto *panel = new RobotPanel;
    panel->setPreview(&preview);
    // Detections and plans go to the open home's own database (none for a home file).
    auto follow = [panel, &session] { panel->setDatabase(session.store(), session.storeHome()); };
    follow();
    QObject::connect(&session, &HomeSession::storeChanged, panel, follow);

    auto *scroll = new QScrollArea;
    scroll->setWidget(panel);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    auto *dock = new QDockWidget(QCoreApplication::translate("musb::ui::RobotDock", "Robot"), &window);
    dock->setObjectName(QStringLiteral("RobotDock"));
    dock->setWidget(scroll);
    window.addDockWidget(Qt::RightDockWidgetArea, dock);
    if (QMenu *view = viewMenu(window))
        view->addAction(dock->toggleViewAction());

    // The item belongs to the scene (it outlives a rebuild of the rooms); the panel feeds it.
    auto *pose = new RobotPoseItem;
    scene.addItem(pose);
    QObject::connect(panel, &RobotPanel::robotPoseChanged, pose, &RobotPoseItem::setPose);
    QObject::connect(panel, &RobotPanel::linkLive, pose, &RobotPoseItem::setLive);
    // Drawn on the level the robot is on, in that level's frame.
    auto showPose = [&scene, panel, pose] { pose->setOnShownLevel(panel->robotLevel() == scene.currentLevel()); };
    QObject::connect(panel, &RobotPanel::robotLevelChanged, pose, showPose);
    QObject::connect(&scene, &FloorScene::currentLevelChanged, pose, showPose);
    auto *path = new RobotPlanItem;
    scene.addItem(path);
    QObject::connect(panel, &RobotPanel::robotPathChanged, pose, [path](const QPolygonF &p) { path->setPlanPath(p); });
    return dock;
}

} // namespace musb::ui
