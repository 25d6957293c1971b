#include "simulation/simrobot.h"

#include "model/floor.h"
#include "model/geometry.h"
#include "model/home.h"
#include "planning/roomsweep.h"
#include "simulation/simworld.h"

#include <boost/geometry/algorithms/covered_by.hpp>

#include <algorithm>
#include <cmath>

namespace musb {

namespace {

constexpr Seconds kTimeEpsilon = 1e-9;
constexpr int kMaxCommandsPerTick = 16; ///< a commander answering only no-ops cannot hang a tick
constexpr int kMaxStallsPerTick = 16;   ///< nor can an activity that does not move on

} // namespace

SimRobot::SimRobot(const SimWorld &world, RegionIndex region, std::uint64_t seed, bool recordPath)
    : m_world(&world)
    , m_random(mixSeed(seed, 1))
    , m_recordPath(recordPath)
    , m_position(world.floor().rep(region))
    , m_region(region)
{
}

Real SimRobot::yaw() const
{
    return std::atan2(m_heading.y(), m_heading.x());
}

void SimRobot::record()
{
    if (m_recordPath)
        m_path.push_back(m_position);
}

void SimRobot::interact(Seconds t, Seconds duration, bool resume)
{
    m_resume = resume && m_resume;
    const Seconds begin = std::max(m_interactUntil, t);
    m_interactUntil = begin + duration;
    m_actions.push_back({SimAction::Kind::Interact, begin, m_interactUntil, m_region, -1, true});
}

void SimRobot::advance(Seconds t, Seconds budget, Commander &commander)
{
    Seconds used = 0;
    int commands = 0;
    int stalls = 0;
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
            if (++commands > kMaxCommandsPerTick || !commander.next(*this, now))
                return; // nothing (more) to do: the robot stands still this tick
            continue;
        }
        const Seconds dt = stepActivity(now, budget - used);
        if (dt <= kTimeEpsilon && m_activity != Activity::Idle && ++stalls > kMaxStallsPerTick)
            return; // stuck (a move that cannot finish): try again next tick
        used += dt;
    }
}

bool SimRobot::start(const RobotCommand &command, Seconds now)
{
    const Floor &floor = m_world->floor();
    switch (command.kind) {
    case RobotCommand::Kind::Rest:
        if (command.duration <= kTimeEpsilon)
            return false;
        m_activity = Activity::Rest;
        m_activityEnd = now + command.duration;
        m_action = m_actions.size();
        m_actions.push_back({SimAction::Kind::Rest, now, m_activityEnd, m_region, -1, true});
        return true;
    case RobotCommand::Kind::Search:
        return search(now, floor.area(m_region) * m_world->home().params.searchSecondsPerM2);
    case RobotCommand::Kind::Sweep:
        return sweep(now);
    case RobotCommand::Kind::Enter:
    case RobotCommand::Kind::Drive:
        if (m_world->navigator().hop(m_region, command.target, now)) {
            m_hops.clear();
            return startDrive(command.target, now, command.kind == RobotCommand::Kind::Enter);
        }
        [[fallthrough]]; // not a neighbour: go there along the shortest route
    case RobotCommand::Kind::GoTo:
        return goTo(command.target, now);
    case RobotCommand::Kind::Approach:
        return goToPoint(command.point, now);
    }
    return false;
}

bool SimRobot::search(Seconds now, Seconds duration)
{
    if (duration <= kTimeEpsilon || !m_world->floor().robotAllowedAt(m_region, now))
        return false; // SPEC §3: never search where the robot is barred
    m_activity = Activity::Search;
    m_activityEnd = now + duration;
    m_action = m_actions.size();
    m_actions.push_back({SimAction::Kind::Search, now, m_activityEnd, m_region, -1, true});
    m_sweeping = false;
    newSearchLeg();
    return true;
}

bool SimRobot::sweep(Seconds now, Seconds atMost)
{
    if (!m_world->floor().robotAllowedAt(m_region, now))
        return false;
    const Parameters &params = m_world->home().params;
    const std::vector<Point> points = m_world->sweeps().route(m_region, m_position);
    Route route;
    for (const Point &p : points)
        route.append(p, m_region);
    m_follower = PathFollower(std::move(route));
    m_follower.setTrail(m_recordPath ? &m_path : nullptr);
    m_activity = Activity::Search;
    m_activityEnd = now + std::min(RoomSweep::length(points) / params.robotSpeed, atMost);
    m_action = m_actions.size();
    m_actions.push_back({SimAction::Kind::Search, now, m_activityEnd, m_region, -1, true});
    m_sweeping = true;
    return true;
}

bool SimRobot::goTo(RegionIndex target, Seconds now)
{
    if (target < 0 || target == m_region)
        return false;
    std::vector<RegionIndex> route = m_world->navigator().route(m_region, target, now);
    if (route.size() < 2)
        return false;
    m_hops.assign(route.begin() + 2, route.end());
    return startDrive(route[1], now);
}

bool SimRobot::goToPoint(const Point &target, Seconds now)
{
    const Floor &floor = m_world->floor();
    const RegionIndex region = boost::geometry::covered_by(target, floor.polygon(m_region))
                                   ? m_region
                                   : floor.regionAt(target, floor.level(m_region));
    if (region < 0)
        return false; // off the floor
    m_point = target;
    if (region == m_region) {
        startApproach(now);
        return true;
    }
    if (goTo(region, now))
        return true;
    m_point.reset();
    return false;
}

