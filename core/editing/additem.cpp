#include "editing/additem.h"

#include "editing/editordocument.h"

#include <QCoreApplication>

namespace musb::doc {

template <class Item>
struct AddItem<Item>::Kind
{
    std::vector<Item> musb::Home::*items;
    void (EditorDocument::*insert)(int, Item);
    Item (EditorDocument::*take)(int);
    const char *text;         ///< the undo text, "%1" the item's label
    std::string Item::*label;
};

template <>
const AddRegion::Kind AddRegion::kind{&musb::Home::regions, &EditorDocument::insertRegion, &EditorDocument::takeRegion,
                                      QT_TRANSLATE_NOOP("musb::doc", "Add room %1"), &musb::Region::id};
template <>
const AddDoorway::Kind AddDoorway::kind{&musb::Home::doorways, &EditorDocument::insertDoorway, &EditorDocument::takeDoorway,
                                        QT_TRANSLATE_NOOP("musb::doc", "Add doorway %1"), &musb::Doorway::id};
template <>
const AddResident::Kind AddResident::kind{&musb::Home::residents, &EditorDocument::insertResident, &EditorDocument::takeResident,
                                          QT_TRANSLATE_NOOP("musb::doc", "Add resident %1"), &musb::Resident::name};

template <class Item>
AddItem<Item>::AddItem(EditorDocument *doc, Item item, QUndoCommand *parent)
    : QUndoCommand(parent)
    , m_doc(doc)
    , m_item(std::move(item))
    , m_index(static_cast<int>((doc->home().*kind.items).size()))
{
    setText(QCoreApplication::translate("musb::doc", kind.text).arg(QString::fromStdString(m_item.*kind.label)));
}

template <class Item>
void AddItem<Item>::redo()
{
    (m_doc->*kind.insert)(m_index, m_item);
}

template <class Item>
void AddItem<Item>::undo()
{
    m_item = (m_doc->*kind.take)(m_index);
}

template class AddItem<musb::Region>;
template class AddItem<musb::Doorway>;
template class AddItem<musb::Resident>;

} // namespace musb::doc
