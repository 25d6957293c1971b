#include "addregion.h"

#include "editordocument.h"

#include <QCoreApplication>

namespace musb::doc {

AddRegion::AddRegion(EditorDocument *doc, musb::Region region, QUndoCommand *parent)
    : QUndoCommand(parent)
    , m_doc(doc)
    , m_region(std::move(region))
    , m_index(static_cast<int>(doc->home().regions.size()))
{
    setText(QCoreApplication::translate("musb::doc", "Add room %1")
                .arg(QString::fromStdString(m_region.id)));
}

void AddRegion::redo()
{
    m_doc->insertRegion(m_index, m_region);
}

void AddRegion::undo()
{
    m_region = m_doc->takeRegion(m_index);
}

} // namespace musb::doc