void SimRobot::halt(Seconds now)
{
    if (m_activity != Activity::Idle)
        finishActivity(now, false);
}

void SimRobot::board(Seconds now)
{
    halt(now);
    m_hops.clear();
    m_point.reset();
    m_aboard = true;
}

void SimRobot::alight(RegionIndex region, const Point &p, Seconds now)
{
    m_aboard = false;
    m_region = region;
    moveTo(p);
    m_visits.push_back({region, now});
}

int SimRobot::sensingLevel() const
{
    if (m_aboard)
        return -1;
    if (m_activity == Activity::Drive && m_follower.inTransit())
        return -1;
    return m_world->floor().level(m_region);
}

bool SimRobot::startDrive(RegionIndex to, Seconds now, bool stopInside)
{
    const DrivePath *drive = m_world->navigator().hop(m_region, to, now);
    if (!drive) { // a lift gone out of service since the route was made
        m_hops.clear();
        m_point.reset();
        return false;
    }
    m_stopInside = stopInside;
    // Each ride waits for the cabin as long as an exponential draw with the lift's mean (SPEC §14).
    const Seconds wait = drive->isRide() ? m_random.exponential(drive->waitSeconds) : 0;
    m_follower = PathFollower(m_world->navigator().drive(*drive, m_position, wait));
    m_follower.setTrail(m_recordPath ? &m_path : nullptr);
    m_activity = Activity::Drive;
    m_action = m_actions.size();
    m_actions.push_back({SimAction::Kind::Drive, now, now, m_region, to, true});
    return true;
}

void SimRobot::startApproach(Seconds now)
{
    // The last leg to a point: inside the region the drives ended in.
    Route route;
    route.append(m_position, m_region);
    route.append(m_world->floor().pathInside(m_region, m_position, *m_point), m_region);
    route.append(*m_point, m_region);
    m_point.reset();
    m_follower = PathFollower(std::move(route));
    m_follower.setTrail(m_recordPath ? &m_path : nullptr);
    m_activity = Activity::Drive;
    m_action = m_actions.size();
    m_actions.push_back({SimAction::Kind::Drive, now, now, m_region, m_region, true});
}

void SimRobot::newSearchLeg()
{
    Route route;
    route.append(m_position, m_region);
    const Point target = m_world->randomPointIn(m_region, m_random);
    route.append(m_world->floor().pathInside(m_region, m_position, target), m_region);
    route.append(target, m_region);
    m_follower = PathFollower(std::move(route));
    m_follower.setTrail(m_recordPath ? &m_path : nullptr);
}

void SimRobot::finishActivity(Seconds now, bool completed)
{
    SimAction &action = m_actions[m_action];
    action.end = now;
    action.completed = completed;
    m_activity = Activity::Idle;
    if (!completed) {
        m_hops.clear();
        m_point.reset();
    }
}

void SimRobot::moveTo(const Point &p)
{
    if (distance(p, m_position) > 1e-6)
        m_heading = Point(p.x() - m_position.x(), p.y() - m_position.y());
    m_position = p;
}

Seconds SimRobot::stepActivity(Seconds now, Seconds budget)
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

Seconds SimRobot::stepSearch(Seconds now, Seconds budget)
{
    // The local search: a random walk from random point to random point inside the region, or
    // the sweep's route.
    const Seconds dt = std::min(budget, m_activityEnd - now);
    Real metres = m_world->home().params.robotSpeed * dt;
    for (int legs = 0; metres > kTimeEpsilon && legs < 16; ++legs) {
        metres -= m_follower.advance(metres);
        if (m_follower.done() && !m_sweeping)
            newSearchLeg();
    }
    moveTo(m_follower.position());
    if (now + dt >= m_activityEnd - kTimeEpsilon || (m_sweeping && m_follower.done()))
        finishActivity(m_activityEnd, true);
    return dt;
}

Seconds SimRobot::stepDrive(Seconds now, Seconds budget)
{
    const Real speed = m_world->home().params.robotSpeed;
    const Seconds dt = m_follower.advance(speed * budget) / speed;
    moveTo(m_follower.position());
    if (m_follower.atCrossing()) {
        const RegionIndex ahead = m_follower.regionAhead();
        if (!m_world->floor().robotAllowedAt(ahead, now + dt)) {
            finishActivity(now + dt, false); // stop at the door of a barred region
            return dt;
        }
        m_follower.cross();
        m_region = ahead;
        m_visits.push_back({ahead, now + dt});
        if (m_stopInside) {
            m_stopInside = false;
            finishActivity(now + dt, true);
            return dt;
        }
    }
    if (m_follower.done()) {
        finishActivity(now + dt, true);
        if (!m_hops.empty()) { // the next drive of a GoTo
            const RegionIndex next = m_hops.front();
            m_hops.erase(m_hops.begin());
            if (!startDrive(next, now + dt))
                m_actions.back().completed = false;
        } else if (m_point) {
            startApproach(now + dt);
        }
    }
    return dt;
}

} // namespace musb
