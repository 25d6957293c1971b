#pragma once
// The undo command RemoveResident.

#include "model/home.h"

#include <QUndoCommand>

namespace musb::doc {

class EditorDocument;

/// Removes a resident with their schedule (their unknown members stay keyed for undo).
class RemoveResident final : public QUndoCommand
{
public:
    RemoveResident(EditorDocument *doc, int index, QUndoCommand *parent = nullptr);
    void redo() override;
    void undo() override;

private:
    EditorDocument *m_doc;
    int m_index;
    musb::Resident m_resident;
};

} // namespace musb::doc
