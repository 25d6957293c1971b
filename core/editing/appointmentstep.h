#pragma once
// The base of AddAppointment and RemoveAppointment.

#include "model/home.h"

#include <QJsonObject>
#include <QUndoCommand>

namespace musb::doc {

class EditorDocument;

/// One item of a resident's schedule at one index, put in or taken out with its unknown members.
class AppointmentStep : public QUndoCommand
{
protected:
    AppointmentStep(EditorDocument *doc, int resident, int index, QUndoCommand *parent);
    /// Puts the item, with its unknown members, in at the index.
    void insert();
    /// Takes it out again, keeping both for insert().
    void take();

    EditorDocument *m_doc;
    int m_resident;
    int m_index;
    musb::ScheduleItem m_item;
    QJsonObject m_extra;
};

} // namespace musb::doc
