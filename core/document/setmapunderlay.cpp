#include "setmapunderlay.h"

#include "editordocument.h"

#include <QCoreApplication>

namespace musb::doc {

SetMapUnderlay::SetMapUnderlay(EditorDocument *doc, QString path, QUndoCommand *parent)
    : QUndoCommand(parent)
    , m_doc(doc)
    , m_before(doc->document().mapPath)
    , m_after(std::move(path))
{
    setText(m_after.isEmpty() ? QCoreApplication::translate("musb::doc", "Remove map underlay")
                              : QCoreApplication::translate("musb::doc", "Set map underlay"));
}

void SetMapUnderlay::redo()
{
    m_doc->setMapPath(m_after);
}

void SetMapUnderlay::undo()
{
    m_doc->setMapPath(m_before);
}

} // namespace musb::doc
