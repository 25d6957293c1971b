#pragma once
// The undo commands ChangeLevels, ChangeLevelMaps and ChangeConnectors.

#include "editing/snapshotedit.h"

#include "document/mapunderlay.h"
#include "model/home.h"

#include <QHash>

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

/// Changes the copies of the levels' maps the home carries (HomeDocument::levelMaps), beside the
/// ChangeLevels that sets a level's map path, in one undo step.
class ChangeLevelMaps final : public SnapshotEdit<QHash<QString, MapUnderlay>>
{
public:
    ChangeLevelMaps(EditorDocument *doc, const QString &text, QHash<QString, MapUnderlay> after,
                    QUndoCommand *parent = nullptr);
    int id() const override { return 42; }

private:
    void apply(const QHash<QString, MapUnderlay> &maps) override;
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
