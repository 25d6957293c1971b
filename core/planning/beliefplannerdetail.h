#pragma once
// BeliefPlanner's inside, shared by its two sources: its state (Impl) and the constants both use.

#include "planning/beliefplanner.h"
#include "planning/lastknownlocation.h"
#include "planning/priorityfunction.h"
#include "planning/robotnavigator.h"
#include "planning/roomsweep.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <vector>

// beliefplanner.cpp builds the planner's tables and the priors and turns a macro plan into a Plan;
// beliefrollout.cpp holds the rollouts: the belief at a step, the choices of searches and waits,
// applying one.

namespace musb {

class Floor;

namespace detail {

constexpr Seconds kGrid = 30;           ///< the belief's time grid (the schedule analyzer's)
constexpr int kRolloutSteps = 30;       ///< macro-actions per rollout at most
constexpr Seconds kWait = 60;           ///< when no search is worth anything now

inline long slotOf(Seconds t)
{
    return static_cast<long>(std::floor(t / kGrid + 1e-9));
}

} // namespace detail

struct BeliefPlanner::Impl
{
    /// One resident's prior L(p, ·, t) on the grid, for one set of sightings.
    struct Prior final
    {
        bool valid = false;
        std::vector<LastKnownLocation::Sighting> sightings;
        long first = 0;
        Matrix rows; ///< slots × regions
    };

    /// A wanted resident during one plan.
    struct Target final
    {
        int resident = -1;
        const Prior *prior = nullptr;
        /// Per slot from the plan's first: w_p · P(p available), P = 1 − p_a in an appointment
        /// she is not to be disturbed in (she skips it with that chance, SPEC §7).
        std::vector<Real> weight;
        /// Per slot: where p is if she is available — L(p, ·, t), or while such an appointment
        /// lasts, where its skipping leaves her (one of skipRows).
        std::vector<const Real *> rows;
        /// L_env without the appointment's region, per region of such an appointment in the
        /// window: the robot looks for her elsewhere and does not disturb her there.
        std::deque<std::pair<RegionIndex, RowVector>> skipRows; ///< a deque: rows points into it
        std::vector<Real> later;  ///< per slot: the largest weight from that slot to the deadline
        RegionIndex dwellRegion = -1;
        Seconds dwellTime = 0;
        Seconds dwellEnd = 0;
        /// The first time in the window when p becomes available (an appointment ends), and the
        /// region p is most likely in just before; −1: none.
        Seconds rise = -1;
        RegionIndex riseRegion = -1;
        Seconds held = -1; ///< the belief's time for a wait: the grid slot before the rise
        /// Per region looked at before the plan: where p was then if available (as rows), at
        /// that look's time.
        std::vector<Real> before;
        /// The first time in the window when p becomes unavailable (an appointment not to be
        /// disturbed begins), and its region, where she arrives a little early; −1: none.
        Seconds fall = -1;
        RegionIndex fallRegion = -1;
    };

    /// Per target, what one greedy step needs at its time: the normaliser and the dwell.
    struct Snapshot final
    {
        Real norm = 1;      ///< Σ_R prior·factor
        Real dwellMass = 0; ///< b_p(R_d) lifted to this, if above the corrected prior
        Real others = 1;    ///< the other regions' scale when lifted
    };

    /// A rollout's state.
    struct State final
    {
        RegionIndex at = -1;
        Seconds time = 0;
        std::vector<Real> unfound; ///< S_p
        LookMemory looks;
        Real value = 0;
        std::vector<BeliefStep> steps;
    };

    struct Choice final
    {
        RegionIndex region = -1;
        Seconds arrive = 0;
        Seconds end = 0;
        Real share = 1; ///< of the search done by the deadline
        Real index = 0;
        int waitFor = -1; ///< the target the robot waits for in region, or −1
        bool held = false; ///< waits for waitFor's appointment to end (her belief: Target::held)
    };

    explicit Impl(const Precomputation &p);

