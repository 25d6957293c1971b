#pragma once
// The undo command AddAppointment.

#include "planner/home.h"

#include <QUndoCommand>

namespace musb::doc {

class EditorDocument;

/// Appends an item to a resident's schedule (callers check scheduleConflict() first).
class AddAppointment final : public QUndoCommand
{
public:
    AddAppointment(EditorDocument *doc, int resident, musb::ScheduleItem item,
                   QUndoCommand *parent = nullptr);
    void redo() override;
    void undo() override;

private:
    EditorDocument *m_doc;
    int m_resident;
    int m_index;
    musb::ScheduleItem m_item;
};

} // namespace musb::doc
