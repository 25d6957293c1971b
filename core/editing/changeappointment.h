#pragma once
// The undo command ChangeAppointment.

#include "editing/snapshotedit.h"

#include "model/home.h"

namespace musb::doc {

/// Changes one schedule item (times dragged on the timeline, or edited in the dialog or table);
/// the moves of one drag share a merge key and become one undo step.
class ChangeAppointment final : public SnapshotEdit<musb::ScheduleItem>
{
public:
    ChangeAppointment(EditorDocument *doc, int resident, int index, musb::ScheduleItem after,
                      int mergeKey = -1, QUndoCommand *parent = nullptr);
    int id() const override { return 30; }

private:
    void apply(const musb::ScheduleItem &item) override;
    bool sameTarget(const SnapshotEdit &other) const override;
    void merged() override;

    int m_resident;
    int m_index;
};

} // namespace musb::doc
