#pragma once
// The simulated residents of SPEC §7 as one part: their warm-up before t0, their ticks, and what
// the robot's sensor sees of them. Simulator::run and the live robot of `musb robot-sim` both use
// it, so both follow one rule.

#include "simulation/residentagent.h"

#include <functional>
#include "model/types.h"

#include <cstdint>
#include <vector>

namespace musb {

class SimWorld;

/// A resident in the robot's view at one tick.
struct SimSighting final
{
    int resident = -1;
    RegionIndex region = -1;
    bool fresh = false;    ///< a new sighting (first seen, or seen in another region); else the running one goes on
    bool available = true; ///< at this tick
};

/// Every resident of the home living the day, each on its own random stream.
class SimResidents final
{
public:
    SimResidents(const SimWorld &world, const ResidentBehaviour &behaviour, std::uint64_t seed);

    /// Places everyone as at `warmup` before t and lives the day up to t, in ticks counted from
    /// that start (not summed, so that t is met exactly).
    void warmUp(Seconds t, Seconds warmup, Seconds tick);
    /// The same, calling seen(i) as the warm-up reaches stops[i] (sorted): what someone who looks
    /// then would see (SPEC §15's staff sightings).
    void warmUp(Seconds t, Seconds warmup, Seconds tick, const std::vector<Seconds> &stops,
                const std::function<void(size_t)> &seen);
    /// Advances the present residents from t to t + dt.
    void update(Seconds t, Seconds dt);

    /// The residents a robot at p on `level` sees at t, by index: within the sensing range, in
    /// line of sight inside that level's floor, never in a lift or on the stairs (level −1: the
    /// robot rides and sees nobody). A sighting lasts while its resident stays in view in one
    /// region; out of view, it ends. The list is valid until the next call.
    const std::vector<SimSighting> &sense(const Point &p, Seconds t, int level = 0);

    /// Whom the robot looks for; residents found before stay found.
    void setQueried(const std::vector<int> &residents);
    bool queried(int r) const { return m_queried[static_cast<size_t>(r)]; }
    /// Whether she is in the home today (not away all day).
    bool present(int r) const { return m_present[static_cast<size_t>(r)]; }
    bool found(int r) const { return m_found[static_cast<size_t>(r)]; }
    /// SPEC §7: a queried resident not found yet who is seen available is found now. Returns whether.
    bool find(const SimSighting &s);

    int count() const { return static_cast<int>(m_agents.size()); }
    const ResidentAgent &agent(int r) const { return m_agents[static_cast<size_t>(r)]; }

private:
    const SimWorld *m_world;
    std::vector<ResidentAgent> m_agents;
    std::vector<bool> m_present;         ///< per resident: not absent that day
    std::vector<RegionIndex> m_sighting; ///< per resident: the region of the running sighting, or −1
    std::vector<bool> m_queried;
    std::vector<bool> m_found;
    std::vector<SimSighting> m_inView;
};

} // namespace musb
