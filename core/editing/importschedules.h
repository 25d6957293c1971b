#pragma once
// The undo command ImportSchedules.

#include "document/homedocument.h"

#include <QUndoCommand>

namespace musb::doc {

class EditorDocument;

/// Puts an import's result (schedules, absences, their sources, the mapping, the time zone) into
/// the document as one undo step; undo restores the document as it was.
class ImportSchedules final : public QUndoCommand
{
public:
    ImportSchedules(EditorDocument *doc, HomeDocument after, const QString &text, QUndoCommand *parent = nullptr);
    void redo() override;
    void undo() override;

private:
    EditorDocument *m_doc;
    HomeDocument m_before;
    HomeDocument m_after;
};

} // namespace musb::doc
