#include "editing/removeresident.h"

#include "editing/editordocument.h"

#include <QCoreApplication>

namespace musb::doc {

RemoveResident::RemoveResident(EditorDocument *doc, int index, QUndoCommand *parent)
    : QUndoCommand(parent)
    , m_doc(doc)
    , m_index(index)
    , m_resident(doc->home().residents.at(static_cast<size_t>(index)))
{
    setText(QCoreApplication::translate("musb::doc", "Remove resident %1")
                .arg(QString::fromStdString(m_resident.name)));
}

void RemoveResident::redo()
{
    m_resident = m_doc->takeResident(m_index);
}

void RemoveResident::undo()
{
    m_doc->insertResident(m_index, m_resident);
}

} // namespace musb::doc
