#pragma once
// The undo commands that append one item to a list of the home: AddRegion, AddDoorway, AddResident.

#include "model/home.h"

#include <QUndoCommand>

namespace musb::doc {

class EditorDocument;

/// Appends an item to the home's list of its kind (regions, doorways or residents); undo takes
/// it off again.
template <class Item>
class AddItem final : public QUndoCommand
{
public:
    AddItem(EditorDocument *doc, Item item, QUndoCommand *parent = nullptr);
    void redo() override;
    void undo() override;

private:
    struct Kind;
    static const Kind kind; ///< the list, the document's mutators and the undo text of Item

    EditorDocument *m_doc;
    Item m_item;
    int m_index;
};

/// Appends a new region (drawn as a polygon or a rectangle) to the floor.
using AddRegion = AddItem<musb::Region>;
/// Appends a doorway on the shared wall of two regions.
using AddDoorway = AddItem<musb::Doorway>;
/// Appends a resident.
using AddResident = AddItem<musb::Resident>;

// Each kind's table, defined in additem.cpp.
template <>
const AddRegion::Kind AddRegion::kind;
template <>
const AddDoorway::Kind AddDoorway::kind;
template <>
const AddResident::Kind AddResident::kind;

extern template class AddItem<musb::Region>;
extern template class AddItem<musb::Doorway>;
extern template class AddItem<musb::Resident>;

} // namespace musb::doc
