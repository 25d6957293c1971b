#include "removeappointment.h"

#include "editordocument.h"

#include <QCoreApplication>

namespace musb::doc {

RemoveAppointment::RemoveAppointment(EditorDocument *doc, int resident, int index,
                                     QUndoCommand *parent)
    : QUndoCommand(parent)
    , m_doc(doc)
    , m_resident(resident)
    , m_index(index)
{
    const auto &item = doc->home().residents.at(static_cast<size_t>(resident)).schedule.at(
        static_cast<size_t>(index));
    setText(QCoreApplication::translate("musb::doc", "Remove appointment %1")
                .arg(QString::fromStdString(item.title)));
}

void RemoveAppointment::redo()
{
    std::tie(m_item, m_extra) = m_doc->takeScheduleItem(m_resident, m_index);
}

void RemoveAppointment::undo()
{
    m_doc->insertScheduleItem(m_resident, m_index, m_item, m_extra);
}

} // namespace musb::doc
