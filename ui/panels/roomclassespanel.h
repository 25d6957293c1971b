#pragma once
// The room classes panel: add, rename, remove, colour, spare-time weight, normalised weights.

#include <QTimer>
#include <QWidget>

class QDoubleSpinBox;
class QTableWidget;

namespace musb::doc {
class EditorDocument;
}

namespace musb::ui {

/// Edits Home::classes and own_room_weight through SetRoomClasses; shows the weights normalised
/// over the classes present (Eq. 8), the resident's own room counted as its own class.
class RoomClassesPanel final : public QWidget
{
    Q_OBJECT
public:
    enum Column { Id, Name, Colour, Weight, Private, Normalised, Rooms, ColumnCount };

    RoomClassesPanel(doc::EditorDocument *document, QWidget *parent = nullptr);

    QTableWidget *table() const { return m_table; }
    void addClass();
    /// Refused (with the reason, via message()) while a room uses the class.
    bool removeClass(int row);

signals:
    void message(const QString &text);

private:
    void refresh();
    void commitCell(int row, int column);
    void pickColour(int row);

    doc::EditorDocument *m_doc;
    QTableWidget *m_table;
    QDoubleSpinBox *m_ownRoom;
    bool m_updating = false;
    QTimer m_refresh;
};

} // namespace musb::ui
