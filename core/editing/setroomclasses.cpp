#include "editing/setroomclasses.h"

#include "editing/editordocument.h"

namespace musb::doc {

SetRoomClasses::SetRoomClasses(EditorDocument *doc, const QString &text,
                               std::vector<musb::RoomClass> classes, musb::Real ownRoomWeight,
                               int mergeKey, QUndoCommand *parent)
    : SnapshotEdit(doc, text, {doc->home().classes, doc->home().ownRoomWeight},
                   {std::move(classes), ownRoomWeight}, mergeKey, parent)
{}

void SetRoomClasses::apply(const RoomClasses &value)
{
    m_doc->setClasses(value.classes, value.ownRoomWeight);
}

} // namespace musb::doc
