#pragma once
// The undo command SetMapUnderlay.

#include "document/mapunderlay.h"

#include <QString>
#include <QUndoCommand>

#include <optional>

namespace musb::doc {

class EditorDocument;

/// Sets (or clears) musb.map, the nav2 map.yaml drawn under the floor, with the map's bytes
/// (which a database home stores with it: the next save replaces the stored copy).
class SetMapUnderlay final : public QUndoCommand
{
public:
    SetMapUnderlay(EditorDocument *doc, QString path, std::optional<MapUnderlay> map = std::nullopt,
                   QUndoCommand *parent = nullptr);
    void redo() override;
    void undo() override;

private:
    EditorDocument *m_doc;
    QString m_before, m_after;
    std::optional<MapUnderlay> m_mapBefore, m_mapAfter;
};

} // namespace musb::doc
