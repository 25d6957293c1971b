#include "simulator.h"

#include "floor.h"
#include "geometry.h"
#include "home.h"
#include "simworld.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace musb {

namespace {

constexpr Seconds kTimeEpsilon = 1e-9;
constexpr int kMaxCommandsPerTick = 16; ///< a strategy answering only no-ops cannot hang a run

} // namespace

SimulationOptions SimulationOptions::forHome(const Home &home)
{
    SimulationOptions options;
    options.residents.pMiss = 1 - home.params.pA;
    return options;
}

double SimulationResult::successRate() const
{
    return query.residents.empty() ? 0.0
                                   : static_cast<double>(found.size()) / query.residents.size();
}

std::vector<double> SimulationResult::searchTimesMinutes() const
{
    std::vector<double> minutes;
    for (const SimFound &f : found)
        minutes.push_back((f.time - query.start) / 60);
    return minutes;
}

double SimulationResult::meanSearchTimeMinutes() const
{
    const std::vector<double> minutes = searchTimesMinutes();
    if (minutes.empty())
        return std::numeric_limits<double>::quiet_NaN();
    return std::accumulate(minutes.begin(), minutes.end(), 0.0) / minutes.size();
}

Simulator::Simulator(const SimWorld &world, SimQuery query, const SimulationOptions &options,
                     std::uint64_t seed)
    : m_world(world)
    , m_query(std::move(query))
    , m_options(options)
    , m_random(mixSeed(seed, 1))
{
    const int n = world.residentCount();
    m_residents.reserve(static_cast<size_t>(n));
    // Each resident has its own stream, so residents live the same day whatever the robot does.
    for (int i = 0; i < n; ++i)
        m_residents.emplace_back(world, i, options.residents, mixSeed(seed, 1000 + static_cast<std::uint64_t>(i)));
    m_queriedRank.assign(static_cast<size_t>(n), -1);
    for (size_t k = 0; k < m_query.residents.size(); ++k)
        m_queriedRank[static_cast<size_t>(m_query.residents[k])] = static_cast<int>(k);
    m_found.assign(static_cast<size_t>(n), false);
    m_sighting.assign(static_cast<size_t>(n), -1);
}

Simulator::~Simulator() = default;

void Simulator::updateResidents(Seconds t, Seconds dt)
{
    for (ResidentAgent &r : m_residents)
        if (!m_world.resident(r.index()).absent)
            r.update(t, dt);
}

void Simulator::warmUp()
{
    // The residents live their day from warmup before t0, so that t0 finds them mid-day.
    const Seconds warmStart = std::max(0.0, m_query.start - m_options.warmup);
    for (ResidentAgent &r : m_residents)
        if (!m_world.resident(r.index()).absent)
            r.start(warmStart);
    for (long k = 0;; ++k) {
        const Seconds t = warmStart + static_cast<double>(k) * m_options.tick;
        if (t >= m_query.start - kTimeEpsilon)
            break;
        updateResidents(t, std::min(m_options.tick, m_query.start - t));
    }
}

SimulationResult Simulator::run(Strategy &strategy)
{
    m_strategy = &strategy;
    m_result = SimulationResult();
    m_result.query = m_query;
    warmUp();
    m_position = m_world.floor().rep(m_query.from);
    m_region = m_query.from;
    m_seen = m_query.seen;
    m_nextFrame = m_query.start;
    detect(m_query.start);
    record(m_query.start);

    // Ticks counted from t0 (not summed), so that times stay exact.
    Seconds t = m_query.start;
    for (long k = 1; t < m_query.deadline - kTimeEpsilon && m_result.found.size() < m_query.residents.size(); ++k) {
        const Seconds next = std::min(m_query.start + static_cast<double>(k) * m_options.tick, m_query.deadline);
        updateResidents(t, next - t);
        advanceRobot(t, next - t);
        t = next;
        detect(t);
        record(t);
    }
    m_result.end = t;
    if (m_activity != Activity::Idle)
        finishActivity(t, false);
    m_result.plans = strategy.plans();
    m_result.planMs = strategy.planMilliseconds();
    m_strategy = nullptr;
    return std::move(m_result);
}

