#include "scheduleeditor.h"

#include "buttonrows.h"
#include "localeformat.h"

#include "appointmentdialog.h"
#include "timelinewidget.h"

#include "editing/addappointment.h"
#include "editing/changeappointment.h"
#include "editing/editordocument.h"
#include "editing/removeappointment.h"
#include "document/scheduleconflict.h"

#include <QCheckBox>
#include <QDateEdit>
#include <QDialog>
#include <QDialogButtonBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>

#include <set>
#include <utility>

namespace musb::ui {

namespace {
QString shortTime(musb::Seconds t)
{
    const QString full = QString::fromStdString(musb::formatTimeOfDay(t));
    return full.endsWith(QStringLiteral(":00")) ? full.left(5) : full;
}
} // namespace

ScheduleEditor::ScheduleEditor(doc::EditorDocument *document, QWidget *parent)
    : QWidget(parent)
    , m_doc(document)
    , m_who(new QLabel)
    , m_date(new QDateEdit(QDate::currentDate()))
    , m_timeline(new TimelineWidget(document))
    , m_table(new QTableWidget(0, ColumnCount))
{
    m_date->setCalendarPopup(true);
    localeformat::setDateEditFormat(m_date);
    m_table->setHorizontalHeaderLabels({tr("Start"), tr("End"), tr("Title"), tr("Room"), tr("Available"), tr("Recurs")});
    m_table->horizontalHeader()->setSectionResizeMode(Title, QHeaderView::Stretch);
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->verticalHeader()->hide();
    auto *add = new QPushButton(tr("Add…"));
    auto *edit = new QPushButton(tr("Edit…"));
    auto *remove = new QPushButton(tr("Remove"));
    auto *copy = new QPushButton(tr("Copy to residents…"));
    copy->setToolTip(tr("Copy the selected items to other residents (meals for everyone at once)"));
    auto *top = new QHBoxLayout;
    top->addWidget(m_who);
    // Two lines, one per colour, rather than pushing "Copy to residents…" off a 1366 px screen.
    auto unbroken = [](QString words) { return words.replace(u' ', QChar(0xa0)); };
    auto *colours = new QLabel(QStringLiteral("<span style='color:#78c37d'>■</span>&nbsp;%1 <span style='color:#eb7d64'>■</span>&nbsp;%2")
                                   .arg(unbroken(tr("may be disturbed")), unbroken(tr("not to be disturbed"))));
    colours->setWordWrap(true);
    top->addWidget(colours, 1);
    top->addWidget(new QLabel(tr("Date:")));
    top->addWidget(m_date);
    top->addWidget(add);
    top->addWidget(edit);
    top->addWidget(remove);
    top->addWidget(copy);
    auto *split = new QSplitter(Qt::Vertical);
    // The whole day, scrollable: night-time items (a 05:30 wash, a 23:00 round) are shown too.
    m_timelineScroll = new QScrollArea;
    m_timelineScroll->setWidget(m_timeline);
    m_timelineScroll->setWidgetResizable(true);
    m_timelineScroll->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    m_timelineScroll->setFrameShape(QFrame::NoFrame);
    split->addWidget(m_timelineScroll);
    m_table->setMinimumHeight(40); // a 768-pixel screen: the timeline and a row or two
    split->addWidget(m_table);
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addLayout(top);
    layout->addWidget(split);

    auto toDate = [](QDate q) { return musb::Date{q.year(), q.month(), q.day()}; };
    m_timeline->setDate(toDate(m_date->date()));
    connect(m_date, &QDateEdit::dateChanged, this, [this, toDate](QDate q) {
        m_timeline->setDate(toDate(q));
        refresh();
    });
    connect(m_timeline, &TimelineWidget::refused, this, &ScheduleEditor::message);
    connect(m_timeline, &TimelineWidget::editRequested, this, &ScheduleEditor::editItem);
    connect(m_timeline, &TimelineWidget::addRequested, this, &ScheduleEditor::newItemAt);
    connect(add, &QPushButton::clicked, this, [this] { newItemAt(9 * 3600); });
    connect(edit, &QPushButton::clicked, this, [this] {
        const auto items = selectedItems();
        if (!items.empty())
            editItem(items.front());
    });
    connect(remove, &QPushButton::clicked, this, &ScheduleEditor::removeSelected);
    connect(copy, &QPushButton::clicked, this, &ScheduleEditor::copySelected);
    connect(m_table, &QTableWidget::cellChanged, this, &ScheduleEditor::commitCell);
    connect(m_table, &QTableWidget::cellDoubleClicked, this, [this](int row, int column) {
        if (column == Recurs)
            editItem(m_table->item(row, Start)->data(Qt::UserRole).toInt());
    });
    connect(m_doc, &doc::EditorDocument::changed, this, [this](const doc::ChangeEvent &e) {
        if (e.kind == doc::ChangeEvent::Kind::Reset || e.isResident()) {
            if (m_resident >= static_cast<int>(m_doc->home().residents.size()))
                setResident(-1);
            else
                refresh();
        }
    });
    refresh();
}

void ScheduleEditor::setResident(int index)
{
    m_resident = index;
    m_timeline->setResident(index);
    refresh();
}

void ScheduleEditor::setDate(const musb::Date &date)
{
    m_date->setDate(QDate(date.year, date.month, date.day));
}

void ScheduleEditor::refresh()
{
    m_updating = true;
    const auto &residents = m_doc->home().residents;
    const bool valid = m_resident >= 0 && m_resident < static_cast<int>(residents.size());
    m_who->setText(valid ? tr("<b>%1</b> (%2)").arg(QString::fromStdString(residents[static_cast<size_t>(m_resident)].name),
                                                   QString::fromStdString(residents[static_cast<size_t>(m_resident)].id))
                         : tr("No resident chosen"));
    m_table->setRowCount(0);
    if (valid) {
        const auto &schedule = residents[static_cast<size_t>(m_resident)].schedule;
        // Sorted by start for reading; each row remembers its index in the schedule.
        std::vector<int> order(schedule.size());
        for (size_t i = 0; i < order.size(); ++i)
            order[i] = static_cast<int>(i);
        std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
            return schedule[static_cast<size_t>(a)].start < schedule[static_cast<size_t>(b)].start;
        });
        m_table->setRowCount(static_cast<int>(schedule.size()));
        for (int row = 0; row < static_cast<int>(order.size()); ++row) {
            const musb::ScheduleItem &item = schedule[static_cast<size_t>(order[static_cast<size_t>(row)])];
            auto set = [&](int column, const QString &text, bool editable = true) {
                auto *cell = new QTableWidgetItem(text);
                if (!editable)
                    cell->setFlags(cell->flags() & ~Qt::ItemIsEditable);
                m_table->setItem(row, column, cell);
                return cell;
            };
            set(Start, shortTime(item.start))->setData(Qt::UserRole, order[static_cast<size_t>(row)]);
            set(End, shortTime(item.end));
            set(Title, QString::fromStdString(item.title));
            set(Room, QString::fromStdString(item.region));
            auto *available = set(Available, QString(), false);
            available->setFlags(available->flags() | Qt::ItemIsUserCheckable);
            available->setCheckState(item.available ? Qt::Checked : Qt::Unchecked);
            set(Recurs, doc::recurrenceText(item), false)->setToolTip(tr("Double-click to change"));
        }
    }
    m_updating = false;
}

