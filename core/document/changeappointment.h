#pragma once
// The undo command ChangeAppointment.

#include "planner/home.h"

#include <QUndoCommand>

namespace musb::doc {

class EditorDocument;

/// Changes one schedule item (times dragged on the timeline, or edited in the dialog or table);
/// the moves of one drag share a merge key and become one undo step.
class ChangeAppointment final : public QUndoCommand
{
public:
    ChangeAppointment(EditorDocument *doc, int resident, int index, musb::ScheduleItem after,
                      int mergeKey = -1, QUndoCommand *parent = nullptr);
    void redo() override;
    void undo() override;
    int id() const override { return 30; }
    bool mergeWith(const QUndoCommand *other) override;

private:
    EditorDocument *m_doc;
    int m_resident;
    int m_index;
    musb::ScheduleItem m_before, m_after;
    int m_mergeKey;
};

} // namespace musb::doc
