#include "changeresident.h"

#include "editordocument.h"

#include <algorithm>

namespace musb::doc {

ChangeResident::ChangeResident(EditorDocument *doc, const QString &text, int index,
                               musb::Resident after, int mergeKey, QUndoCommand *parent)
    : QUndoCommand(text, parent)
    , m_doc(doc)
    , m_index(index)
    , m_before(doc->home().residents.at(static_cast<size_t>(index)))
    , m_after(std::move(after))
    , m_mergeKey(mergeKey)
{
    // The schedule is the appointment commands' business: keep whatever it is now.
    m_after.schedule = m_before.schedule;
    // A field left again without a change (Return, then focus out) records nothing.
    auto sameAbsences = [](const std::vector<musb::Absence> &a, const std::vector<musb::Absence> &b) {
        return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](const musb::Absence &x, const musb::Absence &y) {
            return x.from == y.from && x.to == y.to && x.reason == y.reason;
        });
    };
    setObsolete(m_before.id == m_after.id && m_before.name == m_after.name && m_before.room == m_after.room
                && m_before.speed == m_after.speed && sameAbsences(m_before.absent, m_after.absent));
}

void ChangeResident::redo()
{
    musb::Resident r = m_after;
    r.schedule = m_doc->home().residents.at(static_cast<size_t>(m_index)).schedule;
    m_doc->setResident(m_index, std::move(r));
}

void ChangeResident::undo()
{
    musb::Resident r = m_before;
    r.schedule = m_doc->home().residents.at(static_cast<size_t>(m_index)).schedule;
    m_doc->setResident(m_index, std::move(r));
}

bool ChangeResident::mergeWith(const QUndoCommand *other)
{
    const auto *o = static_cast<const ChangeResident *>(other);
    if (m_mergeKey < 0 || o->m_mergeKey != m_mergeKey || o->m_index != m_index)
        return false;
    m_after = o->m_after;
    return true;
}

} // namespace musb::doc
