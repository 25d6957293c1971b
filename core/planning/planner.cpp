#include "planning/planner.h"
#include "planning/planstep.h"

#include "planning/backwardinduction.h"
#include "planning/environmentprior.h"
#include "model/error.h"
#include "model/geometry.h"
#include "planning/lastknownlocation.h"
#include "planning/learnedbehaviour.h"
#include "planning/likelihoodcombiner.h"
#include "planning/motionmodel.h"
#include "planning/priorityfunction.h"
#include "planning/scheduleanalyzer.h"
#include "planning/transitionsystem.h"

#include <algorithm>
#include <cassert>
#include <chrono>
#include <cmath>
#include <limits>
#include <set>

namespace musb {

namespace {

using Clock = std::chrono::steady_clock;

double millisecondsSince(Clock::time_point start)
{
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

/// H = ⌈(t_max − t0)/Δt⌉, with a tolerance so that an exact multiple is not rounded up.
int horizonSteps(Seconds start, Seconds deadline, Seconds dt)
{
    return std::max(1, ceilSteps((deadline - start) / dt));
}

/// The point at arc length s along a polyline (clamped to its ends).
Point pointAlong(const Polyline &path, Real s)
{
    if (path.empty())
        return {};
    for (size_t i = 1; i < path.size(); ++i) {
        const Real dx = path[i].x() - path[i - 1].x();
        const Real dy = path[i].y() - path[i - 1].y();
        const Real leg = std::sqrt(dx * dx + dy * dy);
        if (s <= leg && leg > 0) {
            const Real f = s / leg;
            return {path[i - 1].x() + f * dx, path[i - 1].y() + f * dy};
        }
        s -= leg;
    }
    return path.back();
}

Point lerp(const Waypoint &a, const Waypoint &b, Seconds t)
{
    if (b.time <= a.time)
        return b.position;
    if (a.level != b.level)
        return a.position; // riding: at the door it boarded by, until it arrives
    const Real f = (t - a.time) / (b.time - a.time);
    return {a.position.x() + f * (b.position.x() - a.position.x()),
            a.position.y() + f * (b.position.y() - a.position.y())};
}

} // namespace

// ---------------------------------------------------------------------------------------------
// Precomputation

Precomputation::Precomputation(const Home &home, const Date &date, const LearnedBehaviour *learned)
    : m_home(home)
    , m_date(date)
{
    const auto start = Clock::now();
    m_floor = std::make_unique<Floor>(m_home);
    m_motion = std::make_unique<MotionModel>(*m_floor);
    const int regions = m_floor->regionCount();
    if (m_floor->isMultiLevel()) {
        std::vector<std::pair<Real, bool>> kinds;
        for (const Resident &r : m_home.residents) {
            const std::pair<Real, bool> kind{r.speed, r.stairs};
            auto it = std::find(kinds.begin(), kinds.end(), kind);
            if (it == kinds.end()) {
                kinds.push_back(kind);
                m_residentMotions.push_back(std::make_unique<MotionModel>(m_floor->walkingDistances(r.speed, r.stairs)));
                it = kinds.end() - 1;
            }
            m_motionOf.push_back(static_cast<int>(it - kinds.begin()));
        }
    }
    m_schedules.reserve(m_home.residents.size());
    for (size_t i = 0; i < m_home.residents.size(); ++i)
        m_schedules.push_back(std::make_unique<ScheduleAnalyzer>(motionModel(static_cast<int>(i)), *m_floor,
                                                                 m_home.residents[i], m_date, m_home.params));
    m_environment = std::make_unique<EnvironmentPrior>(m_home, *m_floor);
    if (learned && !learned->covers(m_home))
        throw InputError("learned", "the learned behaviour was made for other regions than this floor's (" +
                                        std::to_string(learned->regionCount()) + " regions, this one has " +
                                        std::to_string(regions) + "): plan without it");
    // The day's weekday's tables once that weekday was learned often enough (SPEC §15).
    m_learned = learned ? std::make_unique<LearnedBehaviour>(learned->forWeekday(date.weekday(), m_home.params.learnedMinDays))
                        : std::make_unique<LearnedBehaviour>(regions, m_home.params.learnedSlot);
    for (const Resident &r : m_home.residents) {
        m_absent.push_back(r.isAbsentOn(m_date));
        std::vector<Busy> busy;
        for (const ScheduleItem &item : r.itemsOn(m_date))
            if (!item.available)
                busy.push_back({{item.start, item.end}, m_floor->indexOf(item.region)});
        m_unavailable.push_back(std::move(busy));
    }
    m_ms = millisecondsSince(start);
}

Precomputation::~Precomputation() = default;

const MotionModel &Precomputation::motionModel(int resident) const
{
    if (m_motionOf.empty())
        return *m_motion;
    return *m_residentMotions[static_cast<size_t>(m_motionOf[static_cast<size_t>(resident)])];
}

const Matrix &Precomputation::walkingDistances(int resident) const
{
    return motionModel(resident).distances();
}

const Precomputation::Busy *Precomputation::busyAt(int resident, Seconds t) const
{
    for (const Busy &b : m_unavailable[static_cast<size_t>(resident)])
        if (b.window.contains(t))
            return &b;
    return nullptr;
}

bool Precomputation::availableWhenSeen(int resident, Seconds t, RegionIndex where) const
{
    const Busy *b = busyAt(resident, t);
    return !b || (where != b->region && t >= b->window.start + kSkipEvidence);
}

const Vector &ResidentLikelihood::component(LikelihoodComponent which) const
{
    switch (which) {
    case LikelihoodComponent::Schedule: return schedule;
    case LikelihoodComponent::LastKnown: return lastKnown;
    case LikelihoodComponent::Learned: return learned;
    case LikelihoodComponent::Environment: return environment;
    case LikelihoodComponent::Combined: break;
    }
    return combined;
}

ResidentLikelihood Precomputation::likelihood(int resident, Seconds t, const std::vector<Detection> &seen) const
{
    const Resident &who = m_home.residents[static_cast<size_t>(resident)];
    const int regions = m_floor->regionCount();
    const ScheduleAnalyzer &schedule = *m_schedules[static_cast<size_t>(resident)];
    const LastKnownLocation lastKnown(motionModel(resident), who.speed,
                                      LastKnownLocation::sightingsOf(who.id, seen, *m_floor));

    ResidentLikelihood result;
    result.schedule = schedule.at(t).transpose();
    RowVector spread(regions);
    lastKnown.distribution(t, spread);
    result.lastKnown = spread.transpose();
    result.learned = m_learned->distribution(who.id, t).transpose();
    result.environment = m_environment->distribution(resident).transpose();

    const LikelihoodCombiner::Weights w = LikelihoodCombiner::weights(
        {schedule.variance(t), lastKnown.variance(t), LikelihoodCombiner::variance(result.learned.transpose()),
         m_environment->variance(resident)});
    std::copy(w.begin(), w.end(), result.weights);
    result.combined.resize(regions);
    LikelihoodCombiner::combine(w, result.schedule.transpose(), result.lastKnown.transpose(),
                                result.learned.transpose(), result.environment.transpose(),
                                result.combined.transpose());
    return result;
}

// ---------------------------------------------------------------------------------------------
// Plan

namespace {

/// The waypoints around t: the one at or before it and the one after (both the first or the
/// last outside the track's times); null for an empty track.
std::pair<const Waypoint *, const Waypoint *> around(const std::vector<Waypoint> &points, Seconds t)
{
    if (points.empty())
        return {nullptr, nullptr};
    if (t <= points.front().time)
        return {&points.front(), &points.front()};
    if (t >= points.back().time)
        return {&points.back(), &points.back()};
    const auto after = std::upper_bound(points.begin(), points.end(), t,
                                        [](Seconds time, const Waypoint &w) { return time < w.time; });
    return {&*(after - 1), &*after};
}

} // namespace

Point Plan::positionAt(Seconds t) const
{
    const auto [before, after] = around(track.empty() ? waypoints : track, t);
    if (!before)
        return {};
    return before == after ? before->position : lerp(*before, *after, t);
}

int Plan::levelAt(Seconds t) const
{
    const auto [before, after] = around(track.empty() ? waypoints : track, t);
    return before ? before->level : 0;
}

Real Plan::priorityAt(int queryIndex, Seconds t) const
{
    if (steps <= 0 || t < query.start)
        return 0;
    const auto step = static_cast<Eigen::Index>(planStepIndex(t, query.start, dt));
    if (step >= priority.cols())
        return 0;
    return priority(queryIndex, step);
}

// ---------------------------------------------------------------------------------------------
// Planner

/// Everything a plan needs besides the Precomputation, kept between plans so that repeated
/// queries do not allocate the MDP's tables again.
struct Planner::Workspace
{
    explicit Workspace(const Precomputation &precomputation)
        : pre(precomputation)
        , system(pre.floor(), pre.home().params)
        , induction(system)
    {}

