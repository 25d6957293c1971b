#pragma once
// musb-belief (SPEC §13), this project's planner: a belief per queried resident over the regions —
// the paper's L(p, R, t) (Eq. 12) corrected by what the robot itself has seen (negative information
// from searches and passes, a dwell after sightings, relaxation back to L) — and a plan over
// macro-actions "go to R, search it" that maximises Σ_p π_p β_p P(p found by the deadline),
// discounted by γ per Δt. Method: rollouts of the search-theory index policy (below).

#include "model/home.h"
#include "model/types.h"

#include <memory>
#include <vector>

namespace musb {

class Precomputation;
struct Plan;
struct Query;

/// What the robot's own looks taught it (negative information): per region, the share of every
/// wanted resident's probability that its looks there removed, relaxing back to the prior with τ.
class LookMemory final
{
public:
    LookMemory() = default;
    LookMemory(int regions, Seconds tau);

    /// A pass on the way is independent of the looks before it; a sweep (a search) covers the
    /// ground of every earlier look at the room again and misses what they missed.
    enum class Look { Pass, Sweep };

    /// A look at r ending at t that found nobody still wanted; strength = q · coverage.
    void look(RegionIndex r, Seconds t, Real strength, Look kind = Look::Pass);
    /// The share of what is left in r at t that a look of this kind and strength would find:
    /// strength for a pass, for a sweep only what came back since (max(0, s − d)/(1 − d), d the
    /// deficit left at t).
    Real fresh(RegionIndex r, Seconds t, Real strength, Look kind) const;
    /// The prior's multiplier in r at t: 1 − d_r·e^(−(t − t_r)/τ), 1 for a region never looked at.
    Real factor(RegionIndex r, Seconds t) const;
    /// When r was last looked at (−∞ if never).
    Seconds lastLook(RegionIndex r) const { return m_time[static_cast<size_t>(r)]; }
    /// The regions looked at, in the order first looked at.
    const std::vector<RegionIndex> &looked() const { return m_looked; }
    Seconds tau() const { return m_tau; }

private:
    Seconds m_tau = 600;
    std::vector<Real> m_deficit;
    std::vector<Seconds> m_time;
    std::vector<RegionIndex> m_looked;
};

/// One macro-action of a belief plan: drive to region (along route) and search it, or wait.
struct BeliefStep final
{
    enum class Kind { Search, Wait };
    Kind kind = Kind::Search;
    RegionIndex region = -1;
    std::vector<RegionIndex> route; ///< from the step's start region to region, both included
    Seconds start = 0;              ///< when the drive (or the wait) begins
    Seconds arrive = 0;             ///< search start
    Seconds end = 0;                ///< search end (cut at the deadline)
    Real gain = 0;                  ///< Σ_p w_p β_p P(p found on this step, passes included)
    /// A wait: the robot waits in the region before the last (outside her door, not to disturb)
    /// so as to enter region at arrive — when an appointment not to be disturbed ends, to meet the
    /// resident there as she leaves, or just before one begins, to meet her as she arrives for it.
    bool waits = false;
    /// After this step: Σ_p S_p · (p's largest weight from now to the deadline), what is still to
    /// be found, S_p the chance that p is still unfound.
    Real unfound = 0;
};

/// A plan of macro-actions up to the deadline (the first is executed, then the robot replans).
struct BeliefPlan final
{
    std::vector<BeliefStep> steps;
    Real value = 0;
    Real unfound = 0; ///< BeliefStep::unfound before the first step
    double ms = 0;
};

/// The belief model and its planner over one Precomputation. Reusable across queries (it keeps the
/// priors it computed); not thread-safe per instance.
class BeliefPlanner final
{
public:
    /// With the home's search_detect_prob (q) and dwell_minutes (τ), SPEC §13.
    explicit BeliefPlanner(const Precomputation &pre);
    ~BeliefPlanner();
    BeliefPlanner(const BeliefPlanner &) = delete;
    BeliefPlanner &operator=(const BeliefPlanner &) = delete;

    /// The macro plan for residents (home indices, query order, none found yet) from region
    /// `from` at `start`, knowing the day's detections `seen` and the robot's looks: its first
    /// step decided by rollouts, followed by the best rollout's steps (up to the deadline if
    /// wholeWindow, else as far as the rollout looked).
    BeliefPlan plan(const std::vector<int> &residents, Seconds start, Seconds deadline, RegionIndex from,
                    const std::vector<Detection> &seen, const LookMemory &looks, bool wholeWindow = false);
    /// The whole Plan of SPEC §10 for a query (checked as Planner::plan checks it), knowing the
    /// robot's looks so far (none if null): per-step actions, visits, waypoints, and as heatmap
    /// Σ_p π_p β_p b_p(R, t).
    void plan(const Query &query, Plan &result, const LookMemory *looks = nullptr);

    /// b_p(·, t) of resident (a home index) given the day's detections and the looks (SPEC §13).
    Vector belief(int resident, Seconds t, const std::vector<Detection> &seen, const LookMemory &looks);

    /// An empty LookMemory for this floor and the home's dwell time τ.
    LookMemory noLooks() const;
    /// q = search_detect_prob.
    Real detectProbability() const;
    /// The share of k's area within sensing range of the drive k→l's leg inside k (fromSide) or
    /// of l's area within range of its leg inside l.
    Real passCoverage(RegionIndex k, RegionIndex l, bool fromSide) const;
    /// The drive time in seconds from rep(a) to rep(b) along the shortest robot route.
    Seconds travelTime(RegionIndex a, RegionIndex b) const;
    /// The search time of region r in seconds, as the planner takes it: the sweep of r
    /// (RoomSweep) from rep(r).
    Seconds searchTime(RegionIndex r) const;
    /// The sweep of r from the point `from` (inside r), in seconds at the robot's speed.
    Seconds sweepTime(RegionIndex r, const Point &from) const;
    /// Records on looks what a drive along route (regions, both ends included) saw at time t: the
    /// pass of every region on it, the last one's arrival leg unless the drive stopped at its
    /// door (to sweep the room from there).
    void recordPasses(const std::vector<RegionIndex> &route, Seconds t, LookMemory &looks, bool arrivalLeg = true) const;
    /// Records on looks a search of r begun at start and `length` long that ended at end (cut
    /// short before start + length: that share of it, times q) without finding anyone wanted.
    void recordSearch(RegionIndex r, Seconds start, Seconds length, Seconds end, LookMemory &looks) const;
    /// Records on looks what the robot carried out of plan (any planner's) up to `until` on the
    /// plan's clock: the pass of every region its route entered (without the arrival leg in a
    /// room it searched: the robot stops at the door), every search begun, one cut short counting
    /// its share. How the robot link keeps its looks across replans.
    void recordPlan(const Plan &plan, Seconds until, LookMemory &looks) const;

private:
    struct Impl;
    std::unique_ptr<Impl> m;
};

} // namespace musb
