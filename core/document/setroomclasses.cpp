#include "setroomclasses.h"

#include "editordocument.h"

namespace musb::doc {

SetRoomClasses::SetRoomClasses(EditorDocument *doc, const QString &text,
                               std::vector<musb::RoomClass> classes, musb::Real ownRoomWeight,
                               int mergeKey, QUndoCommand *parent)
    : QUndoCommand(text, parent)
    , m_doc(doc)
    , m_before(doc->home().classes)
    , m_after(std::move(classes))
    , m_ownBefore(doc->home().ownRoomWeight)
    , m_ownAfter(ownRoomWeight)
    , m_mergeKey(mergeKey)
{}

void SetRoomClasses::redo()
{
    m_doc->setClasses(m_after, m_ownAfter);
}

void SetRoomClasses::undo()
{
    m_doc->setClasses(m_before, m_ownBefore);
}

bool SetRoomClasses::mergeWith(const QUndoCommand *other)
{
    const auto *o = static_cast<const SetRoomClasses *>(other);
    if (m_mergeKey < 0 || o->m_mergeKey != m_mergeKey)
        return false;
    m_after = o->m_after;
    m_ownAfter = o->m_ownAfter;
    return true;
}

} // namespace musb::doc