    void fillRegionLikelihood(Plan &plan) const;
    void fillAllowed(const Plan &plan);
    void fillActions(Plan &plan) const;

    const Precomputation &pre;
    TransitionSystem system;
    BackwardInduction induction;
    PriorityFunction priority;
    BackwardInduction::Mask allowed;
    std::vector<int> actions;
    std::vector<Real> rewards;
};

Planner::Planner(const Precomputation &pre)
    : m_pre(pre)
    , m_ws(std::make_unique<Workspace>(pre))
{}

Planner::~Planner() = default;

namespace {

/// Checks a query against the home; one Issue per fault (SPEC §10: exit 1).
struct CheckedQuery
{
    std::vector<int> residents;
    RegionIndex from = -1;
};

CheckedQuery checkQuery(const Precomputation &pre, const Query &query)
{
    const Home &home = pre.home();
    Issues issues;
    CheckedQuery checked;
    if (query.find.empty())
        issues.push_back(Issue::error("query", IssueText{QT_TRANSLATE_NOOP("Issue", "no residents to find")}));
    std::set<std::string> listed;
    for (const std::string &id : query.find) {
        const int r = home.residentIndex(id);
        if (r < 0) {
            issues.push_back(Issue::error(id, IssueText{QT_TRANSLATE_NOOP("Issue", "unknown resident: %1"), {issuearg::words(id)}}));
            continue;
        }
        if (!listed.insert(id).second) {
            issues.push_back(Issue::error(id, IssueText{QT_TRANSLATE_NOOP("Issue", "resident %1 is listed twice"), {issuearg::id(id)}}));
            continue;
        }
        if (pre.isAbsent(r)) {
            issues.push_back(Issue::error(
                id, IssueText{QT_TRANSLATE_NOOP("Issue", "resident %1 is absent on %2 and cannot be searched for"),
                     {issuearg::id(id), issuearg::words(pre.date().toString())}}));
            continue;
        }
        checked.residents.push_back(r);
    }
    const std::string &fromId = query.from.empty() ? home.robotStartRegion : query.from;
    checked.from = pre.floor().indexOf(fromId);
    if (checked.from < 0)
        issues.push_back(Issue::error(fromId.empty() ? "query" : fromId,
                                      IssueText{QT_TRANSLATE_NOOP("Issue", "unknown start region: %1"), {issuearg::words(fromId)}}));
    if (query.start < 0 || query.start >= kDaySeconds)
        issues.push_back(Issue::error("query", IssueText{QT_TRANSLATE_NOOP("Issue", "the start must lie within the day")}));
    if (!(query.deadline > query.start))
        issues.push_back(Issue::error("query", IssueText{QT_TRANSLATE_NOOP("Issue", "the deadline must be after the start")}));
    else if (query.deadline > kDaySeconds)
        issues.push_back(Issue::error("query", IssueText{QT_TRANSLATE_NOOP("Issue", "the deadline is after 24:00")}));
    for (const Detection &d : query.seen) {
        if (home.residentIndex(d.resident) < 0)
            issues.push_back(Issue::error(d.resident, IssueText{QT_TRANSLATE_NOOP("Issue", "detection of an unknown resident: %1"),
                                                    {issuearg::words(d.resident)}}));
        if (pre.floor().indexOf(d.region) < 0)
            issues.push_back(Issue::error(d.region, IssueText{QT_TRANSLATE_NOOP("Issue", "detection in an unknown region: %1"),
                                                  {issuearg::words(d.region)}}));
    }
    if (!issues.empty())
        throw InputError(std::move(issues));
    return checked;
}

} // namespace

Plan Planner::plan(const Query &query)
{
    Plan result;
    plan(query, result);
    return result;
}

namespace {

void fillAvailability(const Precomputation &pre, Plan &plan)
{
    const auto residents = static_cast<Eigen::Index>(plan.residents.size());
    plan.availability.resize(residents, plan.steps);
    for (Eigen::Index p = 0; p < residents; ++p)
        for (int i = 0; i < plan.steps; ++i)
            plan.availability(p, i) = pre.availability(plan.residents[static_cast<size_t>(p)],
                                                         plan.query.start + i * plan.dt);
}

// One visit per entry (step 0: the start region); the search window when it searches there.
void fillVisits(Plan &plan)
{
    plan.visits.clear();
    Visit current{plan.from, plan.query.start, std::nullopt, std::nullopt};
    for (const PlannedAction &a : plan.actions) {
        if (a.region != current.region) {
            plan.visits.push_back(current);
            current = Visit{a.region, a.time, std::nullopt, std::nullopt};
        }
        if (a.kind == ActionKind::Search) {
            if (!current.searchStart)
                current.searchStart = a.time;
            current.searchEnd = a.time + plan.dt;
        }
    }
    plan.visits.push_back(current);
}

/// The drive path of the drive under way at step: from the region before its first phase.
const DrivePath &drivePath(const Floor &floor, const Plan &plan, int step)
{
    const PlannedAction &a = plan.actions[static_cast<size_t>(step)];
    const int first = step - a.phase;
    const RegionIndex from = first > 0 ? plan.actions[static_cast<size_t>(first) - 1].region : plan.from;
    const DrivePath *d = floor.drive(from, a.to, a.connector >= 0 ? a.connector : -2);
    assert(d);
    return *d;
}

/// The point s metres (as DrivePath::length counts them) along a ride, and its level.
std::pair<Point, int> alongRide(const Floor &floor, const DrivePath &d, Real s)
{
    const Real board = d.cross - d.rideLength;
    if (s < d.cross - 1e-9) {
        const Polyline before(d.path.begin(), d.path.begin() + static_cast<std::ptrdiff_t>(d.rideVertex) + 1);
        return {pointAlong(before, std::min(s, board)), floor.level(d.from)};
    }
    const Polyline after(d.path.begin() + static_cast<std::ptrdiff_t>(d.doorVertex), d.path.end());
    return {pointAlong(after, s - d.cross), floor.level(d.to)};
}

// Waypoints at each step's start and at the end: rep(R) resting or searching, along the drive path
// at robot speed driving. The track adds the drive paths' corners between them, so that
// positionAt never cuts a doorway corner through a wall (SPEC §3).
void fillWaypoints(const Precomputation &pre, Plan &plan)
{
    const Floor &floor = pre.floor();
    const Real speed = pre.home().params.robotSpeed;
    plan.waypoints.clear();
    plan.track.clear();
    const auto positionAfter = [&](const PlannedAction &a, Seconds tau) -> std::pair<Point, int> {
        if (a.kind != ActionKind::Drive)
            return {floor.rep(a.region), floor.level(a.region)};
        const DrivePath &d = drivePath(pre.floor(), plan, a.step);
        if (d.isRide())
            return alongRide(floor, d, std::min(speed * tau, d.length));
        return {pointAlong(d.path, std::min(speed * tau, d.length)), floor.level(d.from)};
    };
    for (const PlannedAction &a : plan.actions) {
        const auto [position, level] = positionAfter(a, a.phase * plan.dt);
        const Waypoint w{a.time, position, level};
        plan.waypoints.push_back(w);
        plan.track.push_back(w);
        if (a.kind != ActionKind::Drive)
            continue;
        const DrivePath &d = drivePath(pre.floor(), plan, a.step);
        const Seconds began = a.time - a.phase * plan.dt;
        const Real from = speed * a.phase * plan.dt;
        const Real to = speed * (a.phase + 1) * plan.dt;
        Real s = 0;
        for (size_t i = 0; i < d.path.size(); ++i) {
            if (i > 0)
                s += d.isRide() && i == d.doorVertex
                         ? d.rideLength
                         : std::hypot(d.path[i].x() - d.path[i - 1].x(), d.path[i].y() - d.path[i - 1].y());
            const int level = d.isRide() && i >= d.doorVertex ? floor.level(d.to) : floor.level(d.from);
            if (s > from && s < to)
                plan.track.push_back({began + s / speed, d.path[i], level});
        }
    }
    const PlannedAction &last = plan.actions.back();
    const auto [position, level] = positionAfter(last, (last.phase + 1) * plan.dt);
    const Waypoint end{plan.query.start + plan.steps * plan.dt, position, level};
    plan.waypoints.push_back(end);
    plan.track.push_back(end);
}

void fillWarnings(const Precomputation &pre, Plan &plan)
{
    const Home &home = pre.home();
    const Floor &floor = pre.floor();
    const Seconds end = plan.query.start + plan.steps * plan.dt;
    for (size_t q = 0; q < plan.residents.size(); ++q) {
        const Resident &who = home.residents[static_cast<size_t>(plan.residents[q])];
        const RegionIndex room = floor.indexOf(who.room);
        if (room >= 0 && !std::isfinite(floor.robotDistance(plan.from, room)))
            plan.warnings.push_back(Issue::warning(
                who.id, IssueText{QT_TRANSLATE_NOOP("Issue", "the private room %1 of %2 cannot be reached by the robot from %3"),
                         {issuearg::id(who.room), issuearg::id(who.id), issuearg::id(floor.regionId(plan.from))}}));
        else if (room >= 0 && !home.regions[static_cast<size_t>(room)].robotAllowed)
            plan.warnings.push_back(Issue::warning(
                who.id, IssueText{QT_TRANSLATE_NOOP("Issue", "the robot may never enter the private room %1 of %2"),
                         {issuearg::id(who.room), issuearg::id(who.id)}}));
        if (plan.availability.row(static_cast<Eigen::Index>(q)).sum() == 0)
            plan.warnings.push_back(Issue::warning(
                who.id, IssueText{QT_TRANSLATE_NOOP("Issue", "%1 is not available at any time between %2 and %3"),
                         {issuearg::id(who.id), issuearg::words(formatTimeOfDay(plan.query.start)),
                          issuearg::words(formatTimeOfDay(end))}}));
    }
}

} // namespace

void preparePlan(const Precomputation &pre, const Query &query, Plan &plan, PriorityFunction &priority)
{
    const CheckedQuery checked = checkQuery(pre, query);
    const Parameters &params = pre.home().params;
    plan.warnings.clear();
    plan.query = query;
    plan.query.date = pre.date(); // the schedules are those of the pre-computation's date
    plan.residents = checked.residents;
    plan.from = checked.from;
    plan.dt = params.dt;
    plan.steps = horizonSteps(query.start, query.deadline, params.dt);

    fillAvailability(pre, plan);
    priority.compute(plan.availability, plan.priority); // Eq. 15–16
}

void describePlan(const Precomputation &pre, Plan &plan)
{
    fillVisits(plan);
    fillWaypoints(pre, plan);
    fillWarnings(pre, plan);
}

void Planner::plan(const Query &query, Plan &plan)
{
    const auto start = Clock::now();
    const Floor &floor = m_pre.floor();
    const Parameters &params = m_pre.home().params;

    preparePlan(m_pre, query, plan, m_ws->priority);
    m_ws->fillRegionLikelihood(plan);
    m_ws->fillAllowed(plan);

    BackwardInduction &induction = m_ws->induction;
    induction.solve(plan.regionLikelihood, m_ws->allowed, {params.gamma, params.cooldown, params.hDrives},
                    closedRides(m_ws->system, floor, plan.query.start, plan.dt, plan.steps));
    const int s0 = m_ws->system.idleState(plan.from);
    plan.value = induction.value(s0);
    if (!std::isfinite(plan.value))
        throw InputError(floor.regionId(plan.from),
                         "no plan: from " + floor.regionId(plan.from) + " at " + formatTimeOfDay(query.start) +
                             " the robot cannot act until the deadline without entering a barred region");
    induction.extract(s0, m_ws->actions);
    induction.rewards(m_ws->actions, plan.regionLikelihood, m_ws->rewards);

    m_ws->fillActions(plan);
    describePlan(m_pre, plan);
    plan.planMs = millisecondsSince(start);
}


// r(R, t_i) = Σ_p π_p(t_i) β_p(t_i) L(p, R, t_i) (Eq. 17 without δ), with L of Eq. 12 summed
// component by component so that no distribution is formed.
void Planner::Workspace::fillRegionLikelihood(Plan &plan) const
{
    const Floor &floor = pre.floor();
    const Home &home = pre.home();
    plan.regionLikelihood.resize(plan.steps, floor.regionCount()); // no reallocation if the size repeats
    plan.regionLikelihood.setZero();
    for (size_t q = 0; q < plan.residents.size(); ++q) {
        const int p = plan.residents[q];
        const Resident &who = home.residents[static_cast<size_t>(p)];
        const ScheduleAnalyzer &schedule = pre.schedule(p);
        const LastKnownLocation lastKnown(pre.motionModel(p), who.speed,
                                          LastKnownLocation::sightingsOf(who.id, plan.query.seen, floor));
        const auto environment = pre.environment().distribution(p);
        const Real environmentVariance = pre.environment().variance(p);
        int learnedSlot = -1;
        Real learnedVariance = 0;
        for (int i = 0; i < plan.steps; ++i) {
            const Real share = plan.priority(static_cast<Eigen::Index>(q), i) *
                               plan.availability(static_cast<Eigen::Index>(q), i);
            if (share == 0)
                continue;
            const Seconds t = plan.query.start + i * plan.dt;
            const auto learned = pre.learned().distribution(who.id, t);
            if (pre.learned().slotOf(t) != learnedSlot) {
                learnedSlot = pre.learned().slotOf(t);
                learnedVariance = LikelihoodCombiner::variance(learned);
            }
            const LikelihoodCombiner::Weights w = LikelihoodCombiner::weights(
                {schedule.variance(t), lastKnown.variance(t), learnedVariance, environmentVariance});
            auto row = plan.regionLikelihood.row(i);
            row.noalias() += (share * w[0]) * schedule.at(t) + (share * w[2]) * learned + (share * w[3]) * environment;
            lastKnown.accumulate(t, share * w[1], row);
        }
    }
}

void Planner::Workspace::fillAllowed(const Plan &plan)
{
    const Home &home = pre.home();
    const bool restricted = std::any_of(home.regions.begin(), home.regions.end(), [](const Region &r) {
        return !r.robotAllowed || !r.robotQuiet.empty();
    });
    if (!restricted) {
        allowed.resize(0, 0);
        return;
    }
    const int regions = pre.floor().regionCount();
    if (allowed.rows() != plan.steps || allowed.cols() != regions)
        allowed.resize(plan.steps, regions);
    for (int i = 0; i < plan.steps; ++i)
        for (RegionIndex r = 0; r < regions; ++r)
            allowed(i, r) = pre.floor().robotAllowedAt(r, plan.query.start + i * plan.dt) ? 1 : 0;
}

void Planner::Workspace::fillActions(Plan &plan) const
{
    plan.actions.clear();
    plan.actions.reserve(actions.size());
    for (size_t i = 0; i < actions.size(); ++i) {
        const TransitionSystem::Action &a = system.action(actions[i]);
        PlannedAction step;
        step.step = static_cast<int>(i);
        step.time = plan.query.start + static_cast<Real>(i) * plan.dt;
        step.kind = a.kind;
        step.region = a.region;
        step.to = a.kind == ActionKind::Drive ? a.to : -1;
        if (a.kind == ActionKind::Drive)
            step.connector = pre.floor().drives(a.from)[static_cast<size_t>(a.drive)].connector;
        step.phase = a.phase;
        step.length = a.length;
        step.reward = rewards[i];
        plan.actions.push_back(step);
    }
}





} // namespace musb
