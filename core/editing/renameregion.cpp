#include "editing/renameregion.h"

#include "editing/editordocument.h"

#include <QCoreApplication>

namespace musb::doc {

RenameRegion::RenameRegion(EditorDocument *doc, const QString &from, const QString &to,
                           QUndoCommand *parent)
    : QUndoCommand(parent)
    , m_doc(doc)
    , m_from(from.toStdString())
    , m_to(to.toStdString())
{
    setText(QCoreApplication::translate("musb::doc", "Rename %1 to %2").arg(from, to));
    setObsolete(from == to);
}

void RenameRegion::redo()
{
    rename(m_from, m_to);
}

void RenameRegion::undo()
{
    rename(m_to, m_from);
}

void RenameRegion::rename(const std::string &from, const std::string &to)
{
    musb::Home home = m_doc->home();
    auto swap = [&](std::string &ref) {
        if (ref == from)
            ref = to;
    };
    for (musb::Region &r : home.regions)
        swap(r.id);
    for (musb::Doorway &door : home.doorways) {
        swap(door.between[0]);
        swap(door.between[1]);
    }
    for (musb::Resident &p : home.residents) {
        swap(p.room);
        for (musb::ScheduleItem &item : p.schedule)
            swap(item.region);
    }
    swap(home.robotStartRegion);
    m_doc->renameExtraKey(QString::fromStdString(from), QString::fromStdString(to));
    m_doc->setHome(std::move(home));
}

} // namespace musb::doc
