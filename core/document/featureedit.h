#pragma once
// The undo command behind every in-place edit of regions and doorways (geometry or properties).

#include "planner/home.h"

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

bool operator==(const musb::Region &a, const musb::Region &b);
bool operator==(const musb::Doorway &a, const musb::Doorway &b);

} // namespace musb::doc
