#pragma once
// Residents' daily schedules as the paper's experiments use them (§3, SPEC §7): three meals, one
// 1-hour activity and 2–4 appointments during which a resident must not be disturbed.

#include "model/home.h"

#include <cstdint>
#include <vector>

namespace musb {

struct ScheduleGeneratorOptions final
{
    std::uint64_t seed = 1;
    /// Residents to create when the home has none: one per private room (ids r01…, names drawn
    /// from a list); a home with residents keeps them (ids, names, rooms, absences).
    bool createResidents = true;
};

/// Draws every resident's daily schedule from (seed, home). Regions are found by class (dining,
/// common, garden, shower, nurse, visit; by id or name), with fallbacks (a common room for a
/// missing dining hall, the own room for a missing shower or nurse station, …), so that any home
/// with a private class works. Meals 08–09, 12–13, 18–19 (available); one 1-hour activity
/// (available) in the free part of 09:00–21:00; 2–4 appointments of 20–90 min (unavailable)
/// inside 07:00–21:30; nothing overlaps, with 10 minutes to walk between non-meal items.
/// Deterministic on every platform (its own integer sampling over std::mt19937_64).
std::vector<Resident> generateSchedules(const Home &home, const ScheduleGeneratorOptions &options = {});

} // namespace musb
