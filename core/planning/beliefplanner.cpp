#include "planning/beliefplanner.h"
#include "planning/beliefplannerdetail.h"

#include "planning/cputime.h"
#include "planning/environmentprior.h"
#include "model/floor.h"
#include "model/geometry.h"
#include "planning/lastknownlocation.h"
#include "planning/learnedbehaviour.h"
#include "planning/likelihoodcombiner.h"
#include "planning/planner.h"
#include "planning/priorityfunction.h"
#include "planning/robotnavigator.h"
#include "planning/roomsweep.h"
#include "planning/scheduleanalyzer.h"

#include <boost/geometry/algorithms/covered_by.hpp>

#include <algorithm>
#include <cassert>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>

// The method. A search of R finds p with probability q · b_p(R) where b_p is p's belief given that
// every look so far failed (negative information); a pass multiplies b_p(R) by (1 − q·c) and
// renormalises, and a search does the same for what came back to R since R's last search (a sweep's
// misses are the same corners each time). A look lowers only the mass p had in R when it was made:
// where the schedule brings more of her to R since, that is new. The plan is a sequence of macro-
// actions "drive to R, search it". Choosing one is search theory's index rule: the box with the
// most detection probability per unit of time (here: Σ_p w_p β_p S_p q b_p(R), S_p the chance that
// p is still unfound, per second of driving and searching). Greedy index policies are myopic about
// travel, so the root decision is a rollout (Bertsekas): each of the best few first searches is
// followed by the index policy up to the deadline, passes and the plan's own searches updating the
// belief, and the first search of the best rollout wins. It is fast (a few thousand index
// evaluations per replan). Waits are macro-actions too: outside a resident's door for an
// appointment not to be disturbed to end, or to search its room just before it begins, as she
// arrives for it. Replanning after every search and detection corrects what the rollouts got wrong.

