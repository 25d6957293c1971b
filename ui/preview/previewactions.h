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

/// Builds the actions once; MainWindow adds the menu and the toolbar.
class PreviewActions final : public QObject
{
    Q_OBJECT
public:
    PreviewActions(PreviewController *controller, PreviewOverlay *overlay, TimeBar *timeBar, QWidget *window);

    QMenu *menu() const { return m_menu; }
    QToolBar *toolBar() const { return m_toolBar; }

public slots:
    /// The preview as PNG, SVG or PDF (by the chosen file's suffix), drawn by PlanRenderer.
    void exportPreview();
    void printPreview();

signals:
    /// What could not be done, and why (the window shows it).
    void failed(const QString &title, const QString &message);
    /// A line for the status bar.
    void message(const QString &text, int milliseconds);

private:
    void refillResidents();
    void syncMode(int mode);
    void syncPlanner(PlannerId kind);

    PreviewController *m_controller;
    PreviewOverlay *m_overlay;
    QWidget *m_window;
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