RobotView Simulator::view(Seconds t) const
{
    RobotView v;
    v.time = t;
    v.deadline = m_query.deadline;
    v.region = m_region;
    v.position = m_position;
    for (int r : m_query.residents)
        if (!m_found[static_cast<size_t>(r)])
            v.remaining.push_back(r);
    v.detections = &m_seen;
    return v;
}

void Simulator::detect(Seconds t)
{
    // Every resident within the sensing range, with a line of sight inside the floor.
    const Floor &floor = m_world.floor();
    const Real range = m_world.home().params.sensingRange;
    for (ResidentAgent &agent : m_residents) {
        const size_t i = static_cast<size_t>(agent.index());
        if (m_world.resident(agent.index()).absent)
            continue;
        if (distance(m_position, agent.position()) > range || !floor.insideFloor(m_position, agent.position())) {
            m_sighting[i] = -1;
            continue;
        }
        sight(agent, t);
        if (m_queriedRank[i] >= 0 && !m_found[i] && agent.available(t))
            find(agent, t);
    }
}

void Simulator::sight(const ResidentAgent &agent, Seconds t)
{
    // One detection per sighting: while in view in the same region, only its time moves on.
    const size_t i = static_cast<size_t>(agent.index());
    const int s = m_sighting[i];
    if (s >= 0 && m_result.detections[static_cast<size_t>(s)].region == agent.region()) {
        m_result.detections[static_cast<size_t>(s)].last = t;
        m_seen[m_query.seen.size() + static_cast<size_t>(s)].time = t; // after the prior ones
        return;
    }
    m_sighting[i] = static_cast<int>(m_result.detections.size());
    m_result.detections.push_back({agent.index(), agent.region(), t, t, agent.available(t), m_queriedRank[i] >= 0});
    m_seen.push_back({m_world.home().residents[i].id, m_world.floor().regionId(agent.region()), t});
}

void Simulator::find(const ResidentAgent &agent, Seconds t)
{
    // Found: the robot stops for the interaction, and the strategy hears of it.
    m_found[static_cast<size_t>(agent.index())] = true;
    m_result.found.push_back({agent.index(), agent.region(), t, agent.position(), m_position});
    m_resume = m_strategy->found(view(t), agent.index()) && m_resume;
    const Seconds begin = std::max(m_interactUntil, t);
    m_interactUntil = begin + m_options.interaction;
    m_result.actions.push_back({SimAction::Kind::Interact, begin, m_interactUntil, m_region, -1, true});
}

void Simulator::record(Seconds t)
{
    if (m_options.recordPath)
        m_result.robotPath.push_back(m_position);
    if (m_options.traceInterval <= 0 || t < m_nextFrame - kTimeEpsilon)
        return;
    m_nextFrame += m_options.traceInterval;
    TraceFrame frame;
    frame.time = t;
    frame.robot = m_position;
    frame.robotRegion = m_region;
    for (const ResidentAgent &agent : m_residents) {
        frame.residents.push_back(agent.position());
        frame.residentRegions.push_back(agent.region());
    }
    m_result.trace.push_back(std::move(frame));
}

void Simulator::advanceRobot(Seconds t, Seconds budget)
{
    Seconds used = 0;
    int commands = 0;
    while (budget - used > kTimeEpsilon) {
        const Seconds now = t + used;
        if (m_interactUntil > now + kTimeEpsilon) {
            used += std::min(budget - used, m_interactUntil - now);
            if (m_interactUntil <= t + used + kTimeEpsilon) {
                if (!m_resume && m_activity != Activity::Idle)
                    finishActivity(t + used, false);
                m_resume = true;
            }
            continue;
        }
        if (m_activity == Activity::Idle) {
            if (++commands > kMaxCommandsPerTick)
                return; // the strategy gave nothing to do: the robot stands still this tick
            startCommand(m_strategy->next(view(now)), now);
            continue;
        }
        used += stepActivity(now, budget - used);
    }
}

