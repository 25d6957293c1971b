#pragma once
// Puts the robot panel into the studio: a dock reachable from the View menu, the robot's pose
// drawn on the floor, the preview's query dispatched.

class QDockWidget;
class QMainWindow;

namespace musb::ui {

class FloorScene;
class HomeSession;
class PreviewController;

/// Creates the "Robot" dock (a RobotPanel) and the RobotPoseItem on scene; the panel dispatches
/// preview's current query and keeps detections and plans in the open home's own database.
QDockWidget *installRobotDock(QMainWindow &window, FloorScene &scene, PreviewController &preview, HomeSession &session);

} // namespace musb::ui
