#pragma once
// On which days a schedule item applies, in one place (ScheduleItem::appliesOn, validation's and
// the studio's overlap checks all read an item's days through it).

#include "model/home.h"

namespace musb {

/// Whether a recurring item recurs on weekday w: every day when its days are empty; a dated item
/// recurs on no weekday.
bool recursOn(const ScheduleItem &item, Weekday w);

} // namespace musb
