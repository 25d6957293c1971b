#pragma once
// The undo command SetMapUnderlay.

#include <QString>
#include <QUndoCommand>

namespace musb::doc {

class EditorDocument;

/// Sets (or clears) musb.map, the nav2 map.yaml drawn under the floor.
class SetMapUnderlay final : public QUndoCommand
{
public:
    SetMapUnderlay(EditorDocument *doc, QString path, QUndoCommand *parent = nullptr);
    void redo() override;
    void undo() override;

private:
    EditorDocument *m_doc;
    QString m_before, m_after;
};

} // namespace musb::doc
