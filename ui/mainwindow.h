#pragma once
// The studio's main window: the floor canvas, the tools, the panels, the File menu.

#include "editorcontext.h"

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

namespace musb::doc {
class EditorDocument;
struct NavMap;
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
class SearchPanel;
class TimeBar;
class Snapper;
class ToolOverlay;
class Autosaver;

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
    /// The search preview (issue 6): the query, the background plan and the scrubbed time.
    PreviewController *preview() const { return m_preview; }
    SearchPanel *searchPanel() const { return m_search; }
    PreviewOverlay *previewOverlay() const { return m_previewOverlay; }
    TimeBar *timeBar() const { return m_timeBar; }

    /// false: no dialogs (tests, benchmarks); errors go to the status bar and the log.
    void setInteractive(bool interactive) { m_interactive = interactive; }

    bool openFile(const QString &path);
    bool saveToFile(const QString &path);
    /// Opens the default database's first home (SPEC §8), or the default home file without one.
    bool openDefault();
    /// The home opened from the database, as stored now; the unsaved edits are dropped.
    bool reloadFromDatabase();
    void fitToFloor();
    /// After a crash: offers the autosaved recovery files; true if one was opened.
    bool offerRecovery();
    /// Selects the feature (region, doorway or resident) with this id and frames it.
    void showFeature(const QString &id);

public slots:
    void newHome();
    bool save();
    bool saveAs();
    void open();
    void openUnderlay();
    void removeUnderlay();
    /// The preview as PNG, SVG or PDF (by the chosen file's suffix), drawn by PlanRenderer.
    void exportPreview();
    void printPreview();

protected:
    void closeEvent(QCloseEvent *event) override;

private:
    void createTools();
    void createActions();
    void createToolBars();
    void createDocks();
    void createStatusBar();
    void createPreview();
    void readSettings();
    void writeSettings();
    void updateTitle();
    void updateStatus();
    void reloadUnderlay();
    void addRecentFile(const QString &path);
    void updateRecentMenu();
    void refreshClassCombo();
    bool maybeSave();
    bool offerReload(const QString &why);
    void report(const QString &title, const QString &message);
    void adoptDocument(const QString &path);

    doc::EditorDocument *m_doc;
    FloorScene *m_scene;
    FloorView *m_view;
    Snapper *m_snapper;
    ToolOverlay *m_overlay;
    ToolSettings m_settings;
    QList<AbstractTool *> m_tools;
    QActionGroup *m_toolGroup = nullptr;
    std::unique_ptr<doc::NavMap> m_map;
    Autosaver *m_autosaver = nullptr;
    bool m_interactive = true;

    ProblemsPanel *m_problems = nullptr;
    PropertiesPanel *m_properties = nullptr;
    ResidentsPanel *m_residents = nullptr;
    ScheduleEditor *m_schedule = nullptr;
    RoomClassesPanel *m_classes = nullptr;
    PreviewController *m_preview = nullptr;
    PreviewOverlay *m_previewOverlay = nullptr;
    SearchPanel *m_search = nullptr;
    TimeBar *m_timeBar = nullptr;

    QMenu *m_recentMenu = nullptr;
    QMenu *m_viewMenu = nullptr;
    QComboBox *m_classCombo = nullptr;
    QDoubleSpinBox *m_doorWidth = nullptr;
    QDoubleSpinBox *m_gridSize = nullptr;
    QSlider *m_underlayOpacity = nullptr;
    QCheckBox *m_underlayLock = nullptr;
    QLabel *m_cursorLabel = nullptr;
    QLabel *m_zoomLabel = nullptr;
    QLabel *m_snapLabel = nullptr;
    QAction *m_snapAction = nullptr;
    QAction *m_openUnderlayAction = nullptr;
    QAction *m_removeUnderlayAction = nullptr;
};

} // namespace musb::ui
