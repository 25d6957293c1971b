#include "searchpanel.h"

#include "localeformat.h"

#include "daysightings.h"
#include "previewcontroller.h"
#include "sightingdialog.h"

#include "canvas/floorscene.h"
#include "editing/editordocument.h"
#include "document/issuetranslation.h"
#include "document/plansequence.h"
#include "document/qtstring.h"
#include "planning/queryorder.h"

#include <QButtonGroup>
#include <QCheckBox>
#include <QComboBox>
#include <QDateEdit>
#include <QFormLayout>
#include <QGridLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QRadioButton>
#include <QScrollBar>
#include <QResizeEvent>
#include <QScrollArea>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QTabWidget>
#include <QTimeEdit>
#include <QToolButton>
#include <QTreeWidget>
#include <QUndoStack>

#include <algorithm>
#include <cmath>
#include <tuple>
#include <utility>

namespace musb::ui {

namespace {
constexpr int kIdRole = Qt::UserRole;
QTime timeOf(Seconds t) { return QTime(0, 0).addSecs(int(std::lround(std::min(t, kDaySeconds - 1)))); }
Seconds secondsOf(const QTime &t) { return t.msecsSinceStartOfDay() / 1000.0; }
Date dateOf(const QDate &d) { return Date{d.year(), d.month(), d.day()}; }
} // namespace

SearchPanel::SearchPanel(PreviewController *controller, FloorScene *scene, QWidget *parent)
    : QWidget(parent)
    , m_controller(controller)
    , m_scene(scene)
{
    setObjectName(QStringLiteral("SearchPanel"));
    buildUi();
    refillResidents();
    refillRegions();
    applyQuery(m_controller->query());
    connect(m_controller->document(), &doc::EditorDocument::changed, this, [this](const doc::ChangeEvent &e) {
        if (e.isResident() || e.kind == doc::ChangeEvent::Kind::Reset)
            refillResidents();
        if (e.isRegion() || e.kind == doc::ChangeEvent::Kind::Reset || e.kind == doc::ChangeEvent::Kind::HomeChanged)
            refillRegions();
    });
    connect(m_controller, &PreviewController::queryChanged, this, &SearchPanel::applyQuery);
    connect(m_controller, &PreviewController::snapshotChanged, this, &SearchPanel::showSnapshot);
    connect(m_controller, &PreviewController::planningStarted, this, [this] { m_status->setText(tr("Planning…")); });
    connect(m_scene, &FloorScene::featureSelectionChanged, this, &SearchPanel::onSelectionForPick);
}

void SearchPanel::buildUi()
{
    m_filter = new QLineEdit;
    m_filter->setPlaceholderText(tr("Search residents by name"));
    m_filter->setClearButtonEnabled(true);
    m_list = new QListWidget;
    m_list->setObjectName(QStringLiteral("SearchResidents"));
    m_list->setDragDropMode(QAbstractItemView::InternalMove);
    m_list->setDefaultDropAction(Qt::MoveAction);
    m_list->setToolTip(tr("Check whom to find; drag to set the order in which the robot looks for them"));
    // The list takes the height the fields below leave (scrolling its residents), so that the
    // plan's summary under them is on a 768-pixel screen too.
    m_list->setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Ignored);
    m_list->setMinimumHeight(3 * m_list->fontMetrics().height());
    m_suggest = new QPushButton(tr("Suggest order"));
    m_suggest->setToolTip(tr("Earliest available first, from their schedules (as the paper orders its queries)"));

