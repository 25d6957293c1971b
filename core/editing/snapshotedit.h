#pragma once
// The base of the undo commands that set one part of the home to a new value and back again.

#include <QUndoCommand>

#include <utility>

namespace musb::doc {

class EditorDocument;

/// Holds a part of the home (an appointment, a resident, the room classes) as it was before the
/// edit and as it is after, and writes one or the other with apply(). Edits of the same id() and
/// merge key (typing in one field, one drag) merge into one undo step if they edit the same thing.
template <class Value>
class SnapshotEdit : public QUndoCommand
{
public:
    void redo() final { apply(m_after); }
    void undo() final { apply(m_before); }
    bool mergeWith(const QUndoCommand *other) final
    {
        const auto *edit = static_cast<const SnapshotEdit *>(other); // the same id(): the same class
        if (m_mergeKey < 0 || edit->m_mergeKey != m_mergeKey || !sameTarget(*edit))
            return false;
        m_after = edit->m_after;
        merged();
        return true;
    }

protected:
    /// mergeKey < 0 never merges.
    SnapshotEdit(EditorDocument *doc, const QString &text, Value before, Value after, int mergeKey,
                 QUndoCommand *parent)
        : QUndoCommand(text, parent)
        , m_doc(doc)
        , m_before(std::move(before))
        , m_after(std::move(after))
        , m_mergeKey(mergeKey)
    {}

    /// Writes value into the document.
    virtual void apply(const Value &value) = 0;
    /// Whether other (of this class, with this merge key) edits the same item as this edit.
    virtual bool sameTarget(const SnapshotEdit &) const { return true; }
    /// Called when a merge has taken the other edit's after.
    virtual void merged() {}

    EditorDocument *m_doc;
    Value m_before;
    Value m_after;

private:
    int m_mergeKey;
};

} // namespace musb::doc
