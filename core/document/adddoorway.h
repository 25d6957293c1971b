#pragma once
// The undo command AddDoorway.

#include "planner/home.h"

#include <QUndoCommand>

namespace musb::doc {

class EditorDocument;

/// Appends a doorway on the shared wall of two regions.
class AddDoorway final : public QUndoCommand
{
public:
    AddDoorway(EditorDocument *doc, musb::Doorway doorway, QUndoCommand *parent = nullptr);
    void redo() override;
    void undo() override;

private:
    EditorDocument *m_doc;
    musb::Doorway m_doorway;
    int m_index;
};

} // namespace musb::doc
