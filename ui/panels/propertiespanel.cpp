#include "propertiespanel.h"
#include "localeformat.h"

#include "canvas/floorgeometry.h"
#include "canvas/floorscene.h"
#include "editing/changeresident.h"
#include "editing/editordocument.h"
#include "editing/featureedit.h"
#include "editing/floorverbs.h"
#include "editing/renameregion.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QHeaderView>
#include <QLabel>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QPushButton>
#include <QRegularExpression>
#include <QStackedWidget>
#include <QTableWidget>
#include <QVBoxLayout>

#include <cmath>

namespace musb::ui {

namespace {

QString shortTime(musb::Seconds t)
{
    const QString full = QString::fromStdString(musb::formatTimeOfDay(t));
    return full.endsWith(QStringLiteral(":00")) ? full.left(5) : full;
}

QTableWidget *coordinateTable()
{
    auto *t = new QTableWidget(0, 2);
    t->setHorizontalHeaderLabels({QObject::tr("x (m)"), QObject::tr("y (m)")});
    t->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    t->verticalHeader()->setDefaultSectionSize(22);
    return t;
}

void fillTable(QTableWidget *t, const QPolygonF &points)
{
    t->setRowCount(static_cast<int>(points.size()));
    for (int i = 0; i < points.size(); ++i)
        for (int c = 0; c < 2; ++c) {
            auto *item = new QTableWidgetItem(QString::number(c == 0 ? points[i].x() : points[i].y(), 'f', 3));
            item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            t->setItem(i, c, item);
        }
}

std::optional<QPointF> readRow(const QTableWidget *t, int row)
{
    bool okX = false, okY = false;
    const double x = t->item(row, 0)->text().toDouble(&okX);
    const double y = t->item(row, 1)->text().toDouble(&okY);
    if (!okX || !okY || !std::isfinite(x) || !std::isfinite(y))
        return std::nullopt;
    return QPointF(x, y);
}

std::optional<QPolygonF> readTable(const QTableWidget *t)
{
    QPolygonF out;
    for (int i = 0; i < t->rowCount(); ++i) {
        const std::optional<QPointF> p = readRow(t, i);
        if (!p)
            return std::nullopt;
        out << *p;
    }
    return out;
}

} // namespace

PropertiesPanel::PropertiesPanel(doc::EditorDocument *document, FloorScene *scene, QWidget *parent)
    : QWidget(parent)
    , m_doc(document)
    , m_scene(scene)
    , m_stack(new QStackedWidget)
    , m_nothing(new QLabel(tr("Select a room or a doorway to see and edit its properties.")))
{
    m_nothing->setWordWrap(true);
    m_nothing->setAlignment(Qt::AlignTop | Qt::AlignLeft);
    m_stack->addWidget(m_nothing);
    m_stack->addWidget(buildRegionPage());
    m_stack->addWidget(buildDoorwayPage());
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addWidget(m_stack);
    connect(m_scene, &FloorScene::featureSelectionChanged, this, &PropertiesPanel::refresh);
    connect(m_doc, &doc::EditorDocument::changed, this, &PropertiesPanel::refresh);
    refresh();
}

QWidget *PropertiesPanel::buildRegionPage()
{
    auto *page = new QWidget;
    auto *form = new QFormLayout(page);
    form->setRowWrapPolicy(QFormLayout::WrapLongRows); // fits a 320 px dock, German labels too
    m_id = new QLineEdit;
    m_name = new QLineEdit;
    m_class = new QComboBox;
    m_area = new QLabel;
    m_resident = new QComboBox;
    m_allowed = new QCheckBox(tr("The robot may enter"));
    m_quiet = new QLineEdit;
    m_quiet->setPlaceholderText(tr("e.g. 22:00-24:00, 00:00-07:00"));
    m_quiet->setToolTip(tr("Times the robot must not enter, rest or search here (SPEC §3)"));
    m_vertices = coordinateTable();
    m_vertices->setToolTip(tr("Type a corner's coordinates: the corners neighbouring rooms share and the doorways on "
                              "its walls follow, as when dragging it"));
    m_insertVertex = new QPushButton(tr("Insert vertex"));
    m_insertVertex->setToolTip(tr("A new corner in the middle of the selected corner's wall (in both rooms of a shared wall)"));
    m_removeVertex = new QPushButton(tr("Remove vertex"));
    m_removeVertex->setToolTip(tr("Removes the selected corner (and the neighbouring room's corner on it)"));
    auto *vertexButtons = new QHBoxLayout;
    vertexButtons->addWidget(m_insertVertex);
    vertexButtons->addWidget(m_removeVertex);
    form->addRow(tr("Id"), m_id);
    form->addRow(tr("Name"), m_name);
    form->addRow(tr("Class"), m_class);
    form->addRow(tr("Area"), m_area);
    form->addRow(tr("Private room of"), m_resident);
    form->addRow(tr("Robot"), m_allowed);
    form->addRow(tr("Robot quiet times"), m_quiet);
    form->addRow(tr("Vertices"), m_vertices);
    form->addRow(QString(), vertexButtons);

    connect(m_id, &QLineEdit::editingFinished, this, &PropertiesPanel::commitId);
    connect(m_name, &QLineEdit::editingFinished, this, [this] {
        if (std::optional<musb::Region> r = editedRegion()) {
            r->name = m_name->text().trimmed().toStdString();
            commitRegion(*r, tr("Rename room"));
        }
    });
    connect(m_class, &QComboBox::activated, this, [this] {
        if (std::optional<musb::Region> r = editedRegion()) {
            r->classId = m_class->currentData().toString().toStdString();
            commitRegion(*r, tr("Change room class"));
        }
    });
    connect(m_allowed, &QCheckBox::toggled, this, [this](bool on) {
        if (std::optional<musb::Region> r = editedRegion()) {
            r->robotAllowed = on;
            commitRegion(*r, on ? tr("Allow the robot in") : tr("Bar the robot from"));
        }
    });
    connect(m_quiet, &QLineEdit::editingFinished, this, [this] {
        std::optional<musb::Region> r = editedRegion();
        if (!r)
            return;
        const auto windows = parseWindows(m_quiet->text());
        if (!windows) {
            emit message(tr("Quiet times are HH:MM-HH:MM with the start before the end, separated by commas."));
            m_quiet->setText(formatWindows(r->robotQuiet));
            return;
        }
        r->robotQuiet = *windows;
        commitRegion(*r, tr("Change robot quiet times"));
    });
    connect(m_resident, &QComboBox::activated, this, &PropertiesPanel::commitResident);
    connect(m_vertices, &QTableWidget::cellChanged, this, [this](int row, int) { commitVertex(row); });
    connect(m_insertVertex, &QPushButton::clicked, this, &PropertiesPanel::insertVertexRow);
    connect(m_removeVertex, &QPushButton::clicked, this, &PropertiesPanel::removeVertexRow);
    return page;
}

QWidget *PropertiesPanel::buildDoorwayPage()
{
    auto *page = new QWidget;
    auto *form = new QFormLayout(page);
    form->setRowWrapPolicy(QFormLayout::WrapLongRows);
    m_doorId = new QLineEdit;
    m_between = new QLabel;
    m_doorLength = new QLabel;
    m_closed = new QCheckBox(tr("Closed to the robot"));
    m_ends = coordinateTable();
    form->addRow(tr("Id"), m_doorId);
    form->addRow(tr("Between"), m_between);
    form->addRow(tr("Width"), m_doorLength);
    form->addRow(tr("Robot"), m_closed);
    form->addRow(tr("Ends"), m_ends);
    connect(m_doorId, &QLineEdit::editingFinished, this, [this] {
        std::optional<musb::Doorway> d = editedDoorway();
        if (!d)
            return;
        const QString id = m_doorId->text().trimmed();
        if (id.isEmpty() || id.toStdString() == d->id)
            return refresh();
        if (m_doc->doorwayIndex(id) >= 0 || m_doc->regionIndex(id) >= 0) {
            emit message(tr("The id %1 is taken by another feature.").arg(id));
            return refresh();
        }
        d->id = id.toStdString();
        commitDoorway(*d, tr("Rename doorway"));
    });
    connect(m_closed, &QCheckBox::toggled, this, [this](bool closed) {
        if (std::optional<musb::Doorway> d = editedDoorway()) {
            d->closed = closed;
            commitDoorway(*d, closed ? tr("Close doorway") : tr("Open doorway"));
        }
    });
    connect(m_ends, &QTableWidget::cellChanged, this, &PropertiesPanel::commitDoorwayEnds);
    return page;
}

void PropertiesPanel::refresh()
{
    const std::vector<int> regions = m_scene->selectedRegionIndices();
    const std::vector<int> doors = m_scene->selectedDoorwayIndices();
    m_region = m_doorway = -1;
    if (regions.size() == 1 && doors.empty())
        showRegion(regions.front());
    else if (doors.size() == 1 && regions.empty())
        showDoorway(doors.front());
    else {
        m_nothing->setText(regions.size() + doors.size() > 1
                               ? tr("%n features selected.", nullptr, static_cast<int>(regions.size() + doors.size()))
                               : tr("Select a room or a doorway to see and edit its properties."));
        m_stack->setCurrentIndex(0);
    }
}

void PropertiesPanel::showRegion(int index)
{
    m_updating = true;
    m_region = index;
    const musb::Home &home = m_doc->home();
    const musb::Region &r = home.regions[static_cast<size_t>(index)];
    if (!m_id->hasFocus())
        m_id->setText(QString::fromStdString(r.id));
    if (!m_name->hasFocus())
        m_name->setText(QString::fromStdString(r.name));
    m_class->clear();
    for (const musb::RoomClass &c : home.classes)
        m_class->addItem(QString::fromStdString(c.name.empty() ? c.id : c.name), QString::fromStdString(c.id));
    if (m_class->findData(QString::fromStdString(r.classId)) < 0)
        m_class->addItem(tr("%1 (unknown class)").arg(QString::fromStdString(r.classId)), QString::fromStdString(r.classId));
    m_class->setCurrentIndex(m_class->findData(QString::fromStdString(r.classId)));
    m_area->setText(tr("%1 m²").arg(localeformat::number(polygonArea(r), 2)));
    m_resident->clear();
    m_resident->addItem(tr("(nobody)"), QString());
    for (const musb::Resident &p : home.residents)
        m_resident->addItem(QStringLiteral("%1 (%2)").arg(QString::fromStdString(p.name), QString::fromStdString(p.id)),
                            QString::fromStdString(p.id));
    m_resident->setCurrentIndex(0);
    for (const musb::Resident &p : home.residents)
        if (p.room == r.id)
            m_resident->setCurrentIndex(m_resident->findData(QString::fromStdString(p.id)));
    m_allowed->setChecked(r.robotAllowed);
    if (!m_quiet->hasFocus())
        m_quiet->setText(formatWindows(r.robotQuiet));
    fillTable(m_vertices, openRing(r));
    m_stack->setCurrentIndex(1);
    m_updating = false;
}

void PropertiesPanel::showDoorway(int index)
{
    m_updating = true;
    m_doorway = index;
    const musb::Doorway &d = m_doc->home().doorways[static_cast<size_t>(index)];
    if (!m_doorId->hasFocus())
        m_doorId->setText(QString::fromStdString(d.id));
    m_between->setText(tr("%1 and %2").arg(QString::fromStdString(d.between[0]), QString::fromStdString(d.between[1])));
    m_doorLength->setText(tr("%1 m").arg(localeformat::number(std::hypot(d.b.x() - d.a.x(), d.b.y() - d.a.y()), 2)));
    m_closed->setChecked(d.closed);
    fillTable(m_ends, QPolygonF({QPointF(d.a.x(), d.a.y()), QPointF(d.b.x(), d.b.y())}));
    m_stack->setCurrentIndex(2);
    m_updating = false;
}

std::optional<musb::Region> PropertiesPanel::editedRegion() const
{
    if (m_updating || m_region < 0)
        return std::nullopt;
    return m_doc->home().regions[static_cast<size_t>(m_region)];
}

std::optional<musb::Doorway> PropertiesPanel::editedDoorway() const
{
    if (m_updating || m_doorway < 0)
        return std::nullopt;
    return m_doc->home().doorways[static_cast<size_t>(m_doorway)];
}

void PropertiesPanel::commitRegion(const musb::Region &after, const QString &text)
{
    m_doc->undoStack()->push(new doc::ChangeRegion(m_doc, text, {{m_region, after}}, {}));
}

void PropertiesPanel::commitDoorway(const musb::Doorway &after, const QString &text)
{
    m_doc->undoStack()->push(new doc::ChangeDoorway(m_doc, text, {}, {{m_doorway, after}}));
}

void PropertiesPanel::commitId()
{
    if (m_updating || m_region < 0)
        return;
    const musb::Region &r = m_doc->home().regions[static_cast<size_t>(m_region)];
    const QString id = m_id->text().trimmed();
    if (id.isEmpty() || id.toStdString() == r.id) {
        m_id->setText(QString::fromStdString(r.id));
        return;
    }
    if (m_doc->regionIndex(id) >= 0 || m_doc->doorwayIndex(id) >= 0) {
        emit message(tr("The id %1 is taken by another feature.").arg(id));
        m_id->setText(QString::fromStdString(r.id));
        return;
    }
    const QString old = QString::fromStdString(r.id);
    // Keep the selection on the renamed room.
    m_doc->undoStack()->push(new doc::RenameRegion(m_doc, old, id));
    m_scene->setSelection({id}, {});
}

void PropertiesPanel::commitVertex(int row)
{
    if (m_updating || m_region < 0)
        return;
    const std::optional<QPointF> p = readRow(m_vertices, row);
    if (!p) {
        emit message(tr("Coordinates are numbers in metres."));
        return refresh();
    }
    // The same verb as a drag: shared corners and doorway ends follow, one undo step.
    if (!doc::FloorVerbs(m_doc).moveVertex({m_region, row}, *p))
        refresh();
}

void PropertiesPanel::insertVertexRow()
{
    if (m_region < 0)
        return;
    const QPolygonF ring = openRing(m_doc->home().regions[static_cast<size_t>(m_region)]);
    if (ring.isEmpty())
        return;
    const int row = m_vertices->currentRow() >= 0 ? m_vertices->currentRow() : static_cast<int>(ring.size()) - 1;
    const QPointF middle = (ring[row] + ring[(row + 1) % ring.size()]) / 2;
    const int region = m_region;
    if (const auto inserted = doc::FloorVerbs(m_doc).insertVertex(region, row, middle); inserted && m_region == region)
        m_vertices->setCurrentCell(inserted->second, 0);
}

void PropertiesPanel::removeVertexRow()
{
    const int row = m_vertices->currentRow();
    if (m_region < 0 || row < 0)
        return;
    const doc::VertexRemoval removal = doc::FloorVerbs(m_doc).removeVertices({{m_region, row}});
    if (!removal.removed)
        emit message(tr("%1 would keep fewer than three corners: delete the room instead.")
                         .arg(QString::fromStdString(removal.tooFewCorners)));
}

void PropertiesPanel::commitDoorwayEnds()
{
    if (m_updating || m_doorway < 0)
        return;
    const auto points = readTable(m_ends);
    if (!points || points->size() != 2) {
        emit message(tr("Coordinates are numbers in metres."));
        return refresh();
    }
    musb::Doorway d = m_doc->home().doorways[static_cast<size_t>(m_doorway)];
    d.a = musb::Point((*points)[0].x(), (*points)[0].y());
    d.b = musb::Point((*points)[1].x(), (*points)[1].y());
    commitDoorway(d, tr("Edit doorway ends"));
}

void PropertiesPanel::commitResident()
{
    if (m_updating || m_region < 0)
        return;
    const musb::Home &home = m_doc->home();
    const std::string room = home.regions[static_cast<size_t>(m_region)].id;
    const std::string chosen = m_resident->currentData().toString().toStdString();
    std::vector<std::pair<int, musb::Resident>> changes;
    for (size_t i = 0; i < home.residents.size(); ++i) {
        musb::Resident p = home.residents[i];
        const bool should = p.id == chosen;
        if ((p.room == room) == should)
            continue;
        p.room = should ? room : std::string();
        changes.emplace_back(static_cast<int>(i), std::move(p));
    }
    if (changes.empty())
        return;
    m_doc->undoStack()->beginMacro(tr("Assign private room %1").arg(QString::fromStdString(room)));
    for (auto &[i, p] : changes)
        m_doc->undoStack()->push(new doc::ChangeResident(m_doc, tr("Change private room"), i, std::move(p)));
    m_doc->undoStack()->endMacro();
}

QString PropertiesPanel::formatWindows(const std::vector<musb::TimeWindow> &windows)
{
    QStringList parts;
    for (const musb::TimeWindow &w : windows)
        parts << shortTime(w.start) + QLatin1Char('-') + shortTime(w.end);
    return parts.join(QStringLiteral(", "));
}

std::optional<std::vector<musb::TimeWindow>> PropertiesPanel::parseWindows(const QString &text)
{
    std::vector<musb::TimeWindow> out;
    static const QRegularExpression dash(QStringLiteral("\\s*[-–]\\s*"));
    for (const QString &part : text.split(QLatin1Char(','), Qt::SkipEmptyParts)) {
        const QStringList ends = part.trimmed().split(dash);
        if (ends.size() != 2)
            return std::nullopt;
        const auto start = musb::parseTimeOfDay(ends[0].trimmed().toStdString());
        const auto end = musb::parseTimeOfDay(ends[1].trimmed().toStdString());
        if (!start || !end || !(*start < *end))
            return std::nullopt;
        out.push_back({*start, *end});
    }
    return out;
}

} // namespace musb::ui
