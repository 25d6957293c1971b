#pragma once
// The properties panel: the selected room's or doorway's fields, editable, each edit one command.

#include "editing/changeevent.h"
#include "model/home.h"

#include <QWidget>

#include <optional>
#include <vector>

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QStackedWidget;
class QTableWidget;

namespace musb::doc {
class EditorDocument;
}

namespace musb::ui {

class FloorScene;

/// Shows the one selected feature: a room's id, name, class, area, resident, where the robot may
/// not go, and its vertices as numbers; or a doorway's id, rooms, ends and whether it is closed.
class PropertiesPanel final : public QWidget
{
    Q_OBJECT
public:
    PropertiesPanel(doc::EditorDocument *document, FloorScene *scene, QWidget *parent = nullptr);

    QTableWidget *vertexTable() const { return m_vertices; }
    /// Inserts a vertex after the current row (the middle of its edge), removes the current row's
    /// vertex: by the vertex tool's rules (shared walls, at least three corners).
    QPushButton *insertVertexButton() const { return m_insertVertex; }
    QPushButton *removeVertexButton() const { return m_removeVertex; }
    QLineEdit *nameEdit() const { return m_name; }
    QCheckBox *robotAllowedBox() const { return m_allowed; }
    QLineEdit *quietEdit() const { return m_quiet; }

    /// "22:00–24:00, 00:00–07:00" ⇄ windows; nullopt for text that does not parse.
    static QString formatWindows(const std::vector<musb::TimeWindow> &windows);
    static std::optional<std::vector<musb::TimeWindow>> parseWindows(const QString &text);

signals:
    void message(const QString &text);

private:
    QWidget *buildRegionPage();
    QWidget *buildDoorwayPage();
    void refresh();
    void showRegion(int index);
    void showDoorway(int index);
    /// The shown region or doorway, to be edited and committed; nullopt while the panel fills its
    /// fields or shows none of that kind.
    std::optional<musb::Region> editedRegion() const;
    std::optional<musb::Doorway> editedDoorway() const;
    void commitRegion(const musb::Region &after, const QString &text);
    void commitDoorway(const musb::Doorway &after, const QString &text);
    void commitId();
    void commitVertex(int row);
    void insertVertexRow();
    void removeVertexRow();
    void commitResident();
    void commitDoorwayEnds();

    doc::EditorDocument *m_doc;
    FloorScene *m_scene;
    QStackedWidget *m_stack;
    QLabel *m_nothing;
    bool m_updating = false;
    int m_region = -1;
    int m_doorway = -1;

    QLineEdit *m_id = nullptr;
    QLineEdit *m_name = nullptr;
    QComboBox *m_class = nullptr;
    QLabel *m_area = nullptr;
    QComboBox *m_resident = nullptr;
    QCheckBox *m_allowed = nullptr;
    QLineEdit *m_quiet = nullptr;
    QTableWidget *m_vertices = nullptr;
    QPushButton *m_insertVertex = nullptr;
    QPushButton *m_removeVertex = nullptr;

    QLineEdit *m_doorId = nullptr;
    QLabel *m_between = nullptr;
    QLabel *m_doorLength = nullptr;
    QCheckBox *m_closed = nullptr;
    QTableWidget *m_ends = nullptr;
};

} // namespace musb::ui
