#pragma once
// The M-USB planner's facade: pre-computation per (home, date), then one plan per query
// (Eq. 1–20, Algorithms 1–2). Everything that does not depend on the query lives in Precomputation.

#include "model/floor.h"
#include "model/home.h"
#include "model/issue.h"
#include "model/types.h"

#include <memory>
#include <optional>
#include <vector>

namespace musb {

class LearnedBehaviour;
class ScheduleAnalyzer;
class EnvironmentPrior;
class MotionModel;
class PriorityFunction;

/// One of a ResidentLikelihood's distributions, as `musb inspect --component` and the studio's
/// heatmap choose it.
enum class LikelihoodComponent { Schedule, LastKnown, Learned, Environment, Combined };

/// The likelihoods of one resident at one time, with the weights of Eq. 11.
struct ResidentLikelihood final
{
    Vector schedule;     ///< L_s (Eq. 3)
    Vector lastKnown;    ///< L_lkr (Eq. 4)
    Vector learned;      ///< L_l (Eq. 5–6)
    Vector environment;  ///< L_env (Eq. 7–9)
    Vector combined;     ///< L (Eq. 12)
    Real weights[4] = {0.25, 0.25, 0.25, 0.25}; ///< w_s, w_lkr, w_l, w_env (Eq. 10–11)

    /// The distribution of that component.
    const Vector &component(LikelihoodComponent which) const;
};

/// Everything that does not depend on a query: L_s, L_l, L_env, availability, for one date.
class Precomputation final
{
public:
    /// home must be valid; learned may be null (uniform L_l).
    Precomputation(const Home &home, const Date &date, const LearnedBehaviour *learned = nullptr);
    ~Precomputation();
    Precomputation(const Precomputation &) = delete;
    Precomputation &operator=(const Precomputation &) = delete;

    const Home &home() const { return m_home; }
    const Floor &floor() const { return *m_floor; }
    const Date &date() const { return m_date; }
    const MotionModel &motionModel() const { return *m_motion; }
    /// The motion model of that resident: on several levels lifts and stairs count at her own
    /// speed, and stairs not at all for one who does not take them (SPEC §14); else motionModel().
    const MotionModel &motionModel(int resident) const;
    /// d(R1, R2) as that resident walks (Floor::walkingDistances); Floor::distances() on one level.
    const Matrix &walkingDistances(int resident) const;
    const ScheduleAnalyzer &schedule(int resident) const { return *m_schedules[static_cast<size_t>(resident)]; }
    const EnvironmentPrior &environment() const { return *m_environment; }
    const LearnedBehaviour &learned() const { return *m_learned; }
    bool isAbsent(int resident) const { return m_absent[static_cast<size_t>(resident)]; }
    /// An appointment not to be disturbed in: when, and its room.
    struct Busy final
    {
        TimeWindow window;
        RegionIndex region = -1;
    };
    /// The appointment with available: false that resident is in at t, or null.
    const Busy *busyAt(int resident, Seconds t) const;
    /// β_p(t): 0 inside an appointment with available: false, 1 otherwise.
    Real availability(int resident, Seconds t) const { return busyAt(resident, t) ? 0 : 1; }
    /// Whether a sighting of resident in region `where` at t meets her available: her schedule
    /// has her free, or she is seen away from the room of an appointment she is not to be
    /// disturbed in, from kSkipEvidence after its start on (when she would be in it had she kept
    /// it): she skipped it, as she does with 1 − p_a (SPEC §7), and is free.
    bool availableWhenSeen(int resident, Seconds t, RegionIndex where) const;
    static constexpr Seconds kSkipEvidence = 300;
    /// Wall-clock time the constructor took.
    double milliseconds() const { return m_ms; }

