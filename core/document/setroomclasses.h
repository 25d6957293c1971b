#pragma once
// The undo command SetRoomClasses.

#include "planner/home.h"

#include <QUndoCommand>

#include <vector>

namespace musb::doc {

class EditorDocument;

/// Replaces the room classes (added, renamed, recoloured, reweighted, removed) and own_room_weight.
/// Edits of one spin box merge while the merge key stays the same.
class SetRoomClasses final : public QUndoCommand
{
public:
    SetRoomClasses(EditorDocument *doc, const QString &text, std::vector<musb::RoomClass> classes,
                   musb::Real ownRoomWeight, int mergeKey = -1, QUndoCommand *parent = nullptr);
    void redo() override;
    void undo() override;
    int id() const override { return 10; }
    bool mergeWith(const QUndoCommand *other) override;

private:
    EditorDocument *m_doc;
    std::vector<musb::RoomClass> m_before, m_after;
    musb::Real m_ownBefore, m_ownAfter;
    int m_mergeKey;
};

} // namespace musb::doc
