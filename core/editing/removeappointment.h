#pragma once
// The undo command RemoveAppointment.

#include "editing/appointmentstep.h"

namespace musb::doc {

/// Removes one item from a resident's schedule, keeping its unknown members for undo.
class RemoveAppointment final : public AppointmentStep
{
public:
    RemoveAppointment(EditorDocument *doc, int resident, int index, QUndoCommand *parent = nullptr);
    void redo() override { take(); }
    void undo() override { insert(); }
};

} // namespace musb::doc
