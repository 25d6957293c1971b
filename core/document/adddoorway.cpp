#include "adddoorway.h"

#include "editordocument.h"

#include <QCoreApplication>

namespace musb::doc {

AddDoorway::AddDoorway(EditorDocument *doc, musb::Doorway doorway, QUndoCommand *parent)
    : QUndoCommand(parent)
    , m_doc(doc)
    , m_doorway(std::move(doorway))
    , m_index(static_cast<int>(doc->home().doorways.size()))
{
    setText(QCoreApplication::translate("musb::doc", "Add doorway %1")
                .arg(QString::fromStdString(m_doorway.id)));
}

void AddDoorway::redo()
{
    m_doc->insertDoorway(m_index, m_doorway);
}

void AddDoorway::undo()
{
    m_doorway = m_doc->takeDoorway(m_index);
}

} // namespace musb::doc
