#pragma once
// The undo commands behind every in-place edit of regions and doorways (geometry or properties):
// MoveVertices, MoveRegions, ChangeDoorway and ChangeRegion.

#include "model/home.h"

#include <QUndoCommand>

#include <utility>
#include <vector>

namespace musb::doc {

class EditorDocument;

/// Replaces some regions and doorways in place; remembers what they were. Commands of the same
/// id() and merge key (one drag) merge into one undo step; a step that changes nothing is obsolete.
class FeatureEdit : public QUndoCommand
{
public:
    using RegionAfter = std::pair<int, musb::Region>;
    using DoorwayAfter = std::pair<int, musb::Doorway>;

    /// mergeKey < 0 never merges; use newMergeKey() once per drag.
    FeatureEdit(EditorDocument *doc, const QString &text, std::vector<RegionAfter> regions,
                std::vector<DoorwayAfter> doorways, int mergeKey = -1, QUndoCommand *parent = nullptr);

    void redo() override;
    void undo() override;
    bool mergeWith(const QUndoCommand *other) override;

    static int newMergeKey();
    int mergeKey() const { return m_mergeKey; }

private:
    struct RegionChange { int index; musb::Region before; musb::Region after; };
    struct DoorwayChange { int index; musb::Doorway before; musb::Doorway after; };
    bool changesNothing() const;

    EditorDocument *m_doc;
    std::vector<RegionChange> m_regions;
    std::vector<DoorwayChange> m_doorways;
    int m_mergeKey;
};

/// A FeatureEdit of one kind: only edits of the same kind (id()) and merge key merge.
template <int Kind>
class FeatureEditOf final : public FeatureEdit
{
public:
    using FeatureEdit::FeatureEdit;
    int id() const override { return Kind; }
};

/// Moves vertices of regions (shared vertices of neighbours included) and the doorway ends on them.
using MoveVertices = FeatureEditOf<1>;
/// Moves whole regions and the doorways between them.
using MoveRegions = FeatureEditOf<2>;
/// Changes one doorway.
using ChangeDoorway = FeatureEditOf<3>;
/// Changes one region's properties or geometry (name, class, vertices typed in, a vertex inserted or removed).
using ChangeRegion = FeatureEditOf<4>;

bool operator==(const musb::Region &a, const musb::Region &b);
bool operator==(const musb::Doorway &a, const musb::Doorway &b);

} // namespace musb::doc