bool Simulator::startCommand(const RobotCommand &command, Seconds now)
{
    const Floor &floor = m_world.floor();
    const Home &home = m_world.home();
    switch (command.kind) {
    case RobotCommand::Kind::Rest:
        if (command.duration <= kTimeEpsilon)
            return false;
        m_activity = Activity::Rest;
        m_activityEnd = now + command.duration;
        m_action = m_result.actions.size();
        m_result.actions.push_back({SimAction::Kind::Rest, now, m_activityEnd, m_region, -1, true});
        return true;
    case RobotCommand::Kind::Search:
        if (!floor.robotAllowedAt(m_region, now))
            return false; // SPEC §3: never search where the robot is barred
        m_activity = Activity::Search;
        m_activityEnd = now + floor.area(m_region) * home.params.searchSecondsPerM2;
        m_action = m_result.actions.size();
        m_result.actions.push_back({SimAction::Kind::Search, now, m_activityEnd, m_region, -1, true});
        newSearchLeg();
        return true;
    case RobotCommand::Kind::Drive:
        if (floor.drive(m_region, command.target)) {
            m_hops.clear();
            startDrive(command.target, now);
            return true;
        }
        [[fallthrough]]; // not a neighbour: go there along the shortest route
    case RobotCommand::Kind::GoTo: {
        if (command.target < 0 || command.target == m_region)
            return false;
        std::vector<RegionIndex> route = m_world.navigator().route(m_region, command.target, now);
        if (route.size() < 2)
            return false;
        m_hops.assign(route.begin() + 2, route.end());
        startDrive(route[1], now);
        return true;
    }
    }
    return false;
}

void Simulator::startDrive(RegionIndex to, Seconds now)
{
    m_follower = PathFollower(m_world.navigator().drive(m_region, to, m_position));
    m_follower.setTrail(m_options.recordPath ? &m_result.robotPath : nullptr);
    m_activity = Activity::Drive;
    m_action = m_result.actions.size();
    m_result.actions.push_back({SimAction::Kind::Drive, now, now, m_region, to, true});
}

void Simulator::newSearchLeg()
{
    Route route;
    route.append(m_position, m_region);
    const Point target = m_world.randomPointIn(m_region, m_random);
    route.append(m_world.floor().pathInside(m_region, m_position, target), m_region);
    route.append(target, m_region);
    m_follower = PathFollower(std::move(route));
    m_follower.setTrail(m_options.recordPath ? &m_result.robotPath : nullptr);
}

void Simulator::finishActivity(Seconds now, bool completed)
{
    SimAction &action = m_result.actions[m_action];
    action.end = now;
    action.completed = completed;
    m_activity = Activity::Idle;
    if (!completed)
        m_hops.clear();
}

Seconds Simulator::stepActivity(Seconds now, Seconds budget)
{
    switch (m_activity) {
    case Activity::Idle:
        return 0;
    case Activity::Rest: {
        const Seconds dt = std::min(budget, m_activityEnd - now);
        if (now + dt >= m_activityEnd - kTimeEpsilon)
            finishActivity(m_activityEnd, true);
        return dt;
    }
    case Activity::Search:
        return stepSearch(now, budget);
    case Activity::Drive:
        return stepDrive(now, budget);
    }
    return 0;
}

Seconds Simulator::stepSearch(Seconds now, Seconds budget)
{
    // The local search: a random walk from random point to random point inside the region.
    const Seconds dt = std::min(budget, m_activityEnd - now);
    Real metres = m_world.home().params.robotSpeed * dt;
    for (int legs = 0; metres > kTimeEpsilon && legs < 16; ++legs) {
        metres -= m_follower.advance(metres);
        if (m_follower.done())
            newSearchLeg();
    }
    m_position = m_follower.position();
    if (now + dt >= m_activityEnd - kTimeEpsilon)
        finishActivity(m_activityEnd, true);
    return dt;
}

Seconds Simulator::stepDrive(Seconds now, Seconds budget)
{
    const Real speed = m_world.home().params.robotSpeed;
    const Seconds dt = m_follower.advance(speed * budget) / speed;
    m_position = m_follower.position();
    if (m_follower.atCrossing()) {
        const RegionIndex ahead = m_follower.regionAhead();
        if (!m_world.floor().robotAllowedAt(ahead, now + dt)) {
            finishActivity(now + dt, false); // stop at the door of a barred region
            return dt;
        }
        m_follower.cross();
        m_region = ahead;
        m_result.visits.push_back({ahead, now + dt});
    }
    if (m_follower.done()) {
        finishActivity(now + dt, true);
        if (!m_hops.empty()) { // the next drive of a GoTo
            const RegionIndex next = m_hops.front();
            m_hops.erase(m_hops.begin());
            startDrive(next, now + dt);
        }
    }
    return dt;
}

} // namespace musb
