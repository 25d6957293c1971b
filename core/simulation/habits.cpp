#include "simulation/habits.h"

#include "model/floor.h"
#include "simulation/simrandom.h"
#include "simulation/simworld.h"

#include <cmath>

namespace musb {

std::vector<Habit> drawHabits(const SimWorld &world, int resident, std::uint64_t seed)
{
    // A stream of its own per resident: the habits do not depend on the date, the run or the
    // other residents, and drawing them takes nothing from the day's streams.
    SimRandom random(mixSeed(mixSeed(seed, 0x68616269ULL), static_cast<std::uint64_t>(resident)));
    const Floor &floor = world.floor();
    const RegionIndex own = world.resident(resident).room;
    const int privateClass = own >= 0 ? floor.classOf(own) : -1;
    std::vector<RegionIndex> candidates;
    for (RegionIndex r = 0; r < floor.regionCount(); ++r)
        if (r != own && floor.classOf(r) != privateClass && (own < 0 || std::isfinite(world.distances(resident)(own, r))))
            candidates.push_back(r);
    std::vector<Habit> habits;
    if (candidates.empty())
        return habits;
    const int count = 1 + random.below(3);
    for (int i = 0; i < count; ++i) {
        Habit h;
        h.region = candidates[static_cast<size_t>(random.below(static_cast<int>(candidates.size())))];
        const Seconds start = 10 * 3600 + 300 * random.below(6 * 12 + 1); // 10:00–16:00 in 5 min
        const Seconds length = 3600 + 300 * random.below(2 * 12 + 1);      // 1–3 h
        h.window = {start, start + length};
        for (int d = 0; d < 7; ++d)
            if (random.chance(0.4))
                h.weekdays |= 1U << d;
        if (h.weekdays == 0)
            h.weekdays = 1U << random.below(7);
        habits.push_back(h);
    }
    return habits;
}

} // namespace musb
