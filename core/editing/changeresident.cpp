#include "editing/changeresident.h"

#include "editing/editordocument.h"

#include <algorithm>

namespace musb::doc {

ChangeResident::ChangeResident(EditorDocument *doc, const QString &text, int index,
                               musb::Resident after, int mergeKey, QUndoCommand *parent)
    : SnapshotEdit(doc, text, doc->home().residents.at(static_cast<size_t>(index)), std::move(after),
                   mergeKey, parent)
    , m_index(index)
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
                && m_before.speed == m_after.speed
                && m_before.stairs == m_after.stairs && sameAbsences(m_before.absent, m_after.absent));
}

void ChangeResident::apply(const musb::Resident &resident)
{
    musb::Resident r = resident;
    r.schedule = m_doc->home().residents.at(static_cast<size_t>(m_index)).schedule;
    m_doc->setResident(m_index, std::move(r));
}

bool ChangeResident::sameTarget(const SnapshotEdit &other) const
{
    return static_cast<const ChangeResident &>(other).m_index == m_index;
}

} // namespace musb::doc