    m_date = new QDateEdit;
    m_date->setCalendarPopup(true);
    localeformat::setDateEditFormat(m_date);
    m_start = new QTimeEdit;
    m_start->setDisplayFormat(localeformat::timeEditFormat());
    auto *now = new QPushButton(tr("Now"));
    now->setToolTip(tr("Today, from the current time"));
    m_byTime = new QRadioButton(tr("at"));
    m_byMinutes = new QRadioButton(tr("after"));
    m_deadline = new QTimeEdit;
    m_deadline->setDisplayFormat(localeformat::timeEditFormat());
    m_minutes = new QSpinBox;
    m_minutes->setRange(1, 24 * 60);
    m_minutes->setSuffix(tr(" min"));
    m_byMinutes->setChecked(true);
    m_start->setObjectName(QStringLiteral("SearchStart"));
    m_byTime->setObjectName(QStringLiteral("DeadlineAt"));
    m_byMinutes->setObjectName(QStringLiteral("DeadlineAfter"));
    m_deadline->setObjectName(QStringLiteral("DeadlineTime"));
    m_minutes->setObjectName(QStringLiteral("DeadlineMinutes"));
    auto *group = new QButtonGroup(this);
    group->addButton(m_byTime);
    group->addButton(m_byMinutes);

    m_from = new QComboBox;
    m_from->setObjectName(QStringLiteral("SearchFrom"));
    m_pick = new QToolButton;
    m_pick->setText(tr("Pick on floor"));
    m_pick->setCheckable(true);
    m_pick->setToolTip(tr("Click a room on the floor (with the select tool) to start the robot there"));
    m_useRobot = new QCheckBox(tr("Use the robot's position"));
    m_useRobot->setEnabled(false);
    m_useRobot->setToolTip(tr("Start where the robot reports it is (needs a connected robot)"));
    m_status = new QLabel;
    m_status->setWordWrap(true);
    m_status->setTextFormat(Qt::RichText);
    m_status->setObjectName(QStringLiteral("SearchStatus"));
    m_status->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_status->setAlignment(Qt::AlignLeft | Qt::AlignTop);
    // The summary and the warnings scroll beyond a few lines: however many warnings there are,
    // they never take the form's rows (three of them crushed Start and Deadline at 1366×768).
    m_statusArea = new QScrollArea;
    m_statusArea->setObjectName(QStringLiteral("SearchStatusArea"));
    m_statusArea->setWidget(m_status);
    m_statusArea->setWidgetResizable(true);
    m_statusArea->setFrameShape(QFrame::NoFrame);
    m_statusArea->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    m_statusArea->setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Fixed);

    auto *startRow = new QHBoxLayout;
    startRow->addWidget(m_start, 1);
    startRow->addWidget(now);
    // "after" and "at" one under the other: side by side they need more than a 1366 px
    // screen's dock (the "at" field was cut off), and German's words are longer.
    // Two form rows (a grid nested in one row was squeezed to the radio buttons' height, the
    // fields cut at the bottom), the fields aligned behind radio buttons of one width.
    const int radioWidth = std::max(m_byMinutes->sizeHint().width(), m_byTime->sizeHint().width());
    auto *afterRow = new QHBoxLayout;
    auto *atRow = new QHBoxLayout;
    for (auto [row, radio, field] : {std::tuple<QHBoxLayout *, QRadioButton *, QWidget *>{afterRow, m_byMinutes, m_minutes},
                                     {atRow, m_byTime, m_deadline}}) {
        radio->setMinimumWidth(radioWidth);
        row->addWidget(radio);
        row->addWidget(field, 1);
    }
    // The start room's name is elided rather than widening the dock; it comes first, so that what
    // is cut is the note "(home's start)", not the room ("Games room (home's start)").
    m_from->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    m_from->setMinimumContentsLength(10);
    auto *fromRow = new QHBoxLayout;
    fromRow->addWidget(m_from, 1);
    fromRow->addWidget(m_pick);

    auto *form = new QFormLayout;
    form->setRowWrapPolicy(QFormLayout::WrapLongRows); // a field too wide goes under its label
    form->addRow(tr("Date"), m_date);
    form->addRow(tr("Start"), startRow);
    form->addRow(tr("Deadline"), afterRow);
    form->addRow(QString(), atRow);
    form->addRow(tr("Robot starts in"), fromRow);
    form->addRow(QString(), m_useRobot);

    // The day's sightings: who, where, when, by whom; a few rows, scrolling beyond.
    m_sightingList = new QTreeWidget;
    m_sightingList->setObjectName(QStringLiteral("Sightings"));
    m_sightingList->setRootIsDecorated(false);
    m_sightingList->setHeaderLabels({tr("Time"), tr("Resident"), tr("Room"), tr("Seen by")});
    m_sightingList->setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Ignored);
    m_seen = new QPushButton(tr("Seen…"));
    m_seen->setObjectName(QStringLiteral("SeenButton"));
    m_seen->setToolTip(tr("Record that staff saw a resident in a room (also on a room's context menu)"));
    m_removeSighting = new QPushButton(tr("Remove"));
    m_removeSighting->setToolTip(tr("Remove the selected sighting (it can be undone)"));
    m_removeSighting->setEnabled(false);
    m_undoSighting = new QToolButton;
    m_redoSighting = new QToolButton;
    m_undoSighting->setObjectName(QStringLiteral("UndoSighting"));
    m_redoSighting->setObjectName(QStringLiteral("RedoSighting"));
    m_undoSighting->setEnabled(false);
    m_redoSighting->setEnabled(false);
    // The day's sightings share the height the residents' list takes, as a tab beside it: on a
    // 768-pixel screen the dock has no room for both lists and the plan's summary under them.
    auto *sightingPage = new QWidget;
    auto *sightingColumn = new QVBoxLayout(sightingPage);
    sightingColumn->setContentsMargins(0, 0, 0, 0);
    sightingColumn->addWidget(m_sightingList, 1);
    auto *sightingRow = new QHBoxLayout;
    sightingRow->addWidget(m_removeSighting);
    sightingRow->addStretch(1);
    sightingRow->addWidget(m_undoSighting);
    sightingRow->addWidget(m_redoSighting);
    sightingColumn->addLayout(sightingRow);
    auto *findPage = new QWidget;
    auto *findColumn = new QVBoxLayout(findPage);
    findColumn->setContentsMargins(0, 0, 0, 0);
    findColumn->addWidget(m_filter);
    findColumn->addWidget(m_list, 1);
    m_lists = new QTabWidget;
    m_lists->setObjectName(QStringLiteral("SearchLists"));
    m_lists->setDocumentMode(true);
    // The tabs take what the fields and the plan's summary leave, never the summary's lines.
    m_lists->setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Ignored);
    m_lists->setMinimumHeight(6 * m_list->fontMetrics().height());
    m_lists->addTab(findPage, tr("Find"));
    m_lists->setTabToolTip(0, tr("Whom to find: the checked residents, top to bottom"));
    m_lists->addTab(sightingPage, tr("Sightings"));
    m_lists->setTabToolTip(1, tr("The day's detections: who was seen where, when, by the robot or by staff"));
    auto *buttonRow = new QHBoxLayout;
    buttonRow->addWidget(m_suggest, 1);
    buttonRow->addWidget(m_seen, 1);

    auto *layout = new QVBoxLayout(this);
    layout->addWidget(m_lists, 1);
    layout->addLayout(buttonRow);
    layout->addLayout(form);
    layout->addWidget(m_statusArea);
    fitStatus();
    connect(m_seen, &QPushButton::clicked, this, [this] { recordSighting(); });
    connect(m_removeSighting, &QPushButton::clicked, this, &SearchPanel::removeSelectedSighting);
    connect(m_sightingList, &QTreeWidget::itemSelectionChanged, this, [this] {
        m_removeSighting->setEnabled(m_sightings && !m_sightingList->selectedItems().isEmpty());
    });

    connect(m_filter, &QLineEdit::textChanged, this, &SearchPanel::applyFilter);
    connect(m_list, &QListWidget::itemChanged, this, &SearchPanel::pushQuery);
    connect(m_list->model(), &QAbstractItemModel::rowsMoved, this, &SearchPanel::pushQuery);
    connect(m_suggest, &QPushButton::clicked, this, &SearchPanel::suggestOrder);
    connect(now, &QPushButton::clicked, this, &SearchPanel::setStartNow);
    connect(m_date, &QDateEdit::dateChanged, this, &SearchPanel::pushQuery);
    connect(m_start, &QTimeEdit::timeChanged, this, &SearchPanel::pushQuery);
    // Editing a deadline field chooses its mode; the panel's own updates of the other field
    // (m_updating) must not, or the mode the user chose flips at the next start change.
    connect(m_deadline, &QTimeEdit::timeChanged, this, [this] { chooseDeadlineMode(DeadlineMode::AtTime); });
    connect(m_minutes, &QSpinBox::valueChanged, this, [this] { chooseDeadlineMode(DeadlineMode::AfterMinutes); });
    connect(m_byTime, &QRadioButton::toggled, this, &SearchPanel::pushQuery);
    connect(m_from, &QComboBox::currentIndexChanged, this, &SearchPanel::pushQuery);
    connect(m_useRobot, &QCheckBox::toggled, this, [this](bool on) {
        m_from->setEnabled(!on);
        m_pick->setEnabled(!on);
        pushQuery();
    });
}

