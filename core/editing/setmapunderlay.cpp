#include "editing/setmapunderlay.h"

#include "editing/editordocument.h"

#include <QCoreApplication>

namespace musb::doc {

SetMapUnderlay::SetMapUnderlay(EditorDocument *doc, QString path, std::optional<MapUnderlay> map, QUndoCommand *parent)
    : QUndoCommand(parent)
    , m_doc(doc)
    , m_before(doc->document().mapPath)
    , m_after(std::move(path))
    , m_mapBefore(doc->document().map)
    , m_mapAfter(std::move(map))
{
    setText(m_after.isEmpty() ? QCoreApplication::translate("musb::doc", "Remove map underlay")
                              : QCoreApplication::translate("musb::doc", "Set map underlay"));
}

void SetMapUnderlay::redo()
{
    m_doc->setMapUnderlay(m_after, m_mapAfter);
}

void SetMapUnderlay::undo()
{
    m_doc->setMapUnderlay(m_before, m_mapBefore);
}

} // namespace musb::doc
