#pragma once
// What a calendar file says before it is matched to the home: one entry per appointment or
// absence (a rule kept as weekdays, or one occurrence), and the problems found while reading.

#include "model/date.h"
#include "model/types.h"

#include <QString>
#include <QStringList>

#include <optional>
#include <vector>

namespace musb::calendar {

/// The dates an import covers: single events and expanded rules outside it are left out.
struct ImportWindow final
{
    Date from;      ///< first day
    int days = 56;  ///< how many days, from included

    Date last() const { return Date::fromDaysSinceEpoch(from.daysSinceEpoch() + days - 1); }
    bool contains(const Date &d) const { return !(d < from) && !(last() < d); }
};

/// One appointment or absence read from a file, in the home's local time.
struct CalendarEntry final
{
    enum class Kind { Appointment, Absence };
    Kind kind = Kind::Appointment;
    QString uid;
    QString summary;
    QString location;           ///< LOCATION, or the CSV's room
    QStringList emails;         ///< attendees' and the organiser's addresses (lower case)
    QStringList names;          ///< attendees' common names
    QStringList categories;
    QStringList residents;      ///< named explicitly (X-MUSB-RESIDENT, the CSV's column): ids or names
    QString region;             ///< X-MUSB-REGION: a region id
    std::optional<bool> available; ///< X-MUSB-AVAILABLE, TRANSP, the CSV's column

    // An appointment: start < end inside the day, daily, on weekdays, or on one date.
    Seconds start = 0;
    Seconds end = 0;
    std::vector<Weekday> days;
    std::optional<Date> date;
    // An absence: dates inclusive.
    Date from;
    Date to;

    /// The date or the weekdays, for messages ("2026-03-02", "mon thu", "daily").
    QString when() const;
};

/// Something wrong with one entry of a file (or the whole file), as the import lists it.
struct Problem final
{
    enum class Severity { Error, Warning };
    Severity severity = Severity::Error;
    QString file;
    QString uid;
    QString summary;
    QString date;    ///< the occurrence's date, the weekdays, or empty for the whole file
    QString message;

    bool isError() const { return severity == Severity::Error; }
    /// "FILE: “SUMMARY” on DATE (UID …): message" — the one line the command prints.
    QString text() const;
};

/// What reading one file gives.
struct ReadResult final
{
    std::vector<CalendarEntry> entries;
    std::vector<Problem> problems;
    QStringList cancelled;  ///< UIDs of cancelled events: their items are removed
    int outsideWindow = 0;  ///< occurrences left out because they fall outside the window
    QStringList zones;      ///< the time zones the file's times are given in (TZID), each once
};

} // namespace musb::calendar
