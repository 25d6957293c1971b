#include "editing/removefeatures.h"

#include "editing/editordocument.h"

#include <QCoreApplication>

namespace musb::doc {

RemoveFeatures::RemoveFeatures(EditorDocument *doc, std::set<int> regions, std::set<int> doorways,
                               QUndoCommand *parent)
    : QUndoCommand(parent)
    , m_doc(doc)
{
    const musb::Home &home = doc->home();
    std::set<std::string> removedIds;
    for (int r : regions) {
        m_regions.emplace_back(r, home.regions.at(static_cast<size_t>(r)));
        removedIds.insert(home.regions[static_cast<size_t>(r)].id);
    }
    for (size_t k = 0; k < home.doorways.size(); ++k) {
        const musb::Doorway &door = home.doorways[k];
        if (doorways.count(static_cast<int>(k)) || removedIds.count(door.between[0])
            || removedIds.count(door.between[1]))
            m_doorways.emplace_back(static_cast<int>(k), door);
    }
    // n apart: lupdate does not read a static_cast<int>(a + b) count as the translate() call's n.
    const int n = static_cast<int>(m_regions.size() + m_doorways.size());
    setText(QCoreApplication::translate("musb::doc", "Delete %n feature(s)", nullptr, n));
}

void RemoveFeatures::redo()
{
    for (auto it = m_doorways.rbegin(); it != m_doorways.rend(); ++it)
        m_doc->takeDoorway(it->first);
    for (auto it = m_regions.rbegin(); it != m_regions.rend(); ++it)
        m_doc->takeRegion(it->first);
}

void RemoveFeatures::undo()
{
    for (const auto &[index, region] : m_regions)
        m_doc->insertRegion(index, region);
    for (const auto &[index, doorway] : m_doorways)
        m_doc->insertDoorway(index, doorway);
}

} // namespace musb::doc
