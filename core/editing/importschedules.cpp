#include "editing/importschedules.h"

#include "editing/editordocument.h"

namespace musb::doc {

ImportSchedules::ImportSchedules(EditorDocument *doc, HomeDocument after, const QString &text, QUndoCommand *parent)
    : QUndoCommand(text, parent), m_doc(doc), m_before(doc->document()), m_after(std::move(after))
{
    setObsolete(!documentDifference(m_before, m_after));
}

void ImportSchedules::redo()
{
    m_doc->setContent(m_after);
}

void ImportSchedules::undo()
{
    m_doc->setContent(m_before);
}

} // namespace musb::doc
