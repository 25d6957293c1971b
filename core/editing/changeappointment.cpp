#include "editing/changeappointment.h"

#include "editing/editordocument.h"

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
    : SnapshotEdit(doc, {},
                   doc->home().residents.at(static_cast<size_t>(resident)).schedule.at(static_cast<size_t>(index)),
                   std::move(after), mergeKey, parent)
    , m_resident(resident)
    , m_index(index)
{
    setText(QCoreApplication::translate("musb::doc", "Change appointment %1")
                .arg(QString::fromStdString(m_after.title)));
    setObsolete(same(m_before, m_after));
}

void ChangeAppointment::apply(const musb::ScheduleItem &item)
{
    m_doc->setScheduleItem(m_resident, m_index, item);
}

bool ChangeAppointment::sameTarget(const SnapshotEdit &other) const
{
    const auto &o = static_cast<const ChangeAppointment &>(other);
    return o.m_resident == m_resident && o.m_index == m_index;
}

void ChangeAppointment::merged()
{
    setObsolete(same(m_before, m_after));
}

} // namespace musb::doc
