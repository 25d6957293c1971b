#include "changeappointment.h"

#include "editordocument.h"

#include <QCoreApplication>

namespace musb::doc {

namespace {

bool same(const musb::ScheduleItem &a, const musb::ScheduleItem &b)
{
    return a.start == b.start && a.end == b.end && a.region == b.region && a.available == b.available
           && a.title == b.title && a.days == b.days && a.date == b.date;
}

} // namespace

ChangeAppointment::ChangeAppointment(EditorDocument *doc, int resident, int index,
                                     musb::ScheduleItem after, int mergeKey, QUndoCommand *parent)
    : QUndoCommand(parent)
    , m_doc(doc)
    , m_resident(resident)
    , m_index(index)
    , m_before(doc->home().residents.at(static_cast<size_t>(resident)).schedule.at(
          static_cast<size_t>(index)))
    , m_after(std::move(after))
    , m_mergeKey(mergeKey)
{
    setText(QCoreApplication::translate("musb::doc", "Change appointment %1")
                .arg(QString::fromStdString(m_after.title)));
    setObsolete(same(m_before, m_after));
}

void ChangeAppointment::redo()
{
    m_doc->setScheduleItem(m_resident, m_index, m_after);
}

void ChangeAppointment::undo()
{
    m_doc->setScheduleItem(m_resident, m_index, m_before);
}

bool ChangeAppointment::mergeWith(const QUndoCommand *other)
{
    const auto *o = static_cast<const ChangeAppointment *>(other);
    if (m_mergeKey < 0 || o->m_mergeKey != m_mergeKey || o->m_resident != m_resident
        || o->m_index != m_index)
        return false;
    m_after = o->m_after;
    setObsolete(same(m_before, m_after));
    return true;
}

} // namespace musb::doc
