#pragma once
// The floor editor's toolbars beside the tools: snapping (on/off, grid, vertices, edges, grid
// size), new features (the class of new rooms, the doorway width) and the map underlay (open,
// opacity, lock). They edit the snapper and the tools' settings; the window only places them.

#include <QObject>

class QAction;
class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QMainWindow;
class QSlider;

namespace musb::doc {
class EditorDocument;
struct NavMap;
}

namespace musb::ui {

class FloorScene;
class Snapper;
struct ToolSettings;

class FloorToolBars final : public QObject
{
    Q_OBJECT
public:
    /// Adds the three toolbars to window. openUnderlay and removeUnderlay are the File menu's
    /// entries: the lock disables them with the toolbar's own.
    FloorToolBars(QMainWindow *window, doc::EditorDocument *document, FloorScene *scene, Snapper *snapper,
                  ToolSettings *settings, QAction *openUnderlay, QAction *removeUnderlay);

    QAction *snapAction() const { return m_snapAction; }
    /// The room classes of the home, keeping the chosen one where it still exists.
    void refreshClassCombo();
    /// The spin box follows the snapper's grid (set from the settings or the view).
    void syncGridSize();
    /// The doorway width from the settings.
    void syncDoorWidth();
    /// A map underlay was read (or none): what may be removed.
    void setUnderlay(const doc::NavMap *map);

signals:
    /// The toolbar's "Open map underlay…".
    void underlayOpenRequested();

private:
    doc::EditorDocument *m_doc;
    FloorScene *m_scene;
    Snapper *m_snapper;
    ToolSettings *m_settings;
    QAction *m_openUnderlay;
    QAction *m_removeUnderlay;
    QAction *m_snapAction = nullptr;
    QDoubleSpinBox *m_gridSize = nullptr;
    QComboBox *m_classCombo = nullptr;
    QDoubleSpinBox *m_doorWidth = nullptr;
    QSlider *m_underlayOpacity = nullptr;
    QCheckBox *m_underlayLock = nullptr;
};

} // namespace musb::ui
