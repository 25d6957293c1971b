#pragma once
// The undo command AddResident.

#include "planner/home.h"

#include <QUndoCommand>

namespace musb::doc {

class EditorDocument;

/// Appends a resident.
class AddResident final : public QUndoCommand
{
public:
    AddResident(EditorDocument *doc, musb::Resident resident, QUndoCommand *parent = nullptr);
    void redo() override;
    void undo() override;

private:
    EditorDocument *m_doc;
    musb::Resident m_resident;
    int m_index;
};

} // namespace musb::doc
