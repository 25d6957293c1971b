#pragma once
// The undo command SetRoomClasses.

#include "editing/snapshotedit.h"

#include "model/home.h"

#include <vector>

namespace musb::doc {

/// The room classes with own_room_weight, as SetRoomClasses replaces them.
struct RoomClasses final
{
    std::vector<musb::RoomClass> classes;
    musb::Real ownRoomWeight;
};

/// Replaces the room classes (added, renamed, recoloured, reweighted, removed) and own_room_weight.
/// Edits of one spin box merge while the merge key stays the same.
class SetRoomClasses final : public SnapshotEdit<RoomClasses>
{
public:
    SetRoomClasses(EditorDocument *doc, const QString &text, std::vector<musb::RoomClass> classes,
                   musb::Real ownRoomWeight, int mergeKey = -1, QUndoCommand *parent = nullptr);
    int id() const override { return 10; }

private:
    void apply(const RoomClasses &value) override;
};

} // namespace musb::doc
