#pragma once
// Whether a schedule item would overlap another item of the same resident on some date (SPEC §4).

#include "model/home.h"

#include <QString>

#include <optional>

namespace musb::doc {

/// The reason candidate cannot join resident's schedule (it overlaps an item that applies on a
/// common date, or its times are not start < end inside the day), or nullopt when it can.
/// ignoreIndex is the item being changed (−1 for a new item).
std::optional<QString> scheduleConflict(const musb::Resident &resident,
                                        const musb::ScheduleItem &candidate, int ignoreIndex = -1);

/// "daily", "Mon, Thu" or "2026-03-01": when an item recurs, for lists and messages.
QString recurrenceText(const musb::ScheduleItem &item);

} // namespace musb::doc
