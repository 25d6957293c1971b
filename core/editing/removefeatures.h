#pragma once
// The undo command RemoveFeatures.

#include "model/home.h"

#include <QUndoCommand>

#include <set>
#include <utility>
#include <vector>

namespace musb::doc {

class EditorDocument;

/// Deletes regions and doorways; the doorways of a deleted region go with it.
class RemoveFeatures final : public QUndoCommand
{
public:
    RemoveFeatures(EditorDocument *doc, std::set<int> regions, std::set<int> doorways,
                   QUndoCommand *parent = nullptr);
    void redo() override;
    void undo() override;

private:
    EditorDocument *m_doc;
    std::vector<std::pair<int, musb::Region>> m_regions;   ///< ascending index
    std::vector<std::pair<int, musb::Doorway>> m_doorways; ///< ascending index
};

} // namespace musb::doc