std::vector<int> ScheduleEditor::selectedItems() const
{
    std::set<int> rows;
    for (const QModelIndex &i : m_table->selectionModel()->selectedIndexes())
        rows.insert(i.row());
    std::vector<int> out;
    for (int row : rows)
        out.push_back(m_table->item(row, Start)->data(Qt::UserRole).toInt());
    return out;
}

void ScheduleEditor::commitCell(int row, int column)
{
    if (m_updating || m_resident < 0)
        return;
    const int index = m_table->item(row, Start)->data(Qt::UserRole).toInt();
    const musb::Resident &resident = m_doc->home().residents[static_cast<size_t>(m_resident)];
    musb::ScheduleItem item = resident.schedule[static_cast<size_t>(index)];
    const QString text = m_table->item(row, column)->text().trimmed();
    switch (column) {
    case Start:
    case End: {
        const auto t = musb::parseTimeOfDay(text.toStdString());
        if (!t) {
            emit message(tr("Times are HH:MM."));
            return refresh();
        }
        (column == Start ? item.start : item.end) = *t;
        break;
    }
    case Title: item.title = text.toStdString(); break;
    case Room:
        if (m_doc->regionIndex(text) < 0) {
            emit message(tr("There is no room %1.").arg(text));
            return refresh();
        }
        item.region = text.toStdString();
        break;
    case Available: item.available = m_table->item(row, column)->checkState() == Qt::Checked; break;
    default: return;
    }
    if (const auto reason = doc::scheduleConflict(resident, item, index)) {
        emit message(tr("Refused: %1.").arg(*reason));
        return refresh();
    }
    m_doc->undoStack()->push(new doc::ChangeAppointment(m_doc, m_resident, index, item));
}

void ScheduleEditor::editItem(int index)
{
    if (m_resident < 0)
        return;
    const musb::ScheduleItem &item = m_doc->home().residents[static_cast<size_t>(m_resident)].schedule.at(static_cast<size_t>(index));
    AppointmentDialog dialog(m_doc->home(), m_resident, index, item, this);
    if (dialog.exec() == QDialog::Accepted)
        m_doc->undoStack()->push(new doc::ChangeAppointment(m_doc, m_resident, index, dialog.item()));
}

