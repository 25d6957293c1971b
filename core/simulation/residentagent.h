#pragma once
// One simulated resident living the day (SPEC §7, paper §3): appointments kept or skipped with
// p_miss, spare time spent in rooms chosen at random times, walking along the doorway graph.

#include "simulation/habits.h"
#include "planning/pathfollower.h"
#include "simulation/simrandom.h"
#include "model/types.h"

#include <optional>
#include <vector>

namespace musb {

class SimWorld;

/// How simulated residents behave; the defaults are this project's reading of the paper.
struct ResidentBehaviour final
{
    Real pMiss = 0.1;              ///< skip each scheduled item with this probability
    Seconds spareDwellMean = 1200; ///< mean of the exponential time before the next spare-time walk
    Seconds appointmentLead = 60;  ///< arrive this early for an appointment
    /// Spare-time destinations uniform over all regions instead of weighted like L_env's classes.
    bool uniformSpareTime = false;
    /// SPEC §15 `--world habits`: each resident keeps habits drawn from habitSeed; inside one's
    /// window (and weekday) a spare-time choice is its region with habitStrength. Off: §7 exactly.
    bool habits = false;
    Real habitStrength = 0.7;
    std::uint64_t habitSeed = 1;
};

/// A resident's state and movement; update() advances it by one tick.
class ResidentAgent final
{
public:
    ResidentAgent(const SimWorld &world, int resident, const ResidentBehaviour &behaviour,
                  std::uint64_t seed);

    /// Places the resident as at time t: at the appointment under way or in a spare-time room.
    void start(Seconds t);
    /// Advances from t to t + dt.
    void update(Seconds t, Seconds dt);

    int index() const { return m_resident; }
    const Point &position() const { return m_position; }
    RegionIndex region() const { return m_region; }
    bool walking() const { return m_walking; }
    /// In a lift cabin or on the stairs: seen by nobody (SPEC §14).
    bool inTransit() const { return m_walking && m_walk.inTransit(); }
    /// False while the resident keeps an appointment with available: false (β_p = 0 and attended).
    bool available(Seconds t) const;
    /// Whether the resident skips the i-th appointment of the day.
    bool skips(size_t appointment) const { return m_skip[appointment]; }
    /// The appointment the resident keeps or heads for at t, if any.
    std::optional<size_t> agenda(Seconds t) const;

private:
    RegionIndex drawSpareRegion(Seconds t);
    void goTo(RegionIndex target, Seconds t);
    void settle(RegionIndex r);

    const SimWorld &m_world;
    int m_resident;
    ResidentBehaviour m_behaviour;
    SimRandom m_random;
    std::vector<bool> m_skip;
    std::vector<Habit> m_habits; ///< today's (their weekday the date's); empty in the paper's world

    Point m_position;
    RegionIndex m_region = -1;
    bool m_walking = false;
    PathFollower m_walk;
    std::optional<size_t> m_heading;  ///< the appointment being kept, if any
    /// The appointments before this one had ended by m_endedBy (update()'s time, which only
    /// grows): agenda() for a later time need not look at them again.
    size_t m_ended = 0;
    Seconds m_endedBy = 0;
    Seconds m_nextSpareChoice = 0;
};

} // namespace musb
