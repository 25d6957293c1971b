#pragma once
// Schedules as a spreadsheet (CSV): the columns a coordinator would use, read and written.
//
// Columns (any order, header names without regard to case; comma, semicolon or tab separated):
//   resident  id or name                      title     the appointment (or the absence's reason)
//   room      region id or name (empty: the resident's own room)
//   start, end  HH:MM (both empty: an absence from `date` to `until`)
//   weekdays  "mon thu" (empty: daily)        date      YYYY-MM-DD (that day only)
//   until     last day of an absence          available yes/no (empty: the mapping's default)
//   uid       kept for re-import (empty: made from the row's contents)

#include "calendarentry.h"
#include "document/homedocument.h"

#include <QByteArray>
#include <QString>

namespace musb::calendar {

/// Whether a file name says CSV (.csv, .tsv, .txt).
bool isCsvFileName(const QString &fileName);
/// The rows of a CSV schedule as entries; fileName only labels the problems.
ReadResult readCsv(const QByteArray &bytes, const QString &fileName, const ImportWindow &window);
/// One row per schedule item and absence, of one resident (by id) or of everyone (empty).
QByteArray writeCsv(const doc::HomeDocument &home, const QString &resident = {});
/// The header and two example rows to start a spreadsheet from.
QByteArray csvTemplate();

} // namespace musb::calendar
