#pragma once
// The undo commands ChangeLevels and ChangeConnectors.

#include "editing/snapshotedit.h"

#include "model/home.h"

#include <vector>

namespace musb::doc {

/// Changes the building's levels (add, rename, reorder, elevation, a level's map): the whole home
/// before and after, since a new or moved level also names the level of every room and door.
/// Edits with one merge key (typing in one field) merge.
class ChangeLevels final : public SnapshotEdit<musb::Home>
{
public:
    ChangeLevels(EditorDocument *doc, const QString &text, musb::Home after, int mergeKey = -1,
                 QUndoCommand *parent = nullptr);
    int id() const override { return 40; }

private:
    void apply(const musb::Home &home) override;
};

/// Adds, changes or removes lifts and stairs (SPEC §14): the list before and after.
class ChangeConnectors final : public SnapshotEdit<std::vector<musb::Connector>>
{
public:
    ChangeConnectors(EditorDocument *doc, const QString &text, std::vector<musb::Connector> after,
                     int mergeKey = -1, QUndoCommand *parent = nullptr);
    int id() const override { return 41; }

private:
    void apply(const std::vector<musb::Connector> &connectors) override;
};

} // namespace musb::doc
