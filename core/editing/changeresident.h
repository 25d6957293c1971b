#pragma once
// The undo command ChangeResident.

#include "editing/snapshotedit.h"

#include "model/home.h"

namespace musb::doc {

/// Changes a resident's id, name, speed, private room or absences; the schedule goes through
/// the appointment commands. Edits with one merge key (typing in one field) merge.
class ChangeResident final : public SnapshotEdit<musb::Resident>
{
public:
    ChangeResident(EditorDocument *doc, const QString &text, int index, musb::Resident after,
                   int mergeKey = -1, QUndoCommand *parent = nullptr);
    int id() const override { return 20; }

private:
    /// resident, with the schedule the document has now.
    void apply(const musb::Resident &resident) override;
    bool sameTarget(const SnapshotEdit &other) const override;

    int m_index;
};

} // namespace musb::doc
