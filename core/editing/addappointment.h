#pragma once
// The undo command AddAppointment.

#include "editing/appointmentstep.h"

namespace musb::doc {

/// Appends an item to a resident's schedule (callers check scheduleConflict() first).
class AddAppointment final : public AppointmentStep
{
public:
    AddAppointment(EditorDocument *doc, int resident, musb::ScheduleItem item,
                   QUndoCommand *parent = nullptr);
    void redo() override { insert(); }
    void undo() override { take(); }
};

} // namespace musb::doc
