#pragma once
// The lifts of `musb robot-sim` (SPEC §14): cabins that answer rmf_lift_msgs requests the way a
// lift adapter does in AGV mode — one session at a time, others queued; the wait for the cabin
// drawn from an exponential with the lift's mean, as in the simulator; doors and travel at the
// lift's times; out-of-service times kept — and that carry the simulated robot between levels.
// Faults to try a client against: a lift that never comes, states that go stale, a door that
// closes before the robot is in.

#include "livesimulation.h"
#include "rosbridgemessage.h"

#include "model/home.h"
#include "simulation/simrandom.h"

#include <QString>

#include <deque>
#include <optional>
#include <utility>
#include <vector>

namespace musb {
class Floor;
}

namespace musb::robot {

/// Every lift of a home, on the simulated clock.
class SimulatedLifts final
{
public:
    enum class Fault { None, Never, Stale, Door, Map };

    SimulatedLifts(const Home &home, const Floor &floor, std::uint64_t seed, Fault fault = Fault::None);

    /// A LiftRequest received at now; false (with *error) for a lift or floor this home has not.
    bool request(const LiftRequest &request, Seconds now, QString *error = nullptr);
    /// Moves the cabins on to now, taking the robot aboard and setting it down.
    void advance(Seconds now, LiveSimulation &sim);
    /// The lifts' states, stamped; empty once the stale fault has struck.
    std::vector<LiftState> states(double stamp) const;
    /// Whether something changed since the last takeChanged() (to publish at once).
    bool takeChanged() { return std::exchange(m_changed, false); }
    Fault fault() const { return m_fault; }
    /// A lift carrying the robot (−1: none).
    int carrying() const;

private:
    enum class Phase { Idle, Coming, Open, Closing, Moving, Opening };
    struct Cabin final
    {
        int connector = -1;
        int stop = 0;          ///< the stop it is at (or left)
        int target = 0;
        Phase phase = Phase::Idle;
        Seconds until = 0;     ///< when the phase ends
        QString session;
        std::deque<std::pair<QString, int>> queue; ///< sessions waiting, with the stop they asked for
        bool robotAboard = false;
        bool doorFaulted = false;
    };

    void grant(Cabin &c, const QString &session, int stop, Seconds now);
    /// Ends the cabin's phase at its time and starts the next.
    void step(Cabin &c, LiveSimulation &sim);
    Seconds serviceResumes(const Connector &lift, Seconds t) const;
    int stopOf(const Connector &lift, const QString &floor) const;
    const Connector &lift(const Cabin &c) const { return m_home.connectors[static_cast<size_t>(c.connector)]; }

    const Home &m_home;
    const Floor &m_floor;
    SimRandom m_random;
    Fault m_fault;
    std::vector<Cabin> m_cabins;
    bool m_changed = true;
    bool m_stale = false;
};

/// "none", "never", "stale", "door", "map"; nullopt for anything else.
std::optional<SimulatedLifts::Fault> parseLiftFault(const QString &name);

} // namespace musb::robot
