#include "planning/queryorder.h"

#include "planning/planner.h"

#include <algorithm>
#include <limits>
#include <tuple>

namespace musb {

std::vector<int> earliestAvailableFirst(const Precomputation &pre, std::vector<int> residents,
                                        Seconds start, Seconds deadline)
{
    // Scanned on the planner's grid, which is where availability matters to the plan.
    const Seconds dt = pre.home().params.dt;
    const Seconds never = std::numeric_limits<Seconds>::infinity();
    struct Key
    {
        Seconds first;
        Seconds spellEnd;
        int resident;
    };
    std::vector<Key> keys;
    for (int r : residents) {
        Key key{never, never, r};
        for (Seconds t = start; t < deadline; t += dt) {
            const bool available = pre.availability(r, t) > 0.5;
            if (available && key.first == never)
                key.first = t;
            else if (!available && key.first != never) {
                key.spellEnd = t;
                break;
            }
        }
        if (key.first != never && key.spellEnd == never)
            key.spellEnd = deadline;
        keys.push_back(key);
    }
    std::stable_sort(keys.begin(), keys.end(), [](const Key &a, const Key &b) {
        return std::tie(a.first, a.spellEnd, a.resident) < std::tie(b.first, b.spellEnd, b.resident);
    });
    for (size_t i = 0; i < keys.size(); ++i)
        residents[i] = keys[i].resident;
    return residents;
}

} // namespace musb
