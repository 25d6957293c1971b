#pragma once
// The building's verbs (SPEC §14): levels and their lifts and stairs, each one undo step.

#include "document/mapunderlay.h"
#include "model/home.h"

#include <QString>

#include <optional>

namespace musb::doc {

class EditorDocument;

/// Adds, renames, reorders and removes levels and places and edits connectors, as FloorVerbs does
/// for rooms: each verb pushes one command on the document's stack, testable without a mouse.
class LevelVerbs final
{
public:
    explicit LevelVerbs(EditorDocument *document);

    /// Adds a level above the top one and returns its index. A home without levels first gets its
    /// ground floor, L0, which holds every room it has.
    int addLevel(const QString &name = {}) const;
    /// Edits with the same merge key (typing in one field) merge into one undo step.
    void renameLevel(int index, const QString &name, int mergeKey = -1) const;
    void setElevation(int index, double elevation, int mergeKey = -1) const;
    /// That level's nav2 map.yaml (relative to the home file; empty: none), with the copy of its
    /// bytes the home then carries (so that a home of the database keeps its map; nullopt: none,
    /// the level is drawn from the path). One undo step.
    void setLevelMap(int index, const QString &mapPath, std::optional<MapUnderlay> copy = std::nullopt) const;
    /// Moves a level up (delta +1) or down (−1) the building; false at the top or the bottom.
    bool moveLevel(int index, int delta) const;
    /// Removes a level with nothing on it (no room, doorway or connector stop); false otherwise.
    bool removeLevel(int index) const;

    /// Adds a lift or stairs (its id is chosen if empty) and returns its id.
    QString addConnector(musb::Connector connector) const;
    void changeConnector(int index, musb::Connector connector, int mergeKey = -1) const;
    void removeConnector(int index) const;

    /// The default name of the level at index: "Ground floor", "First floor", …
    static QString defaultLevelName(int index);
    /// home with every room, doorway and stop naming its level (empty means the first level,
    /// which a reorder would change).
    static musb::Home withExplicitLevels(musb::Home home);

private:
    EditorDocument *m_doc;
};

} // namespace musb::doc
