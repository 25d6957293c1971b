#pragma once
// A world with habits (SPEC §15): people keep habits a schedule does not say — Tuesday
// afternoons in the chapel, the garden after lunch. Each resident has 1–3, drawn from the world's
// seed alone, so that they are the same every day and every run: what a robot that searches
// day after day can learn, and a planner that forgets each night cannot.

#include "model/date.h"
#include "model/home.h"
#include "model/types.h"

#include <cstdint>
#include <vector>

namespace musb {

class SimWorld;

/// In spare time inside the window, on one of the weekdays, the resident goes to the region with
/// the world's habit strength.
struct Habit final
{
    RegionIndex region = -1;
    TimeWindow window;
    unsigned weekdays = 0; ///< bit d: Weekday d (0 = Monday)

    bool on(Weekday day) const { return (weekdays >> static_cast<unsigned>(day)) & 1U; }
    bool activeAt(Weekday day, Seconds t) const { return on(day) && window.contains(t); }
};

/// The resident's habits in world: 1–3, each a region she may reach that is neither her room
/// nor another's private room, a window of 1–3 h starting between 10:00 and 16:00, and each
/// weekday with probability 0.4 (at least one). The same seed, the same habits.
std::vector<Habit> drawHabits(const SimWorld &world, int resident, std::uint64_t seed);

} // namespace musb
