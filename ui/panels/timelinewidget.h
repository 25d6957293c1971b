#pragma once
// A resident's whole day (00:00–24:00, scrolled inside the schedule editor) with the
// appointments that apply on one date as blocks.

#include "model/date.h"
#include "model/home.h"

#include <QWidget>

namespace musb::doc {
class EditorDocument;
}

namespace musb::ui {

/// Blocks drag to move and their edges drag to resize, on a 5-minute grid; a change that would
/// overlap another item is refused with the reason (refused()); double-click edits or adds.
class TimelineWidget final : public QWidget
{
    Q_OBJECT
public:
    static constexpr musb::Seconds kFirst = 0;
    static constexpr musb::Seconds kLast = 24 * 3600;
    /// The narrowest an hour is drawn; the editor scrolls the rest of the day into view.
    static constexpr int kMinHourWidth = 60;
    static constexpr musb::Seconds kGrid = 300;

    explicit TimelineWidget(doc::EditorDocument *document, QWidget *parent = nullptr);

    void setResident(int index);
    void setDate(const musb::Date &date);
    int resident() const { return m_resident; }

    /// Pixel column of a time of day, and the vertical middle of the blocks (for tests too).
    int xForTime(musb::Seconds t) const;
    musb::Seconds timeForX(double x) const;
    int blockY() const;
    /// Index in the schedule of the block under the point, or −1.
    int itemAt(QPoint p) const;
    /// What the tooltip says of the block under the point (a short block shows little of it):
    /// title, times, room, may or may not be disturbed; empty where there is no block.
    QString toolTipAt(QPoint p) const;

    QSize sizeHint() const override { return {24 * kMinHourWidth + 16, 90}; }
    QSize minimumSizeHint() const override { return {24 * kMinHourWidth + 16, 70}; }

signals:
    void refused(const QString &reason);
    void editRequested(int item);
    void addRequested(musb::Seconds start);

protected:
    bool event(QEvent *event) override;
    void paintEvent(QPaintEvent *event) override;
    void mousePressEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;
    void mouseReleaseEvent(QMouseEvent *event) override;
    void mouseDoubleClickEvent(QMouseEvent *event) override;
    void keyPressEvent(QKeyEvent *event) override;

private:
    enum class Drag { None, Move, ResizeStart, ResizeEnd };
    QRect blockRect(const musb::ScheduleItem &item) const;
    const musb::Resident *currentResident() const;
    void tryChange(musb::ScheduleItem candidate);

    doc::EditorDocument *m_doc;
    int m_resident = -1;
    musb::Date m_date;
    Drag m_drag = Drag::None;
    int m_item = -1;
    int m_pressX = 0;
    musb::ScheduleItem m_original;
    int m_mergeKey = -1;
    QString m_lastRefusal;
};

} // namespace musb::ui
