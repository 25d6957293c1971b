#pragma once
// Writes a home's schedules as iCalendar (RFC 5545, through libical), so that staff see the
// robot's view of the day in their own calendar and the file reads back without a mapping.

#include "document/homedocument.h"
#include "model/date.h"

#include <QByteArray>
#include <QString>

namespace musb::calendar {

struct ExportOptions final
{
    QString resident;  ///< one resident's id; empty: everyone
    Date anchor;       ///< rules start on the last matching day on or before it (use: today)
};

/// One VEVENT per schedule item (daily and weekday items as RRULEs, dated items once) and per
/// absence (all-day), each with X-MUSB-RESIDENT, X-MUSB-REGION and X-MUSB-AVAILABLE, in the
/// home's time zone (with its VTIMEZONE). Empty when the home's time zone is unknown.
QByteArray writeICalendar(const doc::HomeDocument &home, const ExportOptions &options);

} // namespace musb::calendar
