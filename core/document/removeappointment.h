#pragma once
// The undo command RemoveAppointment.

#include "planner/home.h"

#include <QJsonObject>
#include <QUndoCommand>

namespace musb::doc {

class EditorDocument;

/// Removes one item from a resident's schedule, keeping its unknown members for undo.
class RemoveAppointment final : public QUndoCommand
{
public:
    RemoveAppointment(EditorDocument *doc, int resident, int index, QUndoCommand *parent = nullptr);
    void redo() override;
    void undo() override;

private:
    EditorDocument *m_doc;
    int m_resident;
    int m_index;
    musb::ScheduleItem m_item;
    QJsonObject m_extra;
};

} // namespace musb::doc
