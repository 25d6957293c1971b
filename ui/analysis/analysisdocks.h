#pragma once
// One call that gives the main window the preview's analysis: the Plots and Simulation docks and
// the Simulation menu's "Experiment…".

class QMainWindow;

namespace musb::ui {

class FloorScene;
class PreviewController;

/// Creates the Plots and Simulation docks (tabified at the bottom, hidden until chosen from the
/// View menu), follows preview's snapshots and time, and adds Simulation ▸ Experiment….
void installAnalysisDocks(QMainWindow &window, FloorScene &scene, PreviewController &preview);

} // namespace musb::ui
