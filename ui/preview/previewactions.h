#pragma once
// The preview's "Preview" menu and toolbar: overlays on/off, the planner, the heatmap mode and
// resident, play/pause, export and print.

#include <QObject>

namespace musb {
enum class PlannerId;
}

class QAction;
class QActionGroup;
class QComboBox;
class QMenu;
class QToolBar;
class QWidget;

namespace musb::ui {

class PreviewController;
class PreviewOverlay;
class TimeBar;

/// Builds the actions once; MainWindow adds the menu and the toolbar and handles the file dialogs.
class PreviewActions final : public QObject
{
    Q_OBJECT
public:
    PreviewActions(PreviewController *controller, PreviewOverlay *overlay, TimeBar *timeBar, QWidget *window);

    QMenu *menu() const { return m_menu; }
    QToolBar *toolBar() const { return m_toolBar; }

signals:
    void exportRequested();
    void printRequested();

private:
    void refillResidents();
    void syncMode(int mode);
    void syncPlanner(PlannerId kind);

    PreviewController *m_controller;
    PreviewOverlay *m_overlay;
    QMenu *m_menu;
    QToolBar *m_toolBar;
    QAction *m_show;
    QActionGroup *m_modes;
    QComboBox *m_modeCombo;
    QComboBox *m_residentCombo;
    QActionGroup *m_planners;
    QComboBox *m_plannerCombo; ///< musb-belief (the default) or musb, as the menu's Planner entries
};

} // namespace musb::ui