    /// All four components, the weights and L for resident at time t, given the day's detections.
    ResidentLikelihood likelihood(int resident, Seconds t, const std::vector<Detection> &seen) const;

private:
    Home m_home;
    Date m_date;
    std::unique_ptr<Floor> m_floor;
    std::unique_ptr<MotionModel> m_motion;
    /// Several levels: one model per distinct (speed, stairs) of the residents, and which is whose.
    std::vector<std::unique_ptr<MotionModel>> m_residentMotions;
    std::vector<int> m_motionOf;
    std::vector<std::unique_ptr<ScheduleAnalyzer>> m_schedules;
    std::unique_ptr<EnvironmentPrior> m_environment;
    std::unique_ptr<LearnedBehaviour> m_learned;
    std::vector<bool> m_absent;
    std::vector<std::vector<Busy>> m_unavailable;
    double m_ms = 0;
};

enum class ActionKind { Rest, Search, Drive };

/// One step of the plan: the action α_t with region(α), phase, and its reward R′(α_t, t).
struct PlannedAction final
{
    int step = 0;
    Seconds time = 0;        ///< t0 + step·Δt
    ActionKind kind = ActionKind::Rest;
    RegionIndex region = -1; ///< region(α)
    RegionIndex to = -1;     ///< drives only
    int phase = 0;           ///< 0-based index within its search or drive sequence
    int length = 1;          ///< T^s or T^d of that sequence (rest: 1)
    Real reward = 0;         ///< R′(α_t, t) of Eq. 20
    int connector = -1;      ///< a lift ride: its index in Home::connectors (SPEC §14)
};

/// Each entry of the robot into a region (SPEC §10 "visits").
struct Visit final
{
    RegionIndex region = -1;
    Seconds arrive = 0;
    std::optional<Seconds> searchStart;
    std::optional<Seconds> searchEnd;
};

/// The robot's planned position at the start of every step and at the end.
struct Waypoint final
{
    Seconds time = 0;
    Point position;
    int level = 0; ///< index into Home::levels: the frame of position
};

/// A plan for one query.
struct Plan final
{
    Query query;
    std::vector<int> residents;   ///< resident indices of query.find, in order
    RegionIndex from = -1;
    Seconds dt = 10;
    int steps = 0;                ///< H = ⌈(t_max − t0)/Δt⌉
    Real value = 0;               ///< U_0(s0) = Σ γ^t R′_t
    std::vector<PlannedAction> actions;
    std::vector<Visit> visits;
    std::vector<Waypoint> waypoints;
    Issues warnings;
    /// Σ_p π_p(t) β_p(t) L(p, R, t) per step (rows) and region (columns): the reward of Eq. 17
    /// before the attractivity δ. The heatmap shows searchReward = this / A(R).
    Matrix regionLikelihood;
    /// π_p(t) per queried resident (rows) and step (columns), Eq. 15–16.
    Matrix priority;
    /// β_p(t) per queried resident (rows) and step (columns).
    Matrix availability;
    double planMs = 0;
    /// The waypoints plus the drive paths' corners (door midpoints) passed between them, with
    /// their times: straight segments that stay inside the floor (SPEC §3), for drawing and
    /// positionAt. Empty if the plan was not made by Planner (positionAt then uses the waypoints).
    std::vector<Waypoint> track;

    /// The planned position at time t (clamped to the plan's window): linear along the track,
    /// which equals the waypoints at every step boundary.
    Point positionAt(Seconds t) const;
    /// The level the robot is on at t (during a ride: the one it left, until it arrives).
    int levelAt(Seconds t) const;
    /// π_p(t) of the query's resident at queryIndex: the value of the step containing t, 0
    /// outside the window (SPEC §6).
    Real priorityAt(int queryIndex, Seconds t) const;
};

/// Plans queries against one Precomputation; cheap to construct, reusable, not thread-safe per
/// instance (each thread uses its own Planner over a shared Precomputation).
class Planner final
{
public:
    explicit Planner(const Precomputation &pre);
    ~Planner();
    Planner(const Planner &) = delete;
    Planner &operator=(const Planner &) = delete;

    /// Throws InputError (one Issue per fault) for no or an unknown, repeated or absent resident,
    /// an unknown start region or detection, a start outside the day, a deadline not after the
    /// start or after 24:00, and "no plan: …" when every action from the start is barred until
    /// the deadline. Plans for the Precomputation's date (Plan::query.date is set to it). Warns
    /// about a resident whose private room the robot cannot reach (or may never enter) and one
    /// who is not available at any step of the window.
    Plan plan(const Query &query);
    /// The same into result, reusing its buffers: with the same horizon and query size nothing
    /// is allocated again (for benchmarks, simulations and replanning loops).
    void plan(const Query &query, Plan &result);

private:
    struct Workspace;
    const Precomputation &m_pre;
    std::unique_ptr<Workspace> m_ws;
};

/// Shared by both planners (planner.cpp, beliefplanner.cpp): checks the query (the faults
/// Planner::plan names) and fills query, residents, from, dt, steps, availability β and
/// priority π (Eq. 15–16).
void preparePlan(const Precomputation &pre, const Query &query, Plan &plan, PriorityFunction &priority);
/// Shared by both planners: visits, waypoints and track from plan.actions, and the warnings.
void describePlan(const Precomputation &pre, Plan &plan);

} // namespace musb
