#include "appointmentdialog.h"

#include "buttonrows.h"
#include "localeformat.h"

#include "document/scheduleconflict.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDateEdit>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QRadioButton>
#include <QTimeEdit>
#include <QVBoxLayout>

namespace musb::ui {

namespace {
QTime toTime(musb::Seconds t)
{
    return t >= musb::kDaySeconds ? QTime(23, 59) : QTime(0, 0).addSecs(static_cast<int>(t));
}
} // namespace

AppointmentDialog::AppointmentDialog(const musb::Home &home, int resident, int index,
                                     const musb::ScheduleItem &item, QWidget *parent)
    : QDialog(parent)
    , m_home(home)
    , m_resident(resident)
    , m_index(index)
    , m_title(new QLineEdit(QString::fromStdString(item.title)))
    , m_region(new QComboBox)
    , m_start(new QTimeEdit(toTime(item.start)))
    , m_end(new QTimeEdit(toTime(item.end)))
    , m_available(new QCheckBox(tr("May be disturbed (available)")))
    , m_daily(new QRadioButton(tr("Daily")))
    , m_weekdays(new QRadioButton(tr("On weekdays:")))
    , m_once(new QRadioButton(tr("On one date:")))
    , m_date(new QDateEdit)
    , m_error(new QLabel)
{
    setWindowTitle(index < 0 ? tr("New appointment") : tr("Edit appointment"));
    for (const musb::Region &r : home.regions)
        m_region->addItem(QStringLiteral("%1 — %2").arg(QString::fromStdString(r.id), QString::fromStdString(r.name)),
                          QString::fromStdString(r.id));
    m_region->setCurrentIndex(m_region->findData(QString::fromStdString(item.region)));
    m_start->setDisplayFormat(localeformat::timeEditFormat());
    m_end->setDisplayFormat(localeformat::timeEditFormat());
    m_available->setChecked(item.available);
    auto *days = new QHBoxLayout;
    for (int d = 0; d < 7; ++d) {
        const auto day = static_cast<musb::Weekday>(d);
        m_days[d] = new QCheckBox(QString::fromUtf8(musb::weekdayName(day).data()));
        m_days[d]->setChecked(std::find(item.days.begin(), item.days.end(), day) != item.days.end());
        days->addWidget(m_days[d]);
    }
    m_date->setCalendarPopup(true);
    localeformat::setDateEditFormat(m_date);
    m_date->setDate(item.date ? QDate(item.date->year, item.date->month, item.date->day) : QDate::currentDate());
    (item.date ? m_once : item.days.empty() ? m_daily : m_weekdays)->setChecked(true);
    m_error->setStyleSheet(QStringLiteral("color: #b00000"));
    m_error->setWordWrap(true);

    auto *form = new QFormLayout;
    form->addRow(tr("Title"), m_title);
    form->addRow(tr("Room"), m_region);
    form->addRow(tr("Start"), m_start);
    form->addRow(tr("End"), m_end);
    form->addRow(QString(), m_available);
    form->addRow(tr("Recurs"), m_daily);
    form->addRow(m_weekdays, days);
    form->addRow(m_once, m_date);
    QDialogButtonBox *buttons = okCancelButtons(this);
    auto *layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(m_error);
    layout->addWidget(buttons);
}

musb::ScheduleItem AppointmentDialog::item() const
{
    musb::ScheduleItem item;
    item.title = m_title->text().trimmed().toStdString();
    item.region = m_region->currentData().toString().toStdString();
    item.start = QTime(0, 0).secsTo(m_start->time());
    item.end = m_end->time() == QTime(23, 59) ? musb::kDaySeconds : QTime(0, 0).secsTo(m_end->time());
    item.available = m_available->isChecked();
    if (m_weekdays->isChecked())
        for (int d = 0; d < 7; ++d)
            if (m_days[d]->isChecked())
                item.days.push_back(static_cast<musb::Weekday>(d));
    if (m_once->isChecked()) {
        const QDate q = m_date->date();
        item.date = musb::Date{q.year(), q.month(), q.day()};
    }
    return item;
}

void AppointmentDialog::accept()
{
    const musb::ScheduleItem candidate = item();
    if (m_weekdays->isChecked() && candidate.days.empty()) {
        m_error->setText(tr("Choose at least one weekday."));
        return;
    }
    if (candidate.region.empty()) {
        m_error->setText(tr("Choose the room of the appointment."));
        return;
    }
    const musb::Resident &resident = m_home.residents.at(static_cast<size_t>(m_resident));
    if (const auto reason = doc::scheduleConflict(resident, candidate, m_index)) {
        m_error->setText(tr("Refused: %1.").arg(*reason));
        return;
    }
    QDialog::accept();
}

} // namespace musb::ui