namespace musb {

namespace {

using Clock = std::chrono::steady_clock;

using detail::kGrid;
using detail::kWait;
using detail::slotOf;

constexpr int kRootCandidates = 8;      ///< first searches rolled out
constexpr Seconds kRolloutHorizon = 2400; ///< a rollout looks this far ahead at most
/// w_p = (1 − s)/|P| + s·π_p: the query's order counts this much. The experiments' success and
/// times count every find alike; ½ made the times 2–3 % longer than ¼ on both homes (5 seeds).
constexpr Real kOrderShare = 0.25;
constexpr Real kAvailable = 0.5;        ///< availability above this counts as available
constexpr int kCoverageSamples = 300;   ///< sample points per region for pass coverage
/// The whole-window Plan (the preview's, musb plan's) ends its searches once the residents are
/// this likely found under the belief: what follows would be guesses that the robot, replanning
/// after every find, never executes, and a path no one can read.
constexpr Real kPlanEnough = 0.9;

/// The two legs of a drive path, split at arc length s (the door midpoint).
std::pair<std::vector<Point>, std::vector<Point>> splitAt(const Polyline &path, Real s)
{
    std::vector<Point> first, second;
    Real walked = 0;
    for (size_t i = 0; i < path.size(); ++i) {
        if (i > 0) {
            const Real leg = distance(path[i - 1], path[i]);
            if (walked < s && walked + leg > s && leg > 0) {
                const Point cut = lerp(path[i - 1], path[i], (s - walked) / leg);
                first.push_back(cut);
                second.push_back(cut);
            }
            walked += leg;
        }
        (walked <= s + 1e-9 ? first : second).push_back(path[i]);
    }
    if (!first.empty() && (second.empty() || distance(second.front(), first.back()) > 1e-9))
        second.insert(second.begin(), first.back());
    return {first, second};
}

Real distanceToPolyline(const Point &p, const std::vector<Point> &line)
{
    if (line.size() == 1)
        return distance(p, line.front());
    Real best = std::numeric_limits<Real>::infinity();
    for (size_t i = 1; i < line.size(); ++i)
        best = std::min(best, distanceToSegment(p, line[i - 1], line[i]));
    return best;
}

} // namespace

// ---------------------------------------------------------------------------------------------
// LookMemory

LookMemory::LookMemory(int regions, Seconds tau)
    : m_tau(tau)
    , m_deficit(static_cast<size_t>(regions), 0)
    , m_time(static_cast<size_t>(regions), -std::numeric_limits<Seconds>::infinity())
{}

void LookMemory::look(RegionIndex r, Seconds t, Real strength, Look kind)
{
    // What is left of the old deficit at t, plus what this look finds of the rest.
    const size_t i = static_cast<size_t>(r);
    const Real left = 1 - factor(r, t);
    if (m_deficit[i] == 0 && !std::isfinite(m_time[i]))
        m_looked.push_back(r);
    m_deficit[i] = left + (1 - left) * fresh(r, t, strength, kind);
    m_time[i] = std::max(m_time[i], t);
}

Real LookMemory::fresh(RegionIndex r, Seconds t, Real strength, Look kind) const
{
    const Real s = std::clamp(strength, 0.0, 1.0);
    if (kind == Look::Pass)
        return s;
    // A sweep covers the ground of every earlier look at the room: what they missed, it misses
    // (the same corners out of sight), so it finds only the share of what is left that came
    // back since — the deficit's part above its own strength.
    const Real left = 1 - factor(r, t);
    return left >= 1 ? 0 : std::max(0.0, s - left) / (1 - left);
}

Real LookMemory::factor(RegionIndex r, Seconds t) const
{
    const size_t i = static_cast<size_t>(r);
    if (m_deficit[i] == 0)
        return 1;
    return 1 - m_deficit[i] * std::exp(-std::max(0.0, t - m_time[i]) / m_tau);
}

// ---------------------------------------------------------------------------------------------
// BeliefPlanner

BeliefPlanner::Impl::Impl(const Precomputation &p)
    : pre(p)
    , floor(p.floor())
    , params(p.home().params)
    , navigator(p.floor(), p.home())
    , sweeper(p.floor(), p.home().params.sensingRange)
    , regions(p.floor().regionCount())
    , q(p.home().params.searchDetectProb)
    , tau(p.home().params.dwellMinutes * 60)
    , priors(p.home().residents.size())
{
    factorNow.assign(static_cast<size_t>(regions), 1.0);
    lookNow.assign(static_cast<size_t>(regions), 0.0);
    for (const Region &r : p.home().regions)
        restricted.push_back(!r.robotAllowed || !r.robotQuiet.empty());
    logGammaPerSecond = params.gamma > 0 ? std::log(params.gamma) / params.dt : -1e9;
    for (int k = 0; k <= static_cast<int>(kRolloutHorizon); ++k)
        discountTable.push_back(std::exp(logGammaPerSecond * k));
    searchSeconds.resize(static_cast<size_t>(regions));
    // A search is the sweep of the room (RoomSweep), as a nav2 robot carries it out and as the
    // simulated robot does for musb-belief.
    searchStepCount.resize(static_cast<size_t>(regions));
    for (RegionIndex r = 0; r < regions; ++r) {
        const size_t i = static_cast<size_t>(r);
        searchSeconds[i] = sweepTime(r, floor.rep(r));
        searchStepCount[i] = std::max(1, ceilSteps(searchSeconds[i] / params.dt));
    }
    buildTravel();
    buildCoverage();
}

void BeliefPlanner::Impl::buildTravel()
{
    // Floyd–Warshall over the robot's drives, never through a region it may never enter.
    const Real inf = std::numeric_limits<Real>::infinity();
    travel = Matrix::Constant(regions, regions, inf);
    next = IntMatrix::Constant(regions, regions, -1);
    const Home &home = pre.home();
    const auto allowed = [&](RegionIndex r) { return home.regions[static_cast<size_t>(r)].robotAllowed; };
    for (RegionIndex k = 0; k < regions; ++k) {
        travel(k, k) = 0;
        next(k, k) = k;
        for (const DrivePath &d : floor.drives(k))
            if (allowed(d.to) && d.length / params.robotSpeed < travel(k, d.to)) {
                travel(k, d.to) = d.length / params.robotSpeed;
                next(k, d.to) = d.to;
            }
    }
    for (RegionIndex via = 0; via < regions; ++via) {
        if (!allowed(via))
            continue;
        for (RegionIndex i = 0; i < regions; ++i) {
            if (!std::isfinite(travel(i, via)) || i == via)
                continue;
            for (RegionIndex j = 0; j < regions; ++j)
                if (travel(i, via) + travel(via, j) < travel(i, j) - 1e-12) {
                    travel(i, j) = travel(i, via) + travel(via, j);
                    next(i, j) = next(i, via);
                }
        }
    }
    travelSteps = Matrix::Constant(regions, regions, inf);
    for (RegionIndex i = 0; i < regions; ++i)
        for (RegionIndex j = 0; j < regions; ++j) {
            if (next(i, j) < 0)
                continue;
            int steps = 0;
            for (RegionIndex a = i; a != j; a = next(a, j))
                steps += floor.drive(a, next(a, j))->steps;
            travelSteps(i, j) = steps * params.dt;
        }
}

void BeliefPlanner::Impl::buildCoverage()
{
    // Sample points per region; a leg sees those within sensing range (walls inside one region
    // are ignored: regions are rooms).
    std::vector<std::vector<Point>> samples(static_cast<size_t>(regions));
    for (RegionIndex r = 0; r < regions; ++r) {
        const Polygon &polygon = floor.polygon(r);
        const Box box = boundingBox(std::vector<Point>(polygon.outer().begin(), polygon.outer().end()));
        const Real spacing = std::max(0.05, std::sqrt(floor.area(r) / kCoverageSamples));
        for (Real x = box.min_corner().x() + spacing / 2; x < box.max_corner().x(); x += spacing)
            for (Real y = box.min_corner().y() + spacing / 2; y < box.max_corner().y(); y += spacing)
                if (boost::geometry::covered_by(Point(x, y), polygon))
                    samples[static_cast<size_t>(r)].emplace_back(x, y);
        if (samples[static_cast<size_t>(r)].empty())
            samples[static_cast<size_t>(r)].push_back(floor.rep(r));
    }
    const Real range = params.sensingRange;
    const auto share = [&](RegionIndex r, const std::vector<Point> &leg) {
        if (leg.empty())
            return 0.0;
        const std::vector<Point> &points = samples[static_cast<size_t>(r)];
        const auto seen = std::count_if(points.begin(), points.end(),
                                        [&](const Point &p) { return distanceToPolyline(p, leg) <= range; });
        return static_cast<Real>(seen) / static_cast<Real>(points.size());
    };
    coverage.resize(static_cast<size_t>(regions));
    for (RegionIndex k = 0; k < regions; ++k)
        for (const DrivePath &d : floor.drives(k)) {
            if (d.isRide()) { // the leg to the lift on k's level, the leg from it on l's
                const auto cut = d.path.begin() + static_cast<std::ptrdiff_t>(d.doorVertex);
                coverage[static_cast<size_t>(k)].emplace_back(share(k, std::vector<Point>(d.path.begin(), cut)),
                                                              share(d.to, std::vector<Point>(cut, d.path.end())));
                continue;
            }
            const auto [inK, inL] = splitAt(d.path, d.cross);
            coverage[static_cast<size_t>(k)].emplace_back(share(k, inK), share(d.to, inL));
        }
}

const BeliefPlanner::Impl::Prior &BeliefPlanner::Impl::prior(int resident, const std::vector<Detection> &seen,
                                                            long first, long last)
{
    const Resident &who = pre.home().residents[static_cast<size_t>(resident)];
    std::vector<LastKnownLocation::Sighting> sightings = LastKnownLocation::sightingsOf(who.id, seen, floor);
    Prior &p = priors[static_cast<size_t>(resident)];
    const bool same = p.valid && p.sightings.size() == sightings.size()
        && std::equal(sightings.begin(), sightings.end(), p.sightings.begin(),
                      [](const auto &a, const auto &b) { return a.time == b.time && a.region == b.region; });
    if (same && first >= p.first && last < p.first + p.rows.rows())
        return p;
    if (same) { // the same sightings over a longer window: keep what is known, recompute the union
        last = std::max(last, p.first + static_cast<long>(p.rows.rows()) - 1);
        first = std::min(first, p.first);
    }
    // L(p, R, t) of Eq. 12, component by component (as Planner's region likelihood does).
    const LastKnownLocation lastKnown(pre.motionModel(resident), who.speed, sightings);
    const ScheduleAnalyzer &schedule = pre.schedule(resident);
    const auto environment = pre.environment().distribution(resident);
    const Real environmentVariance = pre.environment().variance(resident);
    p.rows.resize(last - first + 1, regions);
    for (long g = first; g <= last; ++g) {
        const Seconds t = std::clamp(static_cast<Seconds>(g) * kGrid, 0.0, kDaySeconds);
        const auto learned = pre.learned().distribution(who.id, t);
        const LikelihoodCombiner::Weights w = LikelihoodCombiner::weights(
            {schedule.variance(t), lastKnown.variance(t), LikelihoodCombiner::variance(learned), environmentVariance});
        auto row = p.rows.row(g - first);
        row.noalias() = w[0] * schedule.at(t) + w[2] * learned + w[3] * environment;
        lastKnown.accumulate(t, w[1], row);
    }
    p.first = first;
    p.sightings = std::move(sightings);
    p.valid = true;
    return p;
}

void BeliefPlanner::Impl::prepare(const std::vector<int> &residents, Seconds start, Seconds deadline,
                                  const std::vector<Detection> &seen, const LookMemory &looks)
{
    Seconds oldest = start;
    for (RegionIndex r : looks.looked())
        if (looks.factor(r, start) < 1 - 1e-3)
            oldest = std::min(oldest, std::max(0.0, looks.lastLook(r)));
    planStart = start;
    planDeadline = deadline;
    firstSlot = slotOf(start);
    const long lastSlot = slotOf(deadline);
    const auto slots = static_cast<Eigen::Index>(lastSlot - firstSlot + 1);
    slotCount = slots;
    const auto count = static_cast<Eigen::Index>(residents.size());

    // π_p on the belief's grid (Eq. 15–16), mixed with equal shares: every find counts, earlier
    // residents of the query a little more where their slice of the window lies.
    availability.resize(count, slots);
    for (Eigen::Index p = 0; p < count; ++p)
        for (Eigen::Index g = 0; g < slots; ++g)
            availability(p, g) = pre.availability(residents[static_cast<size_t>(p)],
                                                  std::max(start, static_cast<Seconds>(firstSlot + g) * kGrid));
    priority.compute(availability, pi);

    targets.resize(residents.size());
    snap.resize(residents.size());
    const Home &home = pre.home();
    for (size_t i = 0; i < residents.size(); ++i) {
        Target &t = targets[i];
        t.resident = residents[i];
        t.prior = &prior(t.resident, seen, std::min(firstSlot, slotOf(oldest)), lastSlot);
        t.weight.resize(static_cast<size_t>(slots));
        t.rows.resize(static_cast<size_t>(slots));
        t.skipRows.clear();
        for (Eigen::Index g = 0; g < slots; ++g) {
            const Real share =
                (1 - kOrderShare) / static_cast<Real>(count) + kOrderShare * pi(static_cast<Eigen::Index>(i), g);
            const Seconds time = std::max(start, static_cast<Seconds>(firstSlot + g) * kGrid);
            const Precomputation::Busy *busy = pre.busyAt(t.resident, time); // as availability's
            t.weight[static_cast<size_t>(g)] = busy ? share * (1 - params.pA) : share;
            t.rows[static_cast<size_t>(g)] = busy ? skipRow(t, busy->region) : priorRow(t, time);
        }
        // The first rise of p's availability in the window (an appointment not to be disturbed
        // ends: where she is most likely just before) and its first fall (one begins: its region).
        t.rise = t.held = t.fall = -1;
        t.riseRegion = t.fallRegion = -1;
        for (Eigen::Index g = 1; g < slots && (t.rise < 0 || t.fall < 0); ++g) {
            const bool was = availability(static_cast<Eigen::Index>(i), g - 1) >= kAvailable;
            const bool is = availability(static_cast<Eigen::Index>(i), g) >= kAvailable;
            const Seconds at = static_cast<Seconds>(firstSlot + g) * kGrid;
            if (is && !was && t.rise < 0) {
                t.rise = at;
                t.held = at - kGrid;
                const Real *before = priorRow(t, t.held);
                t.riseRegion = static_cast<RegionIndex>(std::max_element(before, before + regions) - before);
            } else if (was && !is && t.fall < 0) {
                t.fall = at;
                if (const Precomputation::Busy *busy = pre.busyAt(t.resident, at)) {
                    t.fall = busy->window.start;
                    t.fallRegion = busy->region;
                }
            }
        }
        t.before.assign(static_cast<size_t>(regions), 0.0);
        for (RegionIndex r : looks.looked())
            if (const Seconds then = looks.lastLook(r); then < start) {
                const Precomputation::Busy *busy = pre.busyAt(t.resident, then);
                t.before[static_cast<size_t>(r)] = (busy ? skipRow(t, busy->region) : priorRow(t, then))[r];
            }
        t.later = t.weight;
        for (size_t g = t.later.size(); g-- > 1;)
            t.later[g - 1] = std::max(t.later[g - 1], t.later[g]);
        // Dwell (SPEC §13): the newest sighting holds b_p(R_d) ≥ e^(−(t − t_d)/τ) until the
        // schedule calls p elsewhere.
        t.dwellRegion = -1;
        const auto &sightings = t.prior->sightings;
        const auto newest = std::max_element(sightings.begin(), sightings.end(), [](const auto &a, const auto &b) {
            return a.time < b.time;
        });
        if (newest == sightings.end() || newest->time > start)
            continue;
        t.dwellRegion = newest->region;
        t.dwellTime = newest->time;
        t.dwellEnd = kDaySeconds;
        for (const ScheduleItem &item : home.residents[static_cast<size_t>(t.resident)].itemsOn(pre.date()))
            if (item.start > newest->time && floor.indexOf(item.region) != newest->region) {
                t.dwellEnd = item.start;
                break;
            }
    }
}

const Real *BeliefPlanner::Impl::skipRow(Target &t, RegionIndex appointment) const
{
    for (const auto &[region, row] : t.skipRows)
        if (region == appointment)
            return row.data();
    RowVector row = pre.environment().distribution(t.resident);
    if (appointment >= 0)
        row[appointment] = 0;
    const Real sum = row.sum();
    if (sum > 0)
        row /= sum;
    t.skipRows.emplace_back(appointment, std::move(row));
    return t.skipRows.back().second.data();
}

const Real *BeliefPlanner::Impl::priorRow(const Target &t, Seconds time) const
{
    const long g = std::clamp(slotOf(time), t.prior->first, t.prior->first + static_cast<long>(t.prior->rows.rows()) - 1);
    return t.prior->rows.row(g - t.prior->first).data();
}

Real BeliefPlanner::Impl::weight(const Target &t, Seconds time) const
{
    const long g = std::clamp(slotOf(time) - firstSlot, 0L, static_cast<long>(t.weight.size()) - 1);
    return t.weight[static_cast<size_t>(g)];
}

// The macro plan as the Plan of SPEC §10: drives hop by hop (region(α) switching at the crossing
// step), each search T^s steps, waits and the rest of the window as rests. A search step's reward
// is its share of the search's expected finds, so value = Σ γ^t reward_t.
void BeliefPlanner::Impl::expand(const BeliefPlan &macro, Plan &plan) const
{
    plan.actions.clear();
    const auto horizon = static_cast<size_t>(plan.steps);
    RegionIndex at = plan.from;
    const auto push = [&](ActionKind kind, RegionIndex region, RegionIndex to, int phase, int length, Real reward,
                          int connector = -1) {
        if (plan.actions.size() >= horizon)
            return;
        PlannedAction a;
        a.step = static_cast<int>(plan.actions.size());
        a.time = plan.query.start + a.step * plan.dt;
        a.kind = kind;
        a.region = region;
        a.to = to;
        a.phase = phase;
        a.length = length;
        a.reward = reward;
        a.connector = connector;
        plan.actions.push_back(a);
    };
    for (const BeliefStep &step : macro.steps) {
        if (plan.actions.size() >= horizon)
            break;
        if (step.kind == BeliefStep::Kind::Wait) {
            const long n = std::max(1L, std::lround((step.end - step.start) / plan.dt));
            for (long i = 0; i < n; ++i)
                push(ActionKind::Rest, at, -1, 0, 1, 0);
            continue;
        }
        const Seconds now = plan.query.start + static_cast<Seconds>(plan.actions.size()) * plan.dt;
        const std::vector<RegionIndex> hops =
            step.region == at ? std::vector<RegionIndex>{at} : navigator.route(at, step.region, now);
        if (hops.empty())
            break; // not reachable in time any more: rest out the window
        const auto restUntil = [&](RegionIndex where, Seconds until) {
            for (Seconds t = plan.query.start + static_cast<Seconds>(plan.actions.size()) * plan.dt;
                 t + plan.dt / 2 < until && plan.actions.size() < horizon; t += plan.dt)
                push(ActionKind::Rest, where, -1, 0, 1, 0);
        };
        for (size_t h = 0; h + 1 < hops.size(); ++h) {
            const Seconds at = plan.query.start + static_cast<Seconds>(plan.actions.size()) * plan.dt;
            const DrivePath *d = navigator.hop(hops[h], hops[h + 1], at); // a lift only while it runs
            if (!d)
                d = floor.drive(hops[h], hops[h + 1]);
            assert(d);
            if (step.waits && h + 2 == hops.size()) // outside her door until the time to enter
                restUntil(hops[h], step.arrive - d->steps * plan.dt);
            for (int phase = 0; phase < d->steps; ++phase)
                push(ActionKind::Drive, phase < d->crossSteps ? hops[h] : hops[h + 1], hops[h + 1], phase, d->steps, 0,
                     d->connector);
        }
        at = step.region;
        if (step.waits && hops.size() == 1) // already there
            restUntil(at, step.arrive);
        // The search as the planner timed it (its sweep), in whole steps.
        const int length = searchStepCount[static_cast<size_t>(at)];
        for (int phase = 0; phase < length; ++phase)
            push(ActionKind::Search, at, -1, phase, length, step.gain / length);
    }
    while (plan.actions.size() < horizon)
        push(ActionKind::Rest, at, -1, 0, 1, 0);
    plan.value = 0;
    Real discount = 1;
    for (const PlannedAction &a : plan.actions) {
        plan.value += discount * a.reward;
        discount *= params.gamma;
    }
}

// The heatmap: Σ_p π_p β_p b_p(R, t) per step, the belief before the plan's own looks.
void BeliefPlanner::Impl::fillHeatmap(Plan &plan)
{
    plan.regionLikelihood.resize(plan.steps, regions);
    plan.regionLikelihood.setZero();
    State none;
    none.looks = LookMemory(regions, tau);
    for (int i = 0; i < plan.steps; ++i) {
        const Seconds t = plan.query.start + i * plan.dt;
        snapshot(none, t);
        auto row = plan.regionLikelihood.row(i);
        for (size_t p = 0; p < targets.size(); ++p) {
            const Real share = plan.priority(static_cast<Eigen::Index>(p), i) * plan.availability(static_cast<Eigen::Index>(p), i);
            if (share > 0)
                for (RegionIndex r = 0; r < regions; ++r)
                    row[r] += share * belief(p, r, t, 1.0, t);
        }
    }
}

BeliefPlanner::BeliefPlanner(const Precomputation &pre)
    : m(std::make_unique<Impl>(pre))
{}

BeliefPlanner::~BeliefPlanner() = default;

LookMemory BeliefPlanner::noLooks() const
{
    return LookMemory(m->regions, m->tau);
}

Real BeliefPlanner::detectProbability() const
{
    return m->q;
}

Real BeliefPlanner::passCoverage(RegionIndex k, RegionIndex l, bool fromSide) const
{
    return m->passCoverage(k, l, fromSide);
}

Seconds BeliefPlanner::travelTime(RegionIndex a, RegionIndex b) const
{
    return m->travel(a, b);
}

Seconds BeliefPlanner::searchTime(RegionIndex r) const
{
    return m->searchSeconds[static_cast<size_t>(r)];
}

Seconds BeliefPlanner::sweepTime(RegionIndex r, const Point &from) const
{
    return m->sweepTime(r, from);
}

void BeliefPlanner::recordPasses(const std::vector<RegionIndex> &route, Seconds t, LookMemory &looks,
                                 bool arrivalLeg) const
{
    for (size_t h = 0; h + 1 < route.size(); ++h) {
        looks.look(route[h], t, m->q * passCoverage(route[h], route[h + 1], true));
        if (arrivalLeg || h + 2 < route.size())
            looks.look(route[h + 1], t, m->q * passCoverage(route[h], route[h + 1], false));
    }
}

void BeliefPlanner::recordPlan(const Plan &plan, Seconds until, LookMemory &looks) const
{
    const std::vector<Visit> &visits = plan.visits;
    for (size_t k = 0; k < visits.size() && visits[k].arrive <= until; ++k) {
        const Visit &v = visits[k];
        if (k > 0) // into a room to search, the robot stops at its door: the sweep is its look
            recordPasses({visits[k - 1].region, v.region}, v.arrive, looks, !v.searchStart.has_value());
        if (v.searchStart && v.searchEnd && *v.searchStart <= until)
            recordSearch(v.region, *v.searchStart, *v.searchEnd - *v.searchStart, std::min(until, *v.searchEnd), looks);
    }
}

void BeliefPlanner::recordSearch(RegionIndex r, Seconds start, Seconds length, Seconds end, LookMemory &looks) const
{
    const Real share = length > 0 ? std::clamp((end - start) / length, 0.0, 1.0) : 1.0;
    looks.look(r, end, m->q * share, LookMemory::Look::Sweep);
}

BeliefPlan BeliefPlanner::plan(const std::vector<int> &residents, Seconds start, Seconds deadline, RegionIndex from,
                               const std::vector<Detection> &seen, const LookMemory &looks, bool wholeWindow)
{
    const double began = threadCpuMilliseconds();
    BeliefPlan result;
    if (residents.empty() || deadline <= start)
        return result;
    m->stepTimed = wholeWindow;
    m->prepare(residents, start, deadline, seen, looks);

    Impl::State root;
    root.at = from;
    root.time = start;
    root.unfound.assign(residents.size(), 1.0);
    root.looks = looks;
    result.unfound = m->unfound(root);
    std::vector<Impl::Choice> first;
    m->choices(root, first);
    // The best few by index, and every wait for an appointment's end or beginning (a wait's index
    // is low until its time comes, and only a rollout sees what it is worth).
    const auto waits =
        std::stable_partition(first.begin(), first.end(), [](const Impl::Choice &c) { return c.waitFor < 0; });
    std::stable_sort(first.begin(), waits,
                     [](const Impl::Choice &a, const Impl::Choice &b) { return a.index > b.index; });
    if (waits - first.begin() > kRootCandidates)
        first.erase(first.begin() + kRootCandidates, waits);

    Impl::State best;
    bool have = false;
    for (const Impl::Choice &c : first) {
        Impl::State s = root;
        m->apply(s, c);
        m->rollout(s, start + kRolloutHorizon);
        if (!have || s.value > best.value + 1e-15) {
            best = std::move(s);
            have = true;
        }
    }
    if (!have) { // nothing worth a search now: wait, and see what the rest of the window holds
        best = root;
        m->wait(best, std::min(deadline, start + kWait));
    }
    if (wholeWindow) // the rest of the window, for the Plan; a strategy executes the first step only
        m->rollout(best, deadline, std::numeric_limits<int>::max());
    RegionIndex at = from;
    for (BeliefStep &step : best.steps) {
        if (step.kind == BeliefStep::Kind::Search)
            step.route = m->route(at, step.region);
        at = step.region;
    }
    result.steps = std::move(best.steps);
    result.value = best.value;
    result.ms = threadCpuMilliseconds() - began;
    return result;
}

void BeliefPlanner::plan(const Query &query, Plan &result, const LookMemory *looks)
{
    const auto began = Clock::now();
    preparePlan(m->pre, query, result, m->stepPriority);
    BeliefPlan macro =
        plan(result.residents, query.start, query.deadline, result.from, result.query.seen, looks ? *looks : noLooks(), true);
    // Searches until the residents are kPlanEnough likely found, then rest (see kPlanEnough).
    const auto enough = std::find_if(macro.steps.begin(), macro.steps.end(), [&](const BeliefStep &step) {
        return step.unfound <= (1 - kPlanEnough) * macro.unfound;
    });
    if (enough != macro.steps.end())
        macro.steps.erase(enough + 1, macro.steps.end());
    m->expand(macro, result);
    m->fillHeatmap(result);
    describePlan(m->pre, result);
    result.planMs = std::chrono::duration<double, std::milli>(Clock::now() - began).count();
}

Vector BeliefPlanner::belief(int resident, Seconds t, const std::vector<Detection> &seen, const LookMemory &looks)
{
    m->prepare({resident}, t, std::min(kDaySeconds, t + kGrid), seen, looks);
    Impl::State s;
    s.looks = looks;
    m->snapshot(s, t);
    Vector b(m->regions);
    for (RegionIndex r = 0; r < m->regions; ++r)
        b[r] = m->belief(0, r, t, looks.factor(r, t), looks.lastLook(r));
    return b;
}

} // namespace musb