QListWidgetItem *SearchPanel::itemFor(const QString &id) const
{
    for (int i = 0; i < m_list->count(); ++i)
        if (m_list->item(i)->data(kIdRole).toString() == id)
            return m_list->item(i);
    return nullptr;
}

QStringList SearchPanel::checkedResidents() const
{
    QStringList ids;
    for (int i = 0; i < m_list->count(); ++i)
        if (m_list->item(i)->checkState() == Qt::Checked)
            ids << m_list->item(i)->data(kIdRole).toString();
    return ids;
}

void SearchPanel::refillResidents()
{
    // Keep the user's order and checks; new residents go to the end, unchecked.
    QStringList order;
    for (int i = 0; i < m_list->count(); ++i)
        order << m_list->item(i)->data(kIdRole).toString();
    const QStringList checked = checkedResidents();
    const Home &home = m_controller->document()->home();
    std::vector<const Resident *> residents;
    for (const Resident &r : home.residents)
        residents.push_back(&r);
    std::stable_sort(residents.begin(), residents.end(), [&](const Resident *a, const Resident *b) {
        const auto ia = order.indexOf(qs(a->id)), ib = order.indexOf(qs(b->id));
        return (ia < 0 ? order.size() : ia) < (ib < 0 ? order.size() : ib);
    });
    const bool was = std::exchange(m_updating, true);
    m_list->clear();
    for (const Resident *r : residents) {
        const QString id = qs(r->id);
        auto *item = new QListWidgetItem(tr("%1  (%2, %3)").arg(qs(r->name.empty() ? r->id : r->name), id, qs(r->room)));
        item->setData(kIdRole, id);
        item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsUserCheckable | Qt::ItemIsDragEnabled);
        item->setCheckState(checked.contains(id) ? Qt::Checked : Qt::Unchecked);
        m_list->addItem(item);
    }
    applyFilter();
    m_updating = was;
}

