#include "livesimulation.h"

#include "document/plansequence.h"

#include "model/floor.h"
#include "model/geometry.h"
#include "model/home.h"
#include "simulation/simworld.h"

#include <algorithm>
#include <cmath>

namespace musb::robot {

namespace {

constexpr Seconds kEpsilon = 1e-9;

} // namespace

LiveSimulation::LiveSimulation(const SimWorld &world, const SimulationOptions &options, std::uint64_t seed)
    : m_world(world)
    , m_options(options)
    , m_seed(seed)
{
    reset(13.5 * 3600, world.floor().indexOf(world.home().robotStartRegion));
}

LiveSimulation::~LiveSimulation() = default;

void LiveSimulation::reset(Seconds t, RegionIndex robotRegion)
{
    // As musb::Simulator::run does: the same streams of the same seed, the same warm-up.
    m_residents.emplace(m_world, m_options.residents, m_seed);
    m_residents->warmUp(t, m_options.warmup, m_options.tick);
    m_robot.emplace(m_world, robotRegion >= 0 ? robotRegion : 0, m_seed, false);
    m_sightings.clear();
    m_looked = false;
    m_start = t;
    m_ticks = 0;
    m_time = t;
    m_carry = 0;
    m_orders.clear();
    m_current.reset();
    m_detour = false;
    m_waited = false;
    m_step = 0;
}

void LiveSimulation::advance(Seconds dt)
{
    if (!m_looked) { // at the start, with the orders (and so the queried residents) given since reset
        detect();
        m_looked = true;
    }
    m_carry += dt;
    while (m_carry >= m_options.tick - kEpsilon) {
        tick();
        m_carry -= m_options.tick;
    }
}

void LiveSimulation::tick()
{
    const Seconds t = m_time;
    const Seconds next = m_start + static_cast<double>(++m_ticks) * m_options.tick;
    m_residents->update(t, next - t);
    m_robot->advance(t, next - t, *this);
    m_time = next;
    detect();
}

void LiveSimulation::detect()
{
    for (const SimSighting &s : m_residents->sense(m_robot->position(), m_time, m_robot->sensingLevel())) {
        const bool found = m_residents->find(s);
        if (found) // the robot stops for them and then goes on with its orders: the app replans
            m_robot->interact(m_time, m_options.interaction, true);
        if (s.fresh || found)
            m_sightings.push_back({s.resident, s.region, m_time, s.available, found});
    }
}

std::vector<LiveSimulation::Sighting> LiveSimulation::takeSightings()
{
    return std::exchange(m_sightings, {});
}

void LiveSimulation::follow(const ReceivedPlan &plan)
{
    stop();
    m_residents->setQueried(plan.queried);
    m_dt = plan.dt;
    for (size_t i = 0; i < plan.sequences.size(); ++i) {
        const ReceivedPlan::Sequence &s = plan.sequences[i];
        Order o;
        o.region = s.region;
        o.planned = true;
        o.firstStep = s.firstStep;
        o.steps = s.steps;
        switch (s.kind) {
        case ActionKind::Rest:
            o.command = RobotCommand::rest(s.steps * plan.dt);
            break;
        case ActionKind::Search:
            // The room's sweep, as nav2 drives it (RoomSweep), within the plan's steps for it: the
            // robot then waits until they are over, or is cut short at their end.
            o.command = RobotCommand::sweep();
            o.searchFor = s.steps * plan.dt;
            break;
        case ActionKind::Drive:
            if (s.connector >= 0) {
                if (const DrivePath *ride = m_world.floor().drive(s.region, s.to, s.connector)) {
                    o.point = ride->path[ride->rideVertex];
                    o.isPoint = true;
                    o.planned = false;
                }
                break;
            }
            // Into a room to search: the drive ends at its door, and the sweep starts there.
            o.command = doc::drivesInToSearch(plan.sequences, i) ? RobotCommand::enter(s.to) : RobotCommand::drive(s.to);
            break;
        }
        if (s.connector >= 0 && !o.isPoint)
            continue; // a ride the home does not have (checked on reading): nothing to do
        m_orders.push_back(o);
    }
    m_step = 0;
}

void LiveSimulation::followPoses(const std::vector<Point> &poses)
{
    stop();
    for (size_t i = 0; i < poses.size(); ++i) {
        Order o;
        o.point = poses[i];
        o.isPoint = true;
        o.firstStep = static_cast<int>(i);
        m_orders.push_back(o);
    }
}

void LiveSimulation::followCommands(const std::vector<RobotCommand> &commands, const std::vector<int> &queried)
{
    stop();
    m_residents->setQueried(queried);
    for (const RobotCommand &command : commands) {
        Order o;
        o.command = command;
        m_orders.push_back(o);
    }
}

void LiveSimulation::stop()
{
    m_step = planStep();
    m_orders.clear();
    m_current.reset();
    m_robot->halt(m_time);
    m_detour = false;
}

void LiveSimulation::board()
{
    stop();
    m_robot->board(m_time);
}

void LiveSimulation::alight(RegionIndex region, const Point &door)
{
    m_robot->alight(region, door, m_time);
}

int LiveSimulation::planStep() const
{
    if (!m_current || !m_current->planned)
        return m_step;
    const int steps = static_cast<int>(std::floor((m_time - m_orderStart) / m_dt));
    return m_current->firstStep + std::min(m_current->steps - 1, steps);
}

int LiveSimulation::posesRemaining() const
{
    const bool underWay = !m_robot->idle() && m_current && m_current->isPoint;
    return static_cast<int>(std::count_if(m_orders.begin(), m_orders.end(), [](const Order &o) { return o.isPoint; }))
           + (underWay ? 1 : 0);
}

Real LiveSimulation::distanceRemaining() const
{
    Real sum = 0;
    Point at = m_robot->position();
    if (!m_robot->idle() && m_current && m_current->isPoint) {
        sum += distance(at, m_current->point);
        at = m_current->point;
    }
    for (const Order &o : m_orders)
        if (o.isPoint) {
            sum += distance(at, o.point);
            at = o.point;
        }
    return sum;
}

bool LiveSimulation::next(SimRobot &robot, Seconds now)
{
    if (m_detour && robot.region() != m_current->region)
        m_detour = false; // stopped at a barred door: wait out the order's steps, then try again
    if (m_current && m_current->planned && !m_detour && !m_waited) {
        // The robot keeps to the plan's clock (Δt steps, as the planner counts them): done early,
        // it waits where it is until the order's steps are over.
        m_waited = true;
        const Seconds due = m_orderStart + m_current->steps * m_dt;
        if (now < due - kEpsilon && robot.start(RobotCommand::rest(due - now), now))
            return true;
    }
    if (m_orders.empty())
        return false;
    startOrder(robot, now);
    return true;
}

void LiveSimulation::startOrder(SimRobot &robot, Seconds now)
{
    const Order o = m_orders.front();
    m_step = planStep();
    m_current = o;
    m_orderStart = now;
    m_waited = false;
    if (o.isPoint) {
        m_orders.pop_front();
        m_waited = !robot.goToPoint(o.point, now);
        return;
    }
    const bool drive = o.command.kind == RobotCommand::Kind::Drive || o.command.kind == RobotCommand::Kind::Enter;
    if (!drive && o.region >= 0 && robot.region() != o.region && !m_detour) {
        // Rest or search where the plan says (the robot may come from an earlier plan): go there first.
        m_detour = robot.start(RobotCommand::goTo(o.region), now);
        if (m_detour)
            return;
    }
    m_detour = false;
    m_orders.pop_front();
    bool started = false;
    if (drive && robot.region() == o.command.target)
        started = false; // already there
    else if (o.command.kind == RobotCommand::Kind::Sweep && o.searchFor > 0)
        started = robot.sweep(now, o.searchFor);
    else
        started = robot.start(o.command, now);
    m_waited = !started; // an order that cannot be done is skipped, not waited for
}

} // namespace musb::robot