    void buildTravel();
    void buildCoverage();
    const Prior &prior(int resident, const std::vector<Detection> &seen, long first, long last);
    /// The plan's targets from start to deadline; their priors reach back to the oldest of looks
    /// that still counts (lookFactor compares with the prior at a look's time).
    void prepare(const std::vector<int> &residents, Seconds start, Seconds deadline,
                 const std::vector<Detection> &seen, const LookMemory &looks);
    const Real *priorRow(const Target &t, Seconds time) const;
    /// Target::rows at time's slot.
    const Real *availableRow(const Target &t, Seconds time) const
    {
        return t.rows[static_cast<size_t>(std::clamp(detail::slotOf(time) - firstSlot, 0L, slotCount - 1))];
    }
    const Real *skipRow(Target &t, RegionIndex appointment) const;
    Real weight(const Target &t, Seconds time) const;
    void snapshot(const State &s, Seconds t);
    /// b_p(r, t) where p is if available; waitedFor: the wait for her appointment's end, so
    /// where the schedule holds her just before it (Target::held), whatever t.
    Real belief(size_t target, RegionIndex r, Seconds t, Real factor, Seconds lookTime, bool waitedFor = false) const;
    /// The looks' factor for one resident: a look at r at lookTime removed the mass she had there
    /// then, so where the schedule brings more of her to r since (she goes to an appointment), the
    /// new mass is not lowered by it.
    Real lookFactor(const Target &t, RegionIndex r, Real factor, Seconds lookTime, const Real *row) const
    {
        if (factor >= 1)
            return factor;
        const Real then = lookTime < planStart ? t.before[static_cast<size_t>(r)] : availableRow(t, lookTime)[r];
        return row[r] > then ? 1 - (1 - factor) * then / row[r] : factor;
    }
    /// lookFactor at the step under evaluation (factorNow, lookNow).
    Real lookFactorNow(const Target &t, RegionIndex r, const Real *row) const
    {
        const auto i = static_cast<size_t>(r);
        return lookFactor(t, r, factorNow[i], lookNow[i], row);
    }
    /// The sweep of r from `from`, in seconds at the robot's speed.
    Seconds sweepTime(RegionIndex r, const Point &from) const
    {
        return RoomSweep::length(sweeper.route(r, from)) / params.robotSpeed;
    }
    bool searchWindow(Choice &c, Seconds entered) const;
    void offer(Choice &c, Real gain, const State &s, Real discountNow, std::vector<Choice> &out) const;
    void choices(const State &s, std::vector<Choice> &out);
    void waitChoices(const State &s, Real discountNow, std::vector<Choice> &out) const;
    void apply(State &s, const Choice &c);
    void wait(State &s, Seconds until) const;
    Real unfound(const State &s) const;
    void rollout(State &s, Seconds until, int steps = detail::kRolloutSteps);
    void expand(const BeliefPlan &macro, Plan &plan) const;
    void fillHeatmap(Plan &plan);
    std::vector<RegionIndex> route(RegionIndex a, RegionIndex b) const;
    Real passCoverage(RegionIndex k, RegionIndex l, bool fromSide) const;
    Real discount(Seconds t) const { return std::exp(logGammaPerSecond * (t - planStart)); }
    /// γ^(Δ/Δt) for Δ ≥ 0, from a table by whole seconds (the hot loop's exp).
    Real discountAfter(Seconds delta) const
    {
        const auto i = static_cast<size_t>(std::max(0.0, delta) + 0.5);
        return i < discountTable.size() ? discountTable[i] : std::exp(logGammaPerSecond * delta);
    }

    const Precomputation &pre;
    const Floor &floor;
    const Parameters &params;
    RobotNavigator navigator;
    RoomSweep sweeper; ///< the sweeps' lanes, computed once per room
    int regions = 0;
    Real q = 0.9;
    Seconds tau = 600;
    Matrix travel;    ///< seconds, rep to rep
    IntMatrix next;   ///< first hop of the shortest robot route, −1 if none
    /// The same routes as the Plan of SPEC §10 drives them: every hop in whole steps of Δt.
    Matrix travelSteps;
    /// The search of r: its sweep from rep(r). The robot sweeps from the door it enters by,
    /// without the leg door→rep(r), so this errs long by a few seconds; timing the search from
    /// the door exactly found no more (docs/planner.md, "musb-belief").
    std::vector<Seconds> searchSeconds;
    std::vector<int> searchStepCount; ///< the same in whole steps of Δt, as the Plan runs it
    /// The whole-window Plan is timed as its steps run (a hop and a search take whole steps, and
    /// the robot link holds the Plan's clock), so that each search falls in the Plan when the
    /// planner meant it: timed in free seconds, the planner ran minutes ahead of its own Plan and
    /// put searches into appointments that had begun in the meantime. A strategy, executing one
    /// step at a time on the simulated robot, is timed in seconds. Set by every plan().
    bool stepTimed = false;
    Seconds driveTime(RegionIndex a, RegionIndex b) const { return stepTimed ? travelSteps(a, b) : travel(a, b); }
    Seconds searchLength(RegionIndex r) const
    {
        const size_t i = static_cast<size_t>(r);
        return stepTimed ? searchStepCount[i] * params.dt : searchSeconds[i];
    }
    /// Per region k and drive (Floor::drives(k) order): the share of k seen on its leg in k, and
    /// of the target's area on its leg there.
    std::vector<std::vector<std::pair<Real, Real>>> coverage;
    std::vector<Prior> priors; ///< per home resident
    PriorityFunction priority;
    PriorityFunction stepPriority; ///< the Plan's π on the planner's steps
    Matrix availability, pi;

    // The plan under way.
    Seconds planStart = 0;
    Seconds planDeadline = 0;
    long firstSlot = 0;
    std::vector<Target> targets;
    std::vector<Snapshot> snap;
    std::vector<Choice> scratch;
    std::vector<Real> factorNow;   ///< per region, at the step under evaluation
    std::vector<Seconds> lookNow;  ///< per region, its last look, for the step under evaluation
    std::vector<bool> restricted;  ///< per region: robot_allowed false or quiet windows
    Real logGammaPerSecond = 0;
    std::vector<Real> discountTable; ///< γ^(k/Δt), k = 0…kRolloutHorizon seconds
    long slotCount = 1;
};

} // namespace musb