void SearchPanel::refillRegions()
{
    const Home &home = m_controller->document()->home();
    const QString keep = m_from->currentData().toString();
    const bool was = std::exchange(m_updating, true);
    m_from->clear();
    const Region *start = home.findRegion(home.robotStartRegion);
    m_from->addItem(start ? tr("%1 (home's start)").arg(qs(start->name.empty() ? start->id : start->name))
                          : tr("Home's start (none set)"),
                    QString());
    for (const Region &r : home.regions)
        m_from->addItem(r.name.empty() || r.name == r.id ? qs(r.id) : tr("%1 (%2)").arg(qs(r.name), qs(r.id)), qs(r.id));
    m_from->setCurrentIndex(std::max(0, m_from->findData(keep)));
    m_updating = was;
}

void SearchPanel::applyFilter()
{
    const QString text = m_filter->text().trimmed();
    for (int i = 0; i < m_list->count(); ++i)
        m_list->item(i)->setHidden(!text.isEmpty() && !m_list->item(i)->text().contains(text, Qt::CaseInsensitive));
}

void SearchPanel::checkResidents(const QStringList &ids)
{
    const bool was = std::exchange(m_updating, true);
    for (int i = 0; i < m_list->count(); ++i)
        m_list->item(i)->setCheckState(Qt::Unchecked);
    for (qsizetype k = ids.size() - 1; k >= 0; --k)
        if (QListWidgetItem *item = itemFor(ids[k])) {
            m_list->insertItem(0, m_list->takeItem(m_list->row(item)));
            item->setCheckState(Qt::Checked);
        }
    m_updating = was;
}

