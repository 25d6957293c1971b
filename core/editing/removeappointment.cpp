#include "editing/removeappointment.h"

#include "editing/editordocument.h"

#include <QCoreApplication>

namespace musb::doc {

RemoveAppointment::RemoveAppointment(EditorDocument *doc, int resident, int index,
                                     QUndoCommand *parent)
    : AppointmentStep(doc, resident, index, parent)
{
    const auto &item = doc->home().residents.at(static_cast<size_t>(resident)).schedule.at(
        static_cast<size_t>(index));
    setText(QCoreApplication::translate("musb::doc", "Remove appointment %1")
                .arg(QString::fromStdString(item.title)));
}

} // namespace musb::doc
