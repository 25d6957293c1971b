#pragma once
// The residents panel: add, remove, rename, speed, private room, absences.

#include "model/home.h"

#include <QWidget>

#include <functional>
#include <optional>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLineEdit;
class QListWidget;
class QTableWidget;
class QToolButton;

namespace musb::doc {
class EditorDocument;
}

namespace musb::ui {

class FloorScene;

/// Lists the residents; edits the current one's id, name, speed, private room (from a list or
/// by clicking the room on the floor) and absences, each edit one ChangeResident command.
class ResidentsPanel final : public QWidget
{
    Q_OBJECT
public:
    QCheckBox *stairsBox() const { return m_stairs; }
    enum AbsenceColumn { From, To, Reason };

    ResidentsPanel(doc::EditorDocument *document, FloorScene *scene, QWidget *parent = nullptr);

    int currentResident() const { return m_current; }
    void setCurrentResident(int index);
    void addResident();
    void removeCurrent();
    QListWidget *list() const { return m_list; }

signals:
    void currentResidentChanged(int index);
    void message(const QString &text);

private:
    void refreshList();
    void refreshForm();
    void commit(const QString &text, const std::function<void(musb::Resident &)> &change, int mergeKey = -1);
    void commitAbsences(int row, int column);
    /// The first private room no resident has (empty: none).
    QString freePrivateRoom() const;
    /// A new 4 m × 4 m private room beside the floor, with an id and a name no feature has;
    /// nullopt if the home has no private class.
    std::optional<musb::Region> newPrivateRoom() const;
    /// Gives the current resident a new private room: one undo step.
    void giveNewRoom();

    doc::EditorDocument *m_doc;
    FloorScene *m_scene;
    int m_current = -1;
    bool m_updating = false;
    QListWidget *m_list;
    QLineEdit *m_id;
    QLineEdit *m_name;
    QDoubleSpinBox *m_speed;
    QCheckBox *m_stairs; ///< "can use stairs": shown for a home with several levels (SPEC §14)
    QComboBox *m_room;
    QToolButton *m_pick;
    QTableWidget *m_absences;
};

} // namespace musb::ui