void SearchPanel::setResidents(const QStringList &ids)
{
    checkResidents(ids);
    pushQuery();
}

void SearchPanel::applyQuery(const Query &q)
{
    if (m_updating)
        return;
    const bool was = std::exchange(m_updating, true);
    // The controller has this query already: show it, push nothing back (a push from here would
    // mix the new residents with the old times).
    QStringList ids;
    for (const std::string &id : q.find)
        ids << qs(id);
    if (ids != checkedResidents())
        checkResidents(ids);
    m_date->setDate(QDate(q.date.year, q.date.month, q.date.day));
    m_start->setTime(timeOf(q.start));
    m_deadline->setTime(timeOf(q.deadline));
    if (q.deadline > q.start)
        m_minutes->setValue(int(std::lround((q.deadline - q.start) / 60)));
    if (!m_useRobot->isChecked())
        m_from->setCurrentIndex(std::max(0, m_from->findData(qs(q.from))));
    m_updating = was;
}

void SearchPanel::pushQuery()
{
    if (m_updating)
        return;
    Query q = m_controller->query();
    q.find.clear();
    for (const QString &id : checkedResidents())
        q.find.push_back(id.toStdString());
    q.date = dateOf(m_date->date());
    q.start = secondsOf(m_start->time());
    q.deadline = m_byMinutes->isChecked() ? std::min(kDaySeconds, q.start + m_minutes->value() * 60.0)
                                          : secondsOf(m_deadline->time());
    q.from = (m_useRobot->isChecked() ? m_robotRegion : m_from->currentData().toString()).toStdString();
    const bool was = std::exchange(m_updating, true);
    // Keep the other deadline field in step so that switching between them keeps the deadline.
    if (m_byMinutes->isChecked())
        m_deadline->setTime(timeOf(q.deadline));
    else if (q.deadline > q.start)
        m_minutes->setValue(int(std::lround((q.deadline - q.start) / 60)));
    m_controller->setQuery(q);
    m_updating = was;
}

SearchPanel::DeadlineMode SearchPanel::deadlineMode() const
{
    return m_byMinutes->isChecked() ? DeadlineMode::AfterMinutes : DeadlineMode::AtTime;
}

void SearchPanel::setDeadlineMode(DeadlineMode mode)
{
    (mode == DeadlineMode::AfterMinutes ? m_byMinutes : m_byTime)->setChecked(true);
}

void SearchPanel::chooseDeadlineMode(DeadlineMode mode)
{
    if (m_updating)
        return;
    {
        const QSignalBlocker block(m_byTime);
        setDeadlineMode(mode);
    }
    pushQuery();
}

void SearchPanel::suggestOrder()
{
    const SnapshotPtr s = m_controller->current();
    if (!s || !s->pre) {
        emit message(tr("The order can be suggested once the home is planned without faults."));
        return;
    }
    const Query &q = m_controller->query();
    std::vector<int> residents;
    for (const QString &id : checkedResidents())
        if (const int index = s->pre->home().residentIndex(id.toStdString()); index >= 0)
            residents.push_back(index);
    QStringList ordered;
    for (int r : earliestAvailableFirst(*s->pre, residents, q.start, q.deadline))
        ordered << qs(s->pre->home().residents[size_t(r)].id);
    setResidents(ordered);
    emit message(tr("Ordered earliest available first: %1").arg(ordered.join(QStringLiteral(", "))));
}

