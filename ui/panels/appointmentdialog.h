#pragma once
// The dialog that edits one schedule item: title, room, times, availability, recurrence.

#include "model/home.h"

#include <QDialog>

class QCheckBox;
class QComboBox;
class QDateEdit;
class QLabel;
class QLineEdit;
class QRadioButton;
class QTimeEdit;

namespace musb::ui {

/// Edits a ScheduleItem; OK is refused, with the reason shown, while the item would overlap
/// another of the resident's items (doc::scheduleConflict).
class AppointmentDialog final : public QDialog
{
    Q_OBJECT
public:
    AppointmentDialog(const musb::Home &home, int resident, int index, const musb::ScheduleItem &item,
                      QWidget *parent = nullptr);

    musb::ScheduleItem item() const;
    void accept() override;

private:
    const musb::Home &m_home;
    int m_resident;
    int m_index;
    QLineEdit *m_title;
    QComboBox *m_region;
    QTimeEdit *m_start;
    QTimeEdit *m_end;
    QCheckBox *m_available;
    QRadioButton *m_daily;
    QRadioButton *m_weekdays;
    QRadioButton *m_once;
    QCheckBox *m_days[7];
    QDateEdit *m_date;
    QLabel *m_error;
};

} // namespace musb::ui