void ScheduleEditor::newItemAt(musb::Seconds start)
{
    if (m_resident < 0) {
        emit message(tr("Choose a resident first."));
        return;
    }
    musb::ScheduleItem item;
    item.start = start;
    item.end = std::min(start + 3600, musb::kDaySeconds);
    item.title = tr("Appointment").toStdString();
    item.region = m_doc->home().residents[static_cast<size_t>(m_resident)].room;
    AppointmentDialog dialog(m_doc->home(), m_resident, -1, item, this);
    if (dialog.exec() == QDialog::Accepted)
        addItem(dialog.item());
}

bool ScheduleEditor::addItem(const musb::ScheduleItem &item)
{
    if (m_resident < 0)
        return false;
    if (const auto reason = doc::scheduleConflict(m_doc->home().residents[static_cast<size_t>(m_resident)], item)) {
        emit message(tr("Refused: %1.").arg(*reason));
        return false;
    }
    m_doc->undoStack()->push(new doc::AddAppointment(m_doc, m_resident, item));
    return true;
}

void ScheduleEditor::removeSelected()
{
    std::vector<int> items = selectedItems();
    if (items.empty() || m_resident < 0)
        return;
    std::sort(items.rbegin(), items.rend()); // from the back, so indices stay valid
    m_doc->undoStack()->beginMacro(items.size() == 1 ? tr("Remove 1 appointment")
                                                     : tr("Remove %n appointments", nullptr, static_cast<int>(items.size())));
    for (int i : items)
        m_doc->undoStack()->push(new doc::RemoveAppointment(m_doc, m_resident, i));
    m_doc->undoStack()->endMacro();
}

QStringList ScheduleEditor::copyItems(const std::vector<int> &items, const std::vector<int> &targets)
{
    QStringList refused;
    const musb::Home &home = m_doc->home();
    const musb::Resident &from = home.residents.at(static_cast<size_t>(m_resident));
    std::vector<std::pair<int, musb::ScheduleItem>> copies;
    for (int target : targets) {
        musb::Resident trial = home.residents.at(static_cast<size_t>(target)); // grows as copies fit
        for (int i : items) {
            const musb::ScheduleItem &item = from.schedule.at(static_cast<size_t>(i));
            if (const auto reason = doc::scheduleConflict(trial, item)) {
                refused << tr("%1 for %2: %3").arg(QString::fromStdString(item.title), QString::fromStdString(trial.name), *reason);
                continue;
            }
            trial.schedule.push_back(item);
            copies.emplace_back(target, item);
        }
    }
    if (!copies.empty()) {
        m_doc->undoStack()->beginMacro(tr("Copy %n appointment(s) to other residents", nullptr, static_cast<int>(copies.size())));
        for (const auto &[target, item] : copies)
            m_doc->undoStack()->push(new doc::AddAppointment(m_doc, target, item));
        m_doc->undoStack()->endMacro();
    }
    if (!refused.isEmpty())
        emit message(tr("Not copied: %1").arg(refused.join(QStringLiteral("; "))));
    return refused;
}

void ScheduleEditor::copySelected()
{
    const std::vector<int> items = selectedItems();
    if (items.empty() || m_resident < 0) {
        emit message(tr("Select the items to copy in the table first."));
        return;
    }
    QDialog dialog(this);
    dialog.setWindowTitle(tr("Copy %n item(s) to", nullptr, static_cast<int>(items.size())));
    auto *list = new QListWidget;
    const auto &residents = m_doc->home().residents;
    for (size_t i = 0; i < residents.size(); ++i) {
        if (static_cast<int>(i) == m_resident)
            continue;
        auto *entry = new QListWidgetItem(QStringLiteral("%1 (%2)").arg(QString::fromStdString(residents[i].name),
                                                                        QString::fromStdString(residents[i].id)), list);
        entry->setData(Qt::UserRole, static_cast<int>(i));
        entry->setCheckState(Qt::Unchecked);
    }
    auto *all = new QCheckBox(tr("Everyone"));
    connect(all, &QCheckBox::toggled, list, [list](bool on) {
        for (int i = 0; i < list->count(); ++i)
            list->item(i)->setCheckState(on ? Qt::Checked : Qt::Unchecked);
    });
    QDialogButtonBox *buttons = okCancelButtons(&dialog);
    auto *layout = new QVBoxLayout(&dialog);
    layout->addWidget(all);
    layout->addWidget(list);
    layout->addWidget(buttons);
    if (dialog.exec() != QDialog::Accepted)
        return;
    std::vector<int> targets;
    for (int i = 0; i < list->count(); ++i)
        if (list->item(i)->checkState() == Qt::Checked)
            targets.push_back(list->item(i)->data(Qt::UserRole).toInt());
    copyItems(items, targets);
}

} // namespace musb::ui

namespace musb::ui {

void ScheduleEditor::showEvent(QShowEvent *event)
{
    QWidget::showEvent(event);
    if (std::exchange(m_scrolledToMorning, true))
        return;
    // Open on the working day (from 06:00); earlier and later hours are a scroll away.
    m_timelineScroll->horizontalScrollBar()->setValue(m_timeline->xForTime(6 * 3600.0) - 8);
}

} // namespace musb::ui