void SearchPanel::setStartNow()
{
    const Query now = PreviewController::defaultQuery();
    const bool was = std::exchange(m_updating, true);
    m_date->setDate(QDate(now.date.year, now.date.month, now.date.day));
    m_start->setTime(timeOf(now.start));
    m_updating = was;
    pushQuery();
}

void SearchPanel::setRobotRegion(const QString &regionId)
{
    m_robotRegion = regionId;
    m_useRobot->setEnabled(true);
    m_useRobot->setText(tr("Use the robot's position (%1)").arg(regionId));
    if (m_useRobot->isChecked())
        pushQuery();
}

void SearchPanel::onSelectionForPick()
{
    if (!m_pick->isChecked() || m_scene->selectedRegions().size() != 1)
        return;
    const int index = m_from->findData(*m_scene->selectedRegions().begin());
    if (index >= 0)
        m_from->setCurrentIndex(index);
    m_pick->setChecked(false);
}

void SearchPanel::showSnapshot(const SnapshotPtr &s)
{
    if (!s)
        return;
    QStringList lines;
    if (s->plan) {
        int searches = 0;
        for (const Visit &v : s->plan->visits)
            searches += v.searchStart ? 1 : 0;
        // musb-belief's Plan ends its searches once it expects to have found them (SPEC §13).
        const std::vector<PlannedAction> &actions = s->plan->actions;
        const auto last = std::find_if(actions.rbegin(), actions.rend(),
                                       [](const PlannedAction &a) { return a.kind != ActionKind::Rest; });
        const Seconds until = last == actions.rend() ? s->plan->query.start : last->time + s->plan->dt;
        lines << tr("Plan by %1: %n room(s) entered, %2 searched until %3; planned in %4 ms (%5 ms after the change).",
                    nullptr, int(s->plan->visits.size()))
                     .arg(qs(planners::info(s->planner).name))
                     .arg(searches)
                     .arg(localeformat::timeOfDay(until))
                     .arg(localeformat::number(s->planMs, 1), localeformat::number(s->latencyMs, 0));
        // A long last rest reads as a robot that gives up; it is not (as `musb plan` says too).
        if (const auto rest = doc::trailingRest(*s->plan); rest && s->planner != PlannerId::Musb)
            lines << tr("From %1 the plan rests: by then it expects to have found whom it can. On the robot, "
                        "the search replans after every look and every sighting, so whoever is still missing "
                        "is looked for again.")
                         .arg(localeformat::timeOfDay(*rest));
    }
    // Icons as images, not as emoji: DejaVu, the fonts of a plain X server, has no ⛔.
    for (QString &line : lines)
        line = line.toHtmlEscaped();
    int shown = 0;
    for (const Issue &i : s->issues) {
        if (++shown > 6)
            break;
        const QString text = doc::issueLine(i, m_controller->document()->home());
        lines << QStringLiteral("<img src=\":/icons/%1.svg\" width=\"14\" height=\"14\"> %2")
                     .arg(i.isError() ? QStringLiteral("error") : QStringLiteral("warning"), text.toHtmlEscaped());
    }
    m_status->setText(lines.join(QStringLiteral("<br>")));
    fitStatus();
}

// As high as the text, up to five lines; beyond that the area scrolls.
void SearchPanel::fitStatus()
{
    const int width = std::max(1, m_statusArea->width() - m_statusArea->verticalScrollBar()->sizeHint().width());
    const int needed = m_status->heightForWidth(width);
    const int cap = 5 * m_status->fontMetrics().lineSpacing();
    m_statusArea->setFixedHeight(std::clamp(needed, m_status->fontMetrics().lineSpacing(), cap));
}

void SearchPanel::resizeEvent(QResizeEvent *event)
{
    QWidget::resizeEvent(event);
    fitStatus();
}

