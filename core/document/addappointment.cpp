#include "addappointment.h"

#include "editordocument.h"

#include <QCoreApplication>

namespace musb::doc {

AddAppointment::AddAppointment(EditorDocument *doc, int resident, musb::ScheduleItem item,
                               QUndoCommand *parent)
    : QUndoCommand(parent)
    , m_doc(doc)
    , m_resident(resident)
    , m_index(static_cast<int>(doc->home().residents.at(static_cast<size_t>(resident)).schedule.size()))
    , m_item(std::move(item))
{
    setText(QCoreApplication::translate("musb::doc", "Add appointment %1 for %2")
                .arg(QString::fromStdString(m_item.title),
                     QString::fromStdString(doc->home().residents[static_cast<size_t>(resident)].name)));
}

void AddAppointment::redo()
{
    m_doc->insertScheduleItem(m_resident, m_index, m_item);
}

void AddAppointment::undo()
{
    m_item = m_doc->takeScheduleItem(m_resident, m_index).first;
}

} // namespace musb::doc
