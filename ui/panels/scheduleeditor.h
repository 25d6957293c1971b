#pragma once
// The schedule editor: one resident's day as a timeline and all their items as a table.

#include "model/date.h"
#include "model/home.h"

#include <QStringList>
#include <QWidget>

class QDateEdit;
class QLabel;
class QScrollArea;
class QTableWidget;

namespace musb::doc {
class EditorDocument;
}

namespace musb::ui {

class TimelineWidget;

/// The timeline for a chosen date and the same data as an editable table; add, edit, remove,
/// copy items to other residents; every change checked for overlaps and refused with the reason.
class ScheduleEditor final : public QWidget
{
    Q_OBJECT
public:
    enum Column { Start, End, Title, Room, Available, Recurs, ColumnCount };

    explicit ScheduleEditor(doc::EditorDocument *document, QWidget *parent = nullptr);

    TimelineWidget *timeline() const { return m_timeline; }
    QTableWidget *table() const { return m_table; }
    int resident() const { return m_resident; }
    void setDate(const musb::Date &date);

    /// Adds copies of the resident's items to each target; returns why any copy was refused.
    QStringList copyItems(const std::vector<int> &items, const std::vector<int> &targets);
    /// Adds the item if it fits; otherwise emits message() with the reason and returns false.
    bool addItem(const musb::ScheduleItem &item);

public slots:
    void setResident(int index);

signals:
    void message(const QString &text);

protected:
    void showEvent(QShowEvent *event) override;

private:
    void refresh();
    void commitCell(int row, int column);
    void editItem(int index);
    void newItemAt(musb::Seconds start);
    void removeSelected();
    void copySelected();
    std::vector<int> selectedItems() const;

    doc::EditorDocument *m_doc;
    int m_resident = -1;
    QLabel *m_who;
    QDateEdit *m_date;
    TimelineWidget *m_timeline;
    QScrollArea *m_timelineScroll = nullptr;
    QTableWidget *m_table;
    bool m_scrolledToMorning = false;
    bool m_updating = false;
};

} // namespace musb::ui
