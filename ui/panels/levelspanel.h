#pragma once
// The Levels panel: the building's levels and its lifts and stairs (SPEC §14).

#include <QWidget>

#include <optional>
#include <utility>
#include <vector>

class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QPushButton;

namespace musb::doc {
class EditorDocument;
}

namespace musb::ui {

class FloorScene;

/// Adds, renames, reorders and removes levels, sets a level's elevation and map underlay, and
/// edits the connectors (name, wait, ride and door times, robot allowed, out of service). Every
/// edit is one undo step (doc::LevelVerbs); the list's current level is the canvas's.
class LevelsPanel final : public QWidget
{
    Q_OBJECT
public:
    LevelsPanel(doc::EditorDocument *document, FloorScene *scene, QWidget *parent = nullptr);

    QListWidget *levelList() const { return m_levels; }
    QListWidget *connectorList() const { return m_connectors; }
    QLineEdit *levelName() const { return m_name; }
    QDoubleSpinBox *elevation() const { return m_elevation; }
    QPushButton *addLevelButton() const { return m_add; }
    QLineEdit *connectorName() const { return m_cName; }
    QDoubleSpinBox *meanWait() const { return m_wait; }
    QCheckBox *robotAllowed() const { return m_robot; }
    QLineEdit *outOfService() const { return m_outOfService; }
    /// The level shown in the list's row (top floor first).
    int levelOfRow(int row) const;
    /// Sets the current level's map underlay to this nav2 map.yaml (what "Choose…" does).
    bool setLevelMapFile(const QString &yamlPath);
    void setCurrentConnector(int index);
    int currentConnector() const { return m_connector; }
    /// "10:00–10:30, 14:00–14:15" as windows; nullopt if a part is no window.
    static std::optional<std::vector<std::pair<long long, long long>>> parseWindows(const QString &text);

signals:
    void placeLiftRequested();
    void placeStairsRequested();
    void message(const QString &text);

private:
    void refresh();
    void refreshLevelForm();
    void refreshConnectorForm();
    void commitConnector(int mergeKey);

    doc::EditorDocument *m_doc;
    FloorScene *m_scene;
    QListWidget *m_levels;
    QPushButton *m_add, *m_remove, *m_up, *m_down;
    QLineEdit *m_name;
    QDoubleSpinBox *m_elevation;
    QLabel *m_map;
    QPushButton *m_chooseMap, *m_clearMap;
    QListWidget *m_connectors;
    QWidget *m_connectorForm;
    QLineEdit *m_cName;
    QDoubleSpinBox *m_wait, *m_door, *m_ride, *m_stairs;
    QCheckBox *m_robot;
    QLineEdit *m_outOfService;
    QPushButton *m_removeConnector;
    int m_connector = -1;
    bool m_refreshing = false;
};

} // namespace musb::ui
