#include "editing/appointmentstep.h"

#include "editing/editordocument.h"

#include <tuple>

namespace musb::doc {

AppointmentStep::AppointmentStep(EditorDocument *doc, int resident, int index, QUndoCommand *parent)
    : QUndoCommand(parent)
    , m_doc(doc)
    , m_resident(resident)
    , m_index(index)
{}

void AppointmentStep::insert()
{
    m_doc->insertScheduleItem(m_resident, m_index, m_item, m_extra);
}

void AppointmentStep::take()
{
    std::tie(m_item, m_extra) = m_doc->takeScheduleItem(m_resident, m_index);
}

} // namespace musb::doc
