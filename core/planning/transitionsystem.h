#pragma once
// The MDP of the search (Fig. 4, Eq. 13–14): states s'_k, search_k^j, drive_kl^j and their actions.

#include "planning/planner.h"
#include "model/types.h"

#include <span>
#include <vector>

namespace musb {

class Floor;

/// States and actions of Fig. 4 in flat arrays: state s'_k is index k; each state's actions are
/// contiguous (CSR), s'_k's in the order rest, search, drives (Floor::drives order) — the tie order.
class TransitionSystem final
{
public:
    enum class StateKind { Idle, Searching, Driving };

    /// s'_k (Idle), search_k^j = "j+1 search actions done" or drive_kl^j = "j+1 drive actions done".
    struct State final
    {
        StateKind kind = StateKind::Idle;
        RegionIndex region = -1; ///< k
        RegionIndex to = -1;     ///< l for drives
        int phase = 0;           ///< j
        int drive = -1;          ///< drives: index into Floor::drives(k)
    };

    /// rest_k, search_k^j or drive_kl^j with what the planner needs of it.
    struct Action final
    {
        ActionKind kind = ActionKind::Rest;
        RegionIndex from = -1;   ///< k
        RegionIndex region = -1; ///< region(α): k, or l for a drive phase ≥ T^{d,cross}
        RegionIndex to = -1;     ///< l for drives
        int phase = 0;           ///< j
        int length = 1;          ///< T^s_k, T^d_kl, 1 for rest
        int successor = -1;      ///< succ(α)
        int drive = -1;          ///< index into Floor::drives(k)
        Real attractivity = 0;   ///< δ(α): 1/A, a/A or b/A of region(α)
        bool startsSearch = false; ///< search_k^0: starts a search sequence (h of Eq. 20)
        bool entersRegion = false; ///< drive phase == T^{d,cross}: enters l
        bool barrable = true;    ///< false for drive phases before the crossing (leaving k is allowed)
        int ride = -1;           ///< the first phase of a lift ride: its index among rides(), else -1
    };

    /// A lift ride the robot may start: the drive k→l on a lift (SPEC §14).
    struct Ride final
    {
        RegionIndex from = -1;
        int drive = -1; ///< index into Floor::drives(from)
    };

    /// params gives a and b (the attractivity factors); the floor gives T^s, T^d, T^{d,cross}.
    TransitionSystem(const Floor &floor, const Parameters &params);

    int stateCount() const { return static_cast<int>(m_states.size()); }
    int actionCount() const { return static_cast<int>(m_actions.size()); }
    int regionCount() const { return m_regionCount; }
    /// s'_k.
    int idleState(RegionIndex k) const { return k; }
    const State &state(int s) const { return m_states[static_cast<size_t>(s)]; }
    const Action &action(int a) const { return m_actions[static_cast<size_t>(a)]; }
    const std::vector<Action> &actions() const { return m_actions; }
    /// The actions available in state s (indices actionBegin(s) … actionBegin(s + 1) − 1).
    int actionBegin(int s) const { return m_actionBegin[static_cast<size_t>(s)]; }
    /// actionBegin for every state and one past the last: the CSR offsets.
    const int *actionBegins() const { return m_actionBegin.data(); }
    std::span<const Action> actionsOf(int s) const;
    /// The lift rides, in the order of Action::ride; empty on a home without lifts.
    const std::vector<Ride> &rides() const { return m_rides; }

private:
    int m_regionCount = 0;
    std::vector<Ride> m_rides;
    std::vector<State> m_states;
    std::vector<Action> m_actions;
    std::vector<int> m_actionBegin;
};

/// 1 per step (rows, `steps` from start by dt) and ride (columns, TransitionSystem::rides()) where
/// that ride may not start then, its lift out of service during it; empty (0 × 0) when no lift of
/// the system is ever out of service, as on every one-level home.
Eigen::Matrix<unsigned char, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>
closedRides(const TransitionSystem &system, const Floor &floor, Seconds start, Seconds dt, int steps);

} // namespace musb