void SearchPanel::setSightings(DaySightings *sightings)
{
    m_sightings = sightings;
    // Short buttons that name what they take back in their tooltips: the dock is narrow.
    QUndoStack *undo = sightings->undoStack();
    m_undoSighting->setText(tr("Undo"));
    m_redoSighting->setText(tr("Redo"));
    connect(m_undoSighting, &QToolButton::clicked, undo, &QUndoStack::undo);
    connect(m_redoSighting, &QToolButton::clicked, undo, &QUndoStack::redo);
    connect(undo, &QUndoStack::canUndoChanged, m_undoSighting, &QWidget::setEnabled);
    connect(undo, &QUndoStack::canRedoChanged, m_redoSighting, &QWidget::setEnabled);
    connect(undo, &QUndoStack::undoTextChanged, m_undoSighting, &QWidget::setToolTip);
    connect(undo, &QUndoStack::redoTextChanged, m_redoSighting, &QWidget::setToolTip);
    connect(sightings, &DaySightings::changed, this, &SearchPanel::showSightings);
    connect(sightings, &DaySightings::failed, this, &SearchPanel::message);
    showSightings();
}

void SearchPanel::showSightings()
{
    m_sightingList->clear();
    if (!m_sightings)
        return;
    const Home &home = m_controller->document()->home();
    const auto nameOf = [](const auto *feature, const std::string &id) {
        return qs(feature && !feature->name.empty() ? feature->name : id);
    };
    const std::vector<Detection> &day = m_sightings->detections();
    for (std::size_t i = 0; i < day.size(); ++i) {
        const Detection &d = day[i];
        auto *item = new QTreeWidgetItem(m_sightingList);
        item->setText(0, localeformat::timeOfDay(d.time));
        item->setText(1, nameOf(home.findResident(d.resident), d.resident));
        item->setText(2, nameOf(home.findRegion(d.region), d.region));
        item->setText(3, d.source == DetectionSource::Staff ? tr("staff") : tr("robot"));
        item->setData(0, kIdRole, int(i));
    }
    for (int c = 0; c < m_sightingList->columnCount(); ++c)
        m_sightingList->resizeColumnToContents(c);
    m_sightingList->scrollToBottom();
    m_removeSighting->setEnabled(false);
    m_lists->setTabText(1, day.empty() ? tr("Sightings") : tr("Sightings (%1)").arg(day.size()));
}

SightingDialog *SearchPanel::sightingDialog() const
{
    return m_dialog;
}

void SearchPanel::recordSighting(const QString &regionId)
{
    if (!m_sightings)
        return;
    QString region = regionId;
    if (region.isEmpty() && !m_scene->selectedRegions().isEmpty())
        region = *m_scene->selectedRegions().begin();
    if (region.isEmpty())
        region = m_from->currentData().toString();
    const Home &home = m_controller->document()->home();
    if (region.isEmpty() && !home.regions.empty())
        region = qs(home.robotStartRegion);
    if (m_dialog)
        m_dialog->close();
    m_dialog = new SightingDialog(home, region.toStdString(), m_controller->time(), m_sightings->isKept(), window());
    m_dialog->setAttribute(Qt::WA_DeleteOnClose);
    connect(m_dialog, &QDialog::accepted, this, [this, dialog = m_dialog.data()] {
        const std::optional<Detection> seen = dialog->sighting();
        if (!seen || !m_sightings->record(*seen))
            return;
        const Home &now = m_controller->document()->home();
        const Resident *who = now.findResident(seen->resident);
        const Region *where = now.findRegion(seen->region);
        const QString text = tr("Recorded: %1 seen in %2 at %3")
                                 .arg(qs(who && !who->name.empty() ? who->name : seen->resident),
                                      qs(where && !where->name.empty() ? where->name : seen->region),
                                      localeformat::timeOfDay(seen->time));
        emit message(m_sightings->isKept() ? text : text + tr(" (for this session only)"));
    });
    m_dialog->open();
}

void SearchPanel::removeSelectedSighting()
{
    const QList<QTreeWidgetItem *> selected = m_sightingList->selectedItems();
    if (m_sightings && !selected.isEmpty())
        m_sightings->remove(selected.first()->data(0, kIdRole).toInt());
}

} // namespace musb::ui
