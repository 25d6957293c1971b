#include "addresident.h"

#include "editordocument.h"

#include <QCoreApplication>

namespace musb::doc {

AddResident::AddResident(EditorDocument *doc, musb::Resident resident, QUndoCommand *parent)
    : QUndoCommand(parent)
    , m_doc(doc)
    , m_resident(std::move(resident))
    , m_index(static_cast<int>(doc->home().residents.size()))
{
    setText(QCoreApplication::translate("musb::doc", "Add resident %1")
                .arg(QString::fromStdString(m_resident.name)));
}

void AddResident::redo()
{
    m_doc->insertResident(m_index, m_resident);
}

void AddResident::undo()
{
    m_resident = m_doc->takeResident(m_index);
}

} // namespace musb::doc
