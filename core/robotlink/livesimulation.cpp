#include "livesimulation.h"

#include "planner/floor.h"
#include "planner/home.h"
#include "planner/simworld.h"

#include <boost/geometry/algorithms/covered_by.hpp>

#include <algorithm>
#include <cmath>

namespace musb::robot {

namespace {

constexpr Seconds kEpsilon = 1e-9;
constexpr int kMaxStartsPerTick = 16; ///< orders that end at once cannot hang a tick
constexpr Seconds kSightingGap = 60;   ///< out of view this long ends a sighting

Real distanceBetween(const Point &a, const Point &b)
{
    return std::hypot(a.x() - b.x(), a.y() - b.y());
}

// Appends route b (which starts where a ends, or close to it) to a.
void concatenate(Route &a, const Route &b)
{
    for (size_t i = 0; i < b.points.size(); ++i)
        a.append(b.points[i], i == 0 ? (a.points.empty() ? b.startRegion : a.segmentRegion.empty() ? a.startRegion : a.segmentRegion.back())
                                     : b.segmentRegion[i - 1]);
}

} // namespace

LiveSimulation::LiveSimulation(const SimWorld &world, const SimulationOptions &options, std::uint64_t seed)
    : m_world(world)
    , m_options(options)
    , m_seed(seed)
    , m_random(mixSeed(seed, 1))
{
    reset(13.5 * 3600, world.floor().indexOf(world.home().robotStartRegion));
}

LiveSimulation::~LiveSimulation() = default;

void LiveSimulation::reset(Seconds t, RegionIndex robotRegion)
{
    const int n = m_world.residentCount();
    m_random = SimRandom(mixSeed(m_seed, 1));
    m_residents.clear();
    m_residents.reserve(size_t(n));
    // As musb::Simulator does: each resident its own stream, living the warm-up before t.
    const Seconds warmStart = std::max(0.0, t - m_options.warmup);
    for (int i = 0; i < n; ++i) {
        m_residents.emplace_back(m_world, i, m_options.residents, mixSeed(m_seed, 1000 + std::uint64_t(i)));
        if (!m_world.resident(i).absent)
            m_residents.back().start(warmStart);
    }
    for (Seconds s = warmStart; s < t - kEpsilon; s += m_options.tick)
        for (ResidentAgent &r : m_residents)
            if (!m_world.resident(r.index()).absent)
                r.update(s, std::min(m_options.tick, t - s));
    m_queried.assign(size_t(n), false);
    m_found.assign(size_t(n), false);
    m_sighting.assign(size_t(n), -1);
    m_lastSeen.assign(size_t(n), 0);
    m_sightings.clear();
    m_time = t;
    m_carry = 0;
    m_region = robotRegion >= 0 ? robotRegion : 0;
    m_position = m_world.floor().rep(m_region);
    m_visits.clear();
    m_orders.clear();
    m_activity = Activity::Idle;
    m_interactUntil = 0;
    m_step = 0;
    detect();
}

void LiveSimulation::advance(Seconds dt)
{
    m_carry += dt;
    while (m_carry >= m_options.tick - kEpsilon) {
        tick(m_options.tick);
        m_carry -= m_options.tick;
    }
}

void LiveSimulation::tick(Seconds dt)
{
    for (ResidentAgent &r : m_residents)
        if (!m_world.resident(r.index()).absent)
            r.update(m_time, dt);
    advanceRobot(dt);
    m_time += dt;
    detect();
}

void LiveSimulation::detect()
{
    // The rule of musb::Simulator (SPEC §7): within sensing range and in line of sight inside the
    // floor; a sighting lasts while the resident stays in view in one region.
    const Floor &floor = m_world.floor();
    const Real range = m_world.home().params.sensingRange;
    for (ResidentAgent &agent : m_residents) {
        const size_t i = size_t(agent.index());
        if (m_world.resident(agent.index()).absent)
            continue;
        const bool visible = distanceBetween(m_position, agent.position()) <= range
                             && floor.insideFloor(m_position, agent.position());
        // A resident at the edge of the sensor's range flickers in and out of view: out of view
        // for less than kSightingGap, it is the same sighting (one detection, not dozens).
        if (!visible) {
            if (m_sighting[i] >= 0 && m_time - m_lastSeen[i] > kSightingGap)
                m_sighting[i] = -1;
            continue;
        }
        m_lastSeen[i] = m_time;
        if (m_sighting[i] == agent.region())
            continue;
        m_sighting[i] = agent.region();
        Sighting s{agent.index(), agent.region(), m_time, agent.available(m_time), false};
        if (m_queried[i] && !m_found[i] && s.available) {
            s.found = true;
            m_found[i] = true;
            m_interactUntil = std::max(m_interactUntil, m_time) + m_options.interaction;
        }
        m_sightings.push_back(s);
    }
}

std::vector<LiveSimulation::Sighting> LiveSimulation::takeSightings()
{
    return std::exchange(m_sightings, {});
}

void LiveSimulation::follow(const ReceivedPlan &plan)
{
    stop();
    std::fill(m_queried.begin(), m_queried.end(), false);
    for (int r : plan.queried)
        m_queried[size_t(r)] = true;
    m_dt = plan.dt;
    for (const ReceivedPlan::Sequence &s : plan.sequences) {
        Order o;
        o.region = s.region;
        o.firstStep = s.firstStep;
        o.steps = s.steps;
        switch (s.kind) {
        case ActionKind::Rest:
            o.kind = Activity::Rest;
            o.duration = s.steps * plan.dt;
            break;
        case ActionKind::Search:
            // A random walk for the plan's T^s steps (A · 1 s/m² rounded up to Δt), or fewer where
            // the plan cuts it at the deadline.
            o.kind = Activity::Search;
            o.duration = s.steps * plan.dt;
            break;
        case ActionKind::Drive:
            o.kind = Activity::Move;
            o.to = s.to;
            break;
        }
        m_orders.push_back(o);
    }
    m_step = 0;
}

void LiveSimulation::followPoses(const std::vector<Point> &poses)
{
    stop();
    for (size_t i = 0; i < poses.size(); ++i) {
        Order o;
        o.kind = Activity::Move;
        o.point = poses[i];
        o.isPoint = true;
        o.firstStep = int(i);
        m_orders.push_back(o);
    }
}

void LiveSimulation::stop()
{
    m_orders.clear();
    m_activity = Activity::Idle;
    m_detour = false;
}

int LiveSimulation::posesRemaining() const
{
    int n = 0;
    for (const Order &o : m_orders)
        n += o.isPoint ? 1 : 0;
    return n + (m_activity == Activity::Move && m_current.isPoint ? 1 : 0);
}

Real LiveSimulation::distanceRemaining() const
{
    Real sum = 0;
    Point at = m_position;
    if (m_activity == Activity::Move && m_current.isPoint) {
        sum += distanceBetween(at, m_current.point);
        at = m_current.point;
    }
    for (const Order &o : m_orders)
        if (o.isPoint) {
            sum += distanceBetween(at, o.point);
            at = o.point;
        }
    return sum;
}

void LiveSimulation::advanceRobot(Seconds budget)
{
    Seconds used = 0;
    int starts = 0;
    while (budget - used > kEpsilon) {
        const Seconds now = m_time + used;
        if (m_interactUntil > now + kEpsilon) {
            used += std::min(budget - used, m_interactUntil - now);
            continue;
        }
        if (m_activity == Activity::Idle) {
            if (m_orders.empty() || ++starts > kMaxStartsPerTick)
                return; // nothing (more) to do this tick: the robot stands still
            startOrder(now);
            continue;
        }
        const Seconds dt = stepActivity(now, budget - used);
        if (dt <= kEpsilon && m_activity != Activity::Idle && ++starts > kMaxStartsPerTick)
            return; // stuck (e.g. a zero-length move that cannot finish): try next tick
        used += dt;
        if (!m_current.isPoint)
            m_step = m_current.firstStep
                     + std::min(m_current.steps - 1, int(std::floor((m_time + used - m_orderStart) / m_dt)));
    }
}

bool LiveSimulation::startOrder(Seconds now)
{
    const Floor &floor = m_world.floor();
    const Order o = m_orders.front();
    m_current = o;
    m_orderStart = now;
    m_step = o.isPoint ? m_step : o.firstStep;
    if (o.isPoint) {
        m_orders.pop_front();
        startRoute(routeToPoint(o.point, now));
        return m_activity != Activity::Idle;
    }
    if (o.kind == Activity::Move) {
        m_orders.pop_front();
        if (m_region == o.to)
            return false; // already there
        if (m_region == o.region && floor.drive(m_region, o.to))
            startRoute(m_world.navigator().drive(m_region, o.to, m_position));
        else
            goToRegion(o.to, now); // the robot is elsewhere (e.g. it followed an earlier plan)
        return m_activity != Activity::Idle;
    }
    if (m_region != o.region && !m_detour) {
        goToRegion(o.region, now); // rest or search where the plan says, so first go there
        m_detour = m_activity != Activity::Idle;
        if (m_detour)
            return true;
    }
    m_detour = false;
    m_orders.pop_front();
    if (o.kind == Activity::Search && !floor.robotAllowedAt(m_region, now))
        return false; // SPEC §3: never search where the robot is barred
    m_activity = o.kind;
    m_activityEnd = now + o.duration;
    if (o.kind == Activity::Search)
        newSearchLeg();
    return true;
}

void LiveSimulation::goToRegion(RegionIndex target, Seconds now)
{
    const std::vector<RegionIndex> hops = m_world.navigator().route(m_region, target, now);
    if (hops.size() < 2)
        return;
    Route route;
    Point at = m_position;
    for (size_t i = 0; i + 1 < hops.size(); ++i) {
        concatenate(route, m_world.navigator().drive(hops[i], hops[i + 1], at));
        at = m_world.floor().rep(hops[i + 1]);
    }
    startRoute(std::move(route));
}

Route LiveSimulation::routeToPoint(const Point &target, Seconds now) const
{
    const Floor &floor = m_world.floor();
    Route route;
    RegionIndex region = boost::geometry::covered_by(target, floor.polygon(m_region)) ? m_region
                                                                                       : floor.regionAt(target);
    if (region < 0)
        return route; // off the floor: skipped
    if (region != m_region) {
        const std::vector<RegionIndex> hops = m_world.navigator().route(m_region, region, now);
        if (hops.size() < 2)
            return route;
        Point at = m_position;
        for (size_t i = 0; i + 1 < hops.size(); ++i) {
            concatenate(route, m_world.navigator().drive(hops[i], hops[i + 1], at));
            at = floor.rep(hops[i + 1]);
        }
    } else {
        route.append(m_position, m_region);
    }
    const Point from = route.points.back();
    route.append(floor.pathInside(region, from, target), region);
    route.append(target, region);
    return route;
}

void LiveSimulation::startRoute(Route route)
{
    if (route.points.empty()) {
        m_activity = Activity::Idle;
        return;
    }
    m_follower = PathFollower(std::move(route));
    m_activity = Activity::Move;
}

void LiveSimulation::newSearchLeg()
{
    Route route;
    route.append(m_position, m_region);
    const Point target = m_world.randomPointIn(m_region, m_random);
    route.append(m_world.floor().pathInside(m_region, m_position, target), m_region);
    route.append(target, m_region);
    m_follower = PathFollower(std::move(route));
}

void LiveSimulation::finish(Seconds now)
{
    // The robot keeps to the plan's schedule (Δt steps, as the planner counts them): done early,
    // it waits where it is until the order's steps are over.
    const Seconds due = m_orderStart + m_current.steps * m_dt;
    if (!m_current.isPoint && !m_detour && m_activity != Activity::Rest && now < due - kEpsilon) {
        m_activity = Activity::Rest;
        m_activityEnd = due;
        return;
    }
    m_activity = Activity::Idle;
}

void LiveSimulation::moveTo(const Point &p)
{
    if (distanceBetween(p, m_position) > 1e-6)
        m_yaw = std::atan2(p.y() - m_position.y(), p.x() - m_position.x());
    m_position = p;
}

Seconds LiveSimulation::stepActivity(Seconds now, Seconds budget)
{
    const Real speed = m_world.home().params.robotSpeed;
    switch (m_activity) {
    case Activity::Idle:
        return 0;
    case Activity::Rest: {
        const Seconds dt = std::clamp(m_activityEnd - now, 0.0, budget);
        if (now + dt >= m_activityEnd - kEpsilon)
            finish(now + dt);
        return dt;
    }
    case Activity::Search: {
        // A random walk from random point to random point inside the region (as the simulator's).
        const Seconds dt = std::clamp(m_activityEnd - now, 0.0, budget);
        Real metres = speed * dt;
        for (int legs = 0; metres > kEpsilon && legs < 16; ++legs) {
            metres -= m_follower.advance(metres);
            if (m_follower.done())
                newSearchLeg();
        }
        moveTo(m_follower.position());
        if (now + dt >= m_activityEnd - kEpsilon)
            finish(now + dt);
        return dt;
    }
    case Activity::Move:
        return stepMove(now, budget);
    }
    return 0;
}

Seconds LiveSimulation::stepMove(Seconds now, Seconds budget)
{
    const Real speed = m_world.home().params.robotSpeed;
    const Seconds dt = m_follower.advance(speed * budget) / speed;
    moveTo(m_follower.position());
    if (m_follower.atCrossing()) {
        const RegionIndex ahead = m_follower.regionAhead();
        if (!m_world.floor().robotAllowedAt(ahead, now + dt)) {
            m_detour = false;
            finish(now + dt); // stop at the door of a barred region
            return dt;
        }
        m_follower.cross();
        m_region = ahead;
        m_visits.push_back({ahead, now + dt});
    }
    if (m_follower.done())
        finish(now + dt);
    return dt;
}

} // namespace musb::robot
