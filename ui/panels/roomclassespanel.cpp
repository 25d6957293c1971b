#include "roomclassespanel.h"
#include "localeformat.h"

#include "buttonrows.h"
#include "editing/editordocument.h"
#include "editing/setroomclasses.h"

#include <QColorDialog>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include <map>

namespace musb::ui {

RoomClassesPanel::RoomClassesPanel(doc::EditorDocument *document, QWidget *parent)
    : QWidget(parent)
    , m_doc(document)
    , m_table(new QTableWidget(0, ColumnCount))
    , m_ownRoom(new QDoubleSpinBox)
{
    m_table->setHorizontalHeaderLabels({tr("Id"), tr("Name"), tr("Colour"), tr("Weight"), tr("Private"),
                                        tr("Normalised"), tr("Rooms")});
    m_table->horizontalHeader()->setSectionResizeMode(Name, QHeaderView::Stretch);
    m_table->verticalHeader()->hide();
    m_ownRoom->setRange(0, 100);
    m_ownRoom->setDecimals(3);
    m_ownRoom->setSingleStep(0.05);
    m_ownRoom->setToolTip(tr("Spare-time weight of a resident's own room (Eq. 8)"));
    auto *add = new QPushButton(tr("Add"));
    auto *remove = new QPushButton(tr("Remove"));
    QHBoxLayout *buttons = buttonRow({add, remove});
    auto *own = new QFormLayout;
    own->addRow(tr("Own room weight"), m_ownRoom);
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addWidget(m_table);
    layout->addLayout(own);
    layout->addLayout(buttons);

    connect(add, &QPushButton::clicked, this, &RoomClassesPanel::addClass);
    connect(remove, &QPushButton::clicked, this, [this] { removeClass(m_table->currentRow()); });
    connect(m_table, &QTableWidget::cellChanged, this, &RoomClassesPanel::commitCell);
    connect(m_table, &QTableWidget::cellDoubleClicked, this, [this](int row, int column) {
        if (column == Colour)
            pickColour(row);
    });
    connect(m_ownRoom, &QDoubleSpinBox::valueChanged, this, [this](double w) {
        if (m_updating)
            return;
        static const int key = 1 << 30; // typing in the box is one step
        m_doc->undoStack()->push(new doc::SetRoomClasses(m_doc, tr("Change own room weight"), m_doc->home().classes, w, key));
    });
    connect(m_doc, &doc::EditorDocument::changed, this, [this](const doc::ChangeEvent &e) {
        if (e.kind == doc::ChangeEvent::Kind::RegionChanged)
            m_refresh.start(); // coalesced: a vertex drag changes regions at every mouse move
        else if (e.kind == doc::ChangeEvent::Kind::ClassesChanged || e.kind == doc::ChangeEvent::Kind::Reset
                 || e.kind == doc::ChangeEvent::Kind::RegionInserted || e.kind == doc::ChangeEvent::Kind::RegionRemoved)
            refresh();
    });
    m_refresh.setSingleShot(true);
    m_refresh.setInterval(150);
    connect(&m_refresh, &QTimer::timeout, this, &RoomClassesPanel::refresh);
    refresh();
}

void RoomClassesPanel::refresh()
{
    m_updating = true;
    const musb::Home &home = m_doc->home();
    std::map<std::string, int> rooms;
    for (const musb::Region &r : home.regions)
        ++rooms[r.classId];
    // Eq. 8: normalise over the classes present; the own room is a class of its own, and the
    // private class then holds the other private rooms (present when there are at least two).
    double sum = home.ownRoomWeight;
    auto present = [&](const musb::RoomClass &c) { return rooms[c.id] >= (c.isPrivate ? 2 : 1); };
    for (const musb::RoomClass &c : home.classes)
        if (present(c))
            sum += c.spareTimeWeight;
    m_table->setRowCount(static_cast<int>(home.classes.size()));
    for (size_t i = 0; i < home.classes.size(); ++i) {
        const musb::RoomClass &c = home.classes[i];
        const int row = static_cast<int>(i);
        auto set = [&](int column, const QString &text, bool editable) {
            auto *item = new QTableWidgetItem(text);
            if (!editable)
                item->setFlags(item->flags() & ~Qt::ItemIsEditable);
            m_table->setItem(row, column, item);
            return item;
        };
        set(Id, QString::fromStdString(c.id), false);
        set(Name, QString::fromStdString(c.name), true);
        auto *colour = set(Colour, QString::fromStdString(c.color), false);
        colour->setToolTip(tr("Double-click to choose a colour"));
        if (QColor::isValidColorName(QString::fromStdString(c.color)))
            colour->setBackground(QColor::fromString(QString::fromStdString(c.color)));
        set(Weight, QString::number(c.spareTimeWeight), true);
        auto *priv = set(Private, QString(), false);
        priv->setFlags((priv->flags() | Qt::ItemIsUserCheckable) & ~Qt::ItemIsEditable);
        priv->setCheckState(c.isPrivate ? Qt::Checked : Qt::Unchecked);
        set(Normalised, present(c) && sum > 0 ? localeformat::number(c.spareTimeWeight / sum, 3) : tr("—"), false)
            ->setToolTip(tr("p_C normalised over the classes present on the floor (Eq. 8)"));
        set(Rooms, QString::number(rooms[c.id]), false);
    }
    m_ownRoom->setValue(home.ownRoomWeight);
    m_ownRoom->setSuffix(sum > 0 ? tr("   (normalised %1)").arg(localeformat::number(home.ownRoomWeight / sum, 3)) : QString());
    m_updating = false;
}

void RoomClassesPanel::commitCell(int row, int column)
{
    if (m_updating)
        return;
    std::vector<musb::RoomClass> classes = m_doc->home().classes;
    musb::RoomClass &c = classes.at(static_cast<size_t>(row));
    const QString text = m_table->item(row, column)->text().trimmed();
    if (column == Name) {
        c.name = text.toStdString();
    } else if (column == Weight) {
        bool ok = false;
        const double w = text.toDouble(&ok);
        if (!ok || w < 0) {
            emit message(tr("A spare-time weight is a number of at least 0."));
            return refresh();
        }
        c.spareTimeWeight = w;
    } else if (column == Private) {
        c.isPrivate = m_table->item(row, column)->checkState() == Qt::Checked;
    } else {
        return;
    }
    m_doc->undoStack()->push(new doc::SetRoomClasses(m_doc, tr("Change room class %1").arg(QString::fromStdString(c.id)),
                                                     std::move(classes), m_doc->home().ownRoomWeight));
}

void RoomClassesPanel::pickColour(int row)
{
    std::vector<musb::RoomClass> classes = m_doc->home().classes;
    musb::RoomClass &c = classes.at(static_cast<size_t>(row));
    const QColor chosen = QColorDialog::getColor(QColor::fromString(QString::fromStdString(c.color)), this,
                                                 tr("Colour of %1").arg(QString::fromStdString(c.name)));
    if (!chosen.isValid())
        return;
    c.color = chosen.name().toStdString();
    m_doc->undoStack()->push(new doc::SetRoomClasses(m_doc, tr("Recolour room class"), std::move(classes), m_doc->home().ownRoomWeight));
}

void RoomClassesPanel::addClass()
{
    std::vector<musb::RoomClass> classes = m_doc->home().classes;
    musb::RoomClass c;
    c.id = m_doc->uniqueClassId(QStringLiteral("class-")).toStdString();
    c.name = tr("New class").toStdString();
    c.spareTimeWeight = 0.05;
    classes.push_back(c);
    m_doc->undoStack()->push(new doc::SetRoomClasses(m_doc, tr("Add room class"), std::move(classes), m_doc->home().ownRoomWeight));
}

bool RoomClassesPanel::removeClass(int row)
{
    const musb::Home &home = m_doc->home();
    if (row < 0 || row >= static_cast<int>(home.classes.size()))
        return false;
    const std::string id = home.classes[static_cast<size_t>(row)].id;
    QStringList users;
    for (const musb::Region &r : home.regions)
        if (r.classId == id)
            users << QString::fromStdString(r.id);
    if (!users.isEmpty()) {
        emit message(tr("%1 is still used by %n room(s) (%2): give them another class first.", nullptr,
                        static_cast<int>(users.size()))
                         .arg(QString::fromStdString(id), users.mid(0, 5).join(QStringLiteral(", "))
                                                              + (users.size() > 5 ? QStringLiteral(", …") : QString())));
        return false;
    }
    std::vector<musb::RoomClass> classes = home.classes;
    classes.erase(classes.begin() + row);
    m_doc->undoStack()->push(new doc::SetRoomClasses(m_doc, tr("Remove room class %1").arg(QString::fromStdString(id)),
                                                     std::move(classes), home.ownRoomWeight));
    return true;
}

} // namespace musb::ui
