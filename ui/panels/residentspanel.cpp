#include "residentspanel.h"

#include "buttonrows.h"
#include "canvas/floorscene.h"
#include "editing/additem.h"
#include "editing/changeresident.h"
#include "editing/editordocument.h"
#include "editing/featureedit.h"
#include "editing/removeresident.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QStandardItemModel>
#include <QTableWidget>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>

namespace musb::ui {

namespace {
constexpr char kNewRoom[] = "musb:new-room"; ///< the room list's "new private room" entry
}

ResidentsPanel::ResidentsPanel(doc::EditorDocument *document, FloorScene *scene, QWidget *parent)
    : QWidget(parent)
    , m_doc(document)
    , m_scene(scene)
    , m_list(new QListWidget)
    , m_id(new QLineEdit)
    , m_name(new QLineEdit)
    , m_speed(new QDoubleSpinBox)
    , m_stairs(new QCheckBox(tr("Can use stairs")))
    , m_room(new QComboBox)
    , m_pick(new QToolButton)
    , m_absences(new QTableWidget(0, 3))
{
    m_speed->setRange(0.01, 3);
    m_speed->setDecimals(2);
    m_speed->setSingleStep(0.05);
    m_speed->setSuffix(tr(" m/s"));
    m_room->setObjectName(QStringLiteral("ResidentRoom"));
    m_pick->setText(tr("Pick on floor"));
    m_pick->setCheckable(true);
    m_pick->setToolTip(tr("Then click the resident's room on the floor"));
    m_absences->setHorizontalHeaderLabels({tr("From"), tr("To"), tr("Reason")});
    m_absences->horizontalHeader()->setSectionResizeMode(Reason, QHeaderView::Stretch);
    m_absences->verticalHeader()->hide();
    auto *add = new QPushButton(tr("Add"));
    add->setObjectName(QStringLiteral("AddResident"));
    add->setToolTip(tr("A new resident, in a free private room (or a new one beside the floor)"));
    auto *remove = new QPushButton(tr("Remove"));
    auto *addAbsence = new QPushButton(tr("Add absence"));
    auto *removeAbsence = new QPushButton(tr("Remove absence"));
    QHBoxLayout *buttons = buttonRow({add, remove});
    auto *roomRow = new QHBoxLayout;
    roomRow->addWidget(m_room, 1);
    roomRow->addWidget(m_pick);
    auto *form = new QFormLayout;
    form->addRow(tr("Id"), m_id);
    form->addRow(tr("Name"), m_name);
    form->addRow(tr("Speed"), m_speed);
    m_stairs->setToolTip(tr("Off: this resident changes floors by lift only"));
    form->addRow(QString(), m_stairs);
    form->addRow(tr("Private room"), roomRow);
    QHBoxLayout *absenceButtons = buttonRow({addAbsence, removeAbsence});
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addWidget(m_list, 2);
    layout->addLayout(buttons);
    layout->addLayout(form);
    layout->addWidget(m_absences, 1);
    layout->addLayout(absenceButtons);

    connect(m_list, &QListWidget::currentRowChanged, this, [this](int row) {
        if (!m_updating)
            setCurrentResident(row);
    });
    connect(add, &QPushButton::clicked, this, &ResidentsPanel::addResident);
    connect(remove, &QPushButton::clicked, this, &ResidentsPanel::removeCurrent);
    connect(m_name, &QLineEdit::editingFinished, this, [this] {
        const std::string name = m_name->text().trimmed().toStdString();
        commit(tr("Rename resident"), [&](musb::Resident &r) { r.name = name; });
    });
    connect(m_id, &QLineEdit::editingFinished, this, [this] {
        const QString id = m_id->text().trimmed();
        if (m_current < 0 || id.toStdString() == m_doc->home().residents[static_cast<size_t>(m_current)].id)
            return;
        if (id.isEmpty() || m_doc->residentIndex(id) >= 0) {
            emit message(tr("Resident ids are unique and not empty."));
            return refreshForm();
        }
        commit(tr("Change resident id"), [&](musb::Resident &r) { r.id = id.toStdString(); });
    });
    const int speedKey = doc::FeatureEdit::newMergeKey();
    connect(m_speed, &QDoubleSpinBox::valueChanged, this, [this, speedKey](double v) {
        commit(tr("Change walking speed"), [&](musb::Resident &r) { r.speed = v; }, speedKey + 1000000 * m_current);
    });
    connect(m_stairs, &QCheckBox::toggled, this, [this](bool on) {
        commit(tr("Change stairs use"), [&](musb::Resident &r) { r.stairs = on; });
    });
    connect(m_room, &QComboBox::activated, this, [this] {
        if (m_room->currentData().toString() == QLatin1String(kNewRoom))
            return giveNewRoom();
        const std::string room = m_room->currentData().toString().toStdString();
        commit(tr("Change private room"), [&](musb::Resident &r) { r.room = room; });
    });
    connect(m_scene, &FloorScene::featureSelectionChanged, this, [this] {
        const auto regions = m_scene->selectedRegionIndices();
        if (!m_pick->isChecked() || regions.size() != 1)
            return;
        m_pick->setChecked(false);
        const musb::Region &picked = m_doc->home().regions[static_cast<size_t>(regions.front())];
        const musb::RoomClass *c = m_doc->home().findClass(picked.classId);
        if (!c || !c->isPrivate) {
            emit message(tr("%1 is not a private room. Pick a private room, or make it one under Properties → Class.")
                             .arg(QString::fromStdString(picked.name.empty() ? picked.id : picked.name)));
            return;
        }
        const std::string room = picked.id;
        commit(tr("Change private room"), [&](musb::Resident &r) { r.room = room; });
    });
    connect(addAbsence, &QPushButton::clicked, this, [this] {
        const QDate today = QDate::currentDate();
        const musb::Date d{today.year(), today.month(), today.day()};
        commit(tr("Add absence"), [&](musb::Resident &r) { r.absent.push_back({d, d, tr("away").toStdString()}); });
    });
    connect(removeAbsence, &QPushButton::clicked, this, [this] {
        const int row = m_absences->currentRow();
        if (row >= 0)
            commit(tr("Remove absence"), [&](musb::Resident &r) { r.absent.erase(r.absent.begin() + row); });
    });
    connect(m_absences, &QTableWidget::cellChanged, this, &ResidentsPanel::commitAbsences);
    connect(m_doc, &doc::EditorDocument::changed, this, [this](const doc::ChangeEvent &e) {
        // Region geometry does not show here: a vertex drag must not rebuild the list each move.
        using Kind = doc::ChangeEvent::Kind;
        if (e.kind == Kind::Reset || e.isResident() || e.kind == Kind::RegionInserted || e.kind == Kind::RegionRemoved)
            refreshList();
        if (e.kind == Kind::Reset) // a new home: show the first resident's day at once
            setCurrentResident(m_doc->home().residents.empty() ? -1 : 0);
    });
    refreshList();
}

void ResidentsPanel::setCurrentResident(int index)
{
    const int count = static_cast<int>(m_doc->home().residents.size());
    m_current = index >= 0 && index < count ? index : -1;
    m_updating = true;
    m_list->setCurrentRow(m_current);
    m_updating = false;
    refreshForm();
    emit currentResidentChanged(m_current);
}

void ResidentsPanel::refreshList()
{
    m_updating = true;
    const auto &residents = m_doc->home().residents;
    m_list->clear();
    for (const musb::Resident &r : residents)
        m_list->addItem(QStringLiteral("%1 (%2) — %3").arg(QString::fromStdString(r.name), QString::fromStdString(r.id),
                                                           r.room.empty() ? tr("no room") : QString::fromStdString(r.room)));
    if (m_current >= static_cast<int>(residents.size()))
        m_current = static_cast<int>(residents.size()) - 1;
    m_list->setCurrentRow(m_current);
    m_updating = false;
    refreshForm();
}

void ResidentsPanel::refreshForm()
{
    m_updating = true;
    const musb::Home &home = m_doc->home();
    const bool valid = m_current >= 0;
    for (QWidget *w : std::initializer_list<QWidget *>{m_id, m_name, m_speed, m_stairs, m_room, m_pick, m_absences})
        w->setEnabled(valid);
    m_stairs->setVisible(home.levelCount() > 1);
    m_room->clear();
    m_absences->setRowCount(0);
    if (valid) {
        const musb::Resident &r = home.residents[static_cast<size_t>(m_current)];
        m_id->setText(QString::fromStdString(r.id));
        m_name->setText(QString::fromStdString(r.name));
        m_speed->setValue(r.speed);
        m_stairs->setChecked(r.stairs);
        m_room->addItem(tr("(none)"), QString());
        // Only private rooms: a resident's room must be of the private class (SPEC §4); rooms
        // another resident has are shown but cannot be chosen.
        for (const musb::Region &region : home.regions) {
            const musb::RoomClass *c = home.findClass(region.classId);
            if (!c || !c->isPrivate)
                continue;
            const musb::Resident *owner = nullptr;
            for (const musb::Resident &other : home.residents)
                if (other.room == region.id && &other != &r)
                    owner = &other;
            const QString label = tr("%1 — %2").arg(QString::fromStdString(region.id), QString::fromStdString(region.name));
            m_room->addItem(owner ? tr("%1 (%2's)").arg(label, QString::fromStdString(owner->name.empty() ? owner->id : owner->name))
                                  : label,
                            QString::fromStdString(region.id));
            if (owner)
                if (auto *model = qobject_cast<QStandardItemModel *>(m_room->model()))
                    model->item(m_room->count() - 1)->setEnabled(false);
        }
        m_room->addItem(tr("New private room beside the floor"), QLatin1String(kNewRoom));
        m_room->setCurrentIndex(std::max(0, m_room->findData(QString::fromStdString(r.room))));
        m_absences->setRowCount(static_cast<int>(r.absent.size()));
        for (size_t i = 0; i < r.absent.size(); ++i) {
            const int row = static_cast<int>(i);
            m_absences->setItem(row, From, new QTableWidgetItem(QString::fromStdString(r.absent[i].from.toString())));
            m_absences->setItem(row, To, new QTableWidgetItem(QString::fromStdString(r.absent[i].to.toString())));
            m_absences->setItem(row, Reason, new QTableWidgetItem(QString::fromStdString(r.absent[i].reason)));
        }
    } else {
        m_id->clear();
        m_name->clear();
    }
    m_updating = false;
}

void ResidentsPanel::commit(const QString &text, const std::function<void(musb::Resident &)> &change, int mergeKey)
{
    if (m_updating || m_current < 0)
        return;
    musb::Resident r = m_doc->home().residents[static_cast<size_t>(m_current)];
    change(r);
    m_doc->undoStack()->push(new doc::ChangeResident(m_doc, text, m_current, std::move(r), mergeKey));
}

// An absence's From moved past its To takes the To along, keeping the absence as long as it was
// (as a calendar moves an event's end with its start), and says so; a To before its From is
// refused with the reason.
void ResidentsPanel::commitAbsences(int editedRow, int editedColumn)
{
    if (m_updating || m_current < 0)
        return;
    const musb::Resident &before = m_doc->home().residents[static_cast<size_t>(m_current)];
    QString moved;
    std::vector<musb::Absence> absences;
    for (int row = 0; row < m_absences->rowCount(); ++row) {
        const auto from = musb::Date::parse(m_absences->item(row, From)->text().trimmed().toStdString());
        auto to = musb::Date::parse(m_absences->item(row, To)->text().trimmed().toStdString());
        if (!from || !to) {
            emit message(tr("Absences run from a date to a date, written YYYY-MM-DD."));
            return refreshForm();
        }
        if (*to < *from && row == editedRow && editedColumn == From && size_t(row) < before.absent.size()) {
            const musb::Absence &was = before.absent[size_t(row)];
            to = musb::Date::fromDaysSinceEpoch(from->daysSinceEpoch() + (was.to.daysSinceEpoch() - was.from.daysSinceEpoch()));
            moved = tr("The absence now ends on %1: its end moved with its start, keeping its length.")
                        .arg(QString::fromStdString(to->toString()));
        }
        if (*to < *from) {
            emit message(tr("An absence cannot end before it starts: %1 is before %2. The dates were put back.")
                             .arg(QString::fromStdString(to->toString()), QString::fromStdString(from->toString())));
            return refreshForm();
        }
        absences.push_back({*from, *to, m_absences->item(row, Reason)->text().trimmed().toStdString()});
    }
    commit(tr("Change absences"), [&](musb::Resident &r) { r.absent = absences; });
    if (!moved.isEmpty())
        emit message(moved);
}

QString ResidentsPanel::freePrivateRoom() const
{
    const musb::Home &home = m_doc->home();
    for (const musb::Region &region : home.regions) {
        const musb::RoomClass *c = home.findClass(region.classId);
        const bool taken = std::any_of(home.residents.begin(), home.residents.end(),
                                       [&](const musb::Resident &r) { return r.room == region.id; });
        if (c && c->isPrivate && !taken)
            return QString::fromStdString(region.id);
    }
    return {};
}

std::optional<musb::Region> ResidentsPanel::newPrivateRoom() const
{
    const musb::Home &home = m_doc->home();
    const auto cls = std::find_if(home.classes.begin(), home.classes.end(), [](const musb::RoomClass &c) { return c.isPrivate; });
    if (cls == home.classes.end())
        return std::nullopt;
    // Beside the floor's right edge, level with its bottom, so that it overlaps nothing; the
    // user moves it into place and adds its doorway.
    double right = 0, bottom = 0;
    bool first = true;
    for (const musb::Region &region : home.regions)
        for (const musb::Point &p : region.polygon.outer()) {
            right = first ? p.x() : std::max(right, p.x());
            bottom = first ? p.y() : std::min(bottom, p.y());
            first = false;
        }
    const double x0 = first ? 0 : right + 2, y0 = bottom;
    musb::Region room;
    room.id = m_doc->uniqueFeatureId(QStringLiteral("room-")).toStdString();
    room.name = m_doc->uniqueRegionName(tr("Private room %1")).toStdString();
    room.classId = cls->id;
    room.level = m_scene->currentLevelId();
    room.polygon.outer() = {{x0, y0}, {x0, y0 + 4}, {x0 + 4, y0 + 4}, {x0 + 4, y0}, {x0, y0}};
    return room;
}

void ResidentsPanel::giveNewRoom()
{
    std::optional<musb::Region> room = newPrivateRoom();
    if (m_current < 0 || !room) {
        emit message(tr("The home has no private room class: mark one class private under Room classes."));
        return refreshForm();
    }
    musb::Resident r = m_doc->home().residents[static_cast<size_t>(m_current)];
    r.room = room->id;
    const QString name = QString::fromStdString(room->name);
    auto *step = new QUndoCommand(tr("Give %1 a new private room").arg(QString::fromStdString(r.name)));
    new doc::AddRegion(m_doc, std::move(*room), step);
    new doc::ChangeResident(m_doc, tr("Change private room"), m_current, std::move(r), -1, step);
    m_doc->undoStack()->push(step);
    emit message(tr("%1 was added beside the floor: move it into place and give it a doorway.").arg(name));
}

void ResidentsPanel::addResident()
{
    musb::Resident r;
    r.id = m_doc->uniqueResidentId(QStringLiteral("r")).toStdString();
    r.name = tr("New resident").toStdString();
    // Every plan needs each resident in a private room (SPEC §4): a free one is given at once,
    // or a new one is made in the same undo step.
    r.room = freePrivateRoom().toStdString();
    if (!r.room.empty()) {
        const QString room = QString::fromStdString(r.room);
        m_doc->undoStack()->push(new doc::AddResident(m_doc, std::move(r)));
        emit message(tr("The new resident has the free private room %1; choose another under Private room.").arg(room));
    } else if (std::optional<musb::Region> room = newPrivateRoom()) {
        r.room = room->id;
        const QString name = QString::fromStdString(room->name);
        auto *step = new QUndoCommand(tr("Add resident with a new private room"));
        new doc::AddRegion(m_doc, std::move(*room), step);
        new doc::AddResident(m_doc, std::move(r), step);
        m_doc->undoStack()->push(step);
        emit message(tr("No private room was free: %1 was added beside the floor. Move it into place and give it a doorway.")
                         .arg(name));
    } else {
        m_doc->undoStack()->push(new doc::AddResident(m_doc, std::move(r)));
    }
    setCurrentResident(static_cast<int>(m_doc->home().residents.size()) - 1);
}

void ResidentsPanel::removeCurrent()
{
    if (m_current < 0)
        return;
    m_doc->undoStack()->push(new doc::RemoveResident(m_doc, m_current));
    setCurrentResident(std::min(m_current, static_cast<int>(m_doc->home().residents.size()) - 1));
}

} // namespace musb::ui
