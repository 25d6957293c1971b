#include "editing/addappointment.h"

#include "editing/editordocument.h"

#include <QCoreApplication>

namespace musb::doc {

AddAppointment::AddAppointment(EditorDocument *doc, int resident, musb::ScheduleItem item,
                               QUndoCommand *parent)
    : AppointmentStep(doc, resident,
                      static_cast<int>(doc->home().residents.at(static_cast<size_t>(resident)).schedule.size()), parent)
{
    m_item = std::move(item);
    setText(QCoreApplication::translate("musb::doc", "Add appointment %1 for %2")
                .arg(QString::fromStdString(m_item.title),
                     QString::fromStdString(doc->home().residents[static_cast<size_t>(resident)].name)));
}

} // namespace musb::doc
