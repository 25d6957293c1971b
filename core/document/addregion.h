#pragma once
// The undo command AddRegion.

#include "planner/home.h"

#include <QUndoCommand>

namespace musb::doc {

class EditorDocument;

/// Appends a new region (drawn as a polygon or a rectangle) to the floor.
class AddRegion final : public QUndoCommand
{
public:
    AddRegion(EditorDocument *doc, musb::Region region, QUndoCommand *parent = nullptr);
    void redo() override;
    void undo() override;

private:
    EditorDocument *m_doc;
    musb::Region m_region;
    int m_index;
};

} // namespace musb::doc
