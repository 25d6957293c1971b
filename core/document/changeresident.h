#pragma once
// The undo command ChangeResident.

#include "planner/home.h"

#include <QUndoCommand>

namespace musb::doc {

class EditorDocument;

/// Changes a resident's id, name, speed, private room or absences; the schedule goes through
/// the appointment commands. Edits with one merge key (typing in one field) merge.
class ChangeResident final : public QUndoCommand
{
public:
    ChangeResident(EditorDocument *doc, const QString &text, int index, musb::Resident after,
                   int mergeKey = -1, QUndoCommand *parent = nullptr);
    void redo() override;
    void undo() override;
    int id() const override { return 20; }
    bool mergeWith(const QUndoCommand *other) override;

private:
    EditorDocument *m_doc;
    int m_index;
    musb::Resident m_before, m_after;
    int m_mergeKey;
};

} // namespace musb::doc
