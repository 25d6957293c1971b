#pragma once
// Which resident, region and availability a home's calendar entries mean: the mapping the user
// keeps per home (the home file's musb.calendar member), and the home's time zone.

#include "document/homedocument.h"

#include <QJsonObject>
#include <QMap>
#include <QString>
#include <QStringList>

namespace musb::calendar {

/// The per-home mapping of calendar words to the home's residents and regions.
///
/// Keys are matched without regard to case: a resident key against attendees' e-mail addresses
/// and names, categories, and whole words of the summary; a region key against LOCATION.
struct CalendarMapping final
{
    QMap<QString, QStringList> residents; ///< key → resident ids (a group: several)
    QMap<QString, QString> regions;       ///< LOCATION → region id
    QMap<QString, bool> available;        ///< category → may the resident be disturbed
    QStringList everyone;                 ///< categories or summary words that name every resident
    bool groupAvailable = true;           ///< default for an event of several residents (meals, Bingo)
    bool individualAvailable = false;     ///< default for one resident's own appointment

    /// Reads the JSON form (the musb.calendar member, or a mapping file); faults go to *errors.
    static CalendarMapping fromJson(const QJsonObject &object, QStringList *errors);
    QJsonObject toJson() const;
    friend bool operator==(const CalendarMapping &, const CalendarMapping &) = default;
};

/// The home's mapping (musb.calendar), empty if it has none; faults go to *errors.
CalendarMapping mappingOf(const doc::HomeDocument &home, QStringList *errors = nullptr);
void setMapping(doc::HomeDocument &home, const CalendarMapping &mapping);
/// Reads a mapping file: a JSON object, either the mapping itself or {"calendar": {…}}.
CalendarMapping readMappingFile(const QString &path, QStringList *errors);

/// The home's IANA time zone (musb.parameters.time_zone), or the system's when it names none.
QString timeZoneOf(const doc::HomeDocument &home);
/// Whether the home names its time zone.
bool hasTimeZone(const doc::HomeDocument &home);
void setTimeZone(doc::HomeDocument &home, const QString &ianaName);

} // namespace musb::calendar
