#pragma once
// Reads an iCalendar file (RFC 5545, through libical) into calendar entries in the home's time.

#include "calendarentry.h"

#include <QByteArray>
#include <QString>

namespace musb::calendar {

/// Whether bytes look like iCalendar (BEGIN:VCALENDAR first, after a BOM and blank lines).
bool looksLikeICalendar(const QByteArray &bytes);

/// Whether libical knows the IANA time zone (and so can convert into it).
bool isKnownTimeZone(const QString &ianaName);

/// The VEVENTs of an iCalendar file as entries in timeZone's local time (SPEC §4).
///
/// A daily or weekly rule without end or exceptions that has begun by window.from and keeps its
/// wall-clock time in the home becomes one entry with weekdays; every other rule is expanded into
/// one dated entry per occurrence inside the window. EXDATEs, cancelled occurrences and cancelled
/// events are left out (cancelled UIDs listed); a moved occurrence replaces its original; all-day
/// events become absences. fileName only labels the problems.
ReadResult readICalendar(const QByteArray &bytes, const QString &fileName, const QString &timeZone,
                         const ImportWindow &window);

} // namespace musb::calendar
