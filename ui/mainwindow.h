#pragma once
// The studio's main window: the floor canvas, the tools, the panels, the File menu.

#include "editorcontext.h"
#include "studiosession.h"

#include <QMainWindow>
#include <QPointer>

#include <memory>
#include <optional>

class QActionGroup;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QMenu;
class QSlider;
class QCheckBox;
class QTimer;
class QToolBar;

namespace musb::doc {
class EditorDocument;
}

namespace musb::ui {

class AbstractTool;
class FloorScene;
class FloorView;
class ProblemsPanel;
class PreviewController;
class PreviewOverlay;
class PropertiesPanel;
class ResidentsPanel;
class RoomClassesPanel;
class ScheduleEditor;
class DaySightings;
class SearchPanel;
class TimeBar;
class Snapper;
class ToolOverlay;
class FloorToolBars;
class GettingStarted;
class LevelBar;
class LevelsPanel;
class HomeSession;

/// Tiled's MainWindow in small: owns the document, the scene and view, the tools and the docks.
class MainWindow final : public QMainWindow
{
    Q_OBJECT
public:
    explicit MainWindow(QWidget *parent = nullptr);
    ~MainWindow() override;

    doc::EditorDocument *document() const { return m_doc; }
    FloorScene *scene() const { return m_scene; }
    FloorView *view() const { return m_view; }
    Snapper *snapper() const { return m_snapper; }
    ToolSettings &toolSettings() { return m_settings; }
    const QList<AbstractTool *> &tools() const { return m_tools; }
    /// The tool of that class, e.g. tool<VertexTool>().
    template <class T> T *tool() const
    {
        for (AbstractTool *t : m_tools)
            if (auto *match = qobject_cast<T *>(t))
                return match;
        return nullptr;
    }
    void setCurrentTool(AbstractTool *tool);
    ProblemsPanel *problemsPanel() const { return m_problems; }
    PropertiesPanel *propertiesPanel() const { return m_properties; }
    ResidentsPanel *residentsPanel() const { return m_residents; }
    ScheduleEditor *scheduleEditor() const { return m_schedule; }
    RoomClassesPanel *roomClassesPanel() const { return m_classes; }
    /// The search preview: the query, the background plan and the scrubbed time.
    PreviewController *preview() const { return m_preview; }
    SearchPanel *searchPanel() const { return m_search; }
    /// The preview date's detections and staff sightings (SPEC §15).
    DaySightings *daySightings() const { return m_sightings; }
    /// The floor canvas's context menu at a map position (null where there is no room): "Seen…".
    QMenu *floorMenu(QPointF mapPosition);
    PreviewOverlay *previewOverlay() const { return m_previewOverlay; }
    TimeBar *timeBar() const { return m_timeBar; }
    GettingStarted *gettingStarted() const { return m_gettingStarted; }
    QToolBar *previewToolBar() const { return m_previewToolBar; }
    /// The level switcher above the canvas (hidden for a one-level home) and the Levels panel.
    LevelBar *levelBar() const { return m_levelBar; }
    LevelsPanel *levelsPanel() const { return m_levelsPanel; }
    QAction *onionSkinAction() const { return m_onionAction; }

    /// The open home and where it came from: opening, saving, recovery, its database.
    HomeSession *session() const { return m_session; }
    /// false: no dialogs (tests, benchmarks); errors go to the status bar and the log.
    void setInteractive(bool interactive);

    void fitToFloor();
    /// A start without a file: reopens what was open last (a file, or a database) with the
    /// last search, else the default home. True if the last source could be reopened.
    bool restoreSession();
    /// Offers the unsaved changes of a session that crashed; when they are opened, the last
    /// search comes back with them, as after a clean restart.
    bool offerRecovery();
    /// Selects the feature (region, doorway or resident) with this id and frames it.
    void showFeature(const QString &id);

protected:
    void closeEvent(QCloseEvent *event) override;
    /// The docks' tab bars, as the layout makes them: whole titles, scrolled when they do not fit.
    void childEvent(QChildEvent *event) override;
    void resizeEvent(QResizeEvent *event) override;
    void showEvent(QShowEvent *event) override;

private:
    void createTools();
    void createActions();
    void createToolBars();
    void createDocks();
    void createStatusBar();
    void createPreview();
    void arrangeFirstScreen();
    void sizeFirstScreenDocks();
    void connectSimulation();
    void fitToolBars();
    void readSettings();
    void writeSettings();
    void updateTitle();
    void updateStatus();
    void addRecentFile(const QString &path);
    void updateRecentMenu();
    void report(const QString &title, const QString &message);
    void adoptDocument(const QString &path);
    void showSearch(const std::optional<StudioSession::Search> &search);
    void connectLevels();
    void showFloorMenu(QPointF mapPosition, QPoint globalPosition);

    doc::EditorDocument *m_doc;
    FloorScene *m_scene;
    FloorView *m_view;
    Snapper *m_snapper;
    ToolOverlay *m_overlay;
    ToolSettings m_settings;
    QList<AbstractTool *> m_tools;
    QActionGroup *m_toolGroup = nullptr;
    HomeSession *m_session = nullptr;
    FloorToolBars *m_floorBars = nullptr;

    ProblemsPanel *m_problems = nullptr;
    PropertiesPanel *m_properties = nullptr;
    ResidentsPanel *m_residents = nullptr;
    ScheduleEditor *m_schedule = nullptr;
    RoomClassesPanel *m_classes = nullptr;
    PreviewController *m_preview = nullptr;
    PreviewOverlay *m_previewOverlay = nullptr;
    SearchPanel *m_search = nullptr;
    DaySightings *m_sightings = nullptr;
    TimeBar *m_timeBar = nullptr;
    GettingStarted *m_gettingStarted = nullptr;
    QToolBar *m_previewToolBar = nullptr;
    bool m_shownBefore = false;
    bool m_stateRestored = false; ///< the docks as the user left them
    LevelBar *m_levelBar = nullptr;
    LevelsPanel *m_levelsPanel = nullptr;
    QAction *m_onionAction = nullptr;

    QMenu *m_recentMenu = nullptr;
    QMenu *m_viewMenu = nullptr;
    QLabel *m_cursorLabel = nullptr;
    QLabel *m_zoomLabel = nullptr;
    QLabel *m_snapLabel = nullptr;
    QAction *m_openUnderlayAction = nullptr;
    QAction *m_removeUnderlayAction = nullptr;
};

} // namespace musb::ui
