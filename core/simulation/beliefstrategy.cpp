#include "simulation/beliefstrategy.h"

#include "model/floor.h"
#include "model/home.h"
#include "simulation/simworld.h"

#include <algorithm>
#include <numeric>

namespace musb {

BeliefStrategy::BeliefStrategy(const SimWorld &world, BeliefPlanner &planner, const StrategyContext &context)
    : m_world(world)
    , m_planner(planner)
    , m_deadline(context.deadline)
    , m_looks(planner.noLooks())
{}

double BeliefStrategy::planMilliseconds() const
{
    return std::accumulate(m_planDurations.begin(), m_planDurations.end(), 0.0);
}

void BeliefStrategy::settle(const RobotView &view)
{
    // What the command just finished taught the robot.
    switch (m_phase) {
    case Phase::Idle:
        break;
    case Phase::Driving:
        if (view.region == m_hopTo)
            m_planner.recordPasses({m_hopFrom, m_hopTo}, view.time, m_looks, m_hopTo != m_target);
        else
            m_replan = true; // stopped short (a barred region ahead)
        break;
    case Phase::Searching: {
        const Seconds end = m_cut >= 0 ? m_cut : view.time;
        const Search &search = m_searches.back();
        m_planner.recordSearch(search.region, search.start, search.seconds, end, m_looks);
        m_replan = true; // SPEC §13: after every search
        break;
    }
    case Phase::Waiting:
        m_replan = true;
        break;
    case Phase::Holding: // in place until the appointment ends: the plan stands
        break;
    }
    m_phase = Phase::Idle;
    m_cut = -1;
}

bool BeliefStrategy::newSighting(const RobotView &view)
{
    // A sighting of a resident still wanted (seen while unavailable): the belief changed.
    const std::vector<Detection> &seen = *view.detections;
    bool wanted = false;
    for (size_t i = m_seenCount; i < seen.size(); ++i)
        for (int r : view.remaining)
            wanted = wanted || m_world.home().residents[static_cast<size_t>(r)].id == seen[i].resident;
    m_seenCount = seen.size();
    return wanted;
}

void BeliefStrategy::replan(const RobotView &view)
{
    m_replan = false;
    m_planTimes.push_back(view.time);
    const BeliefPlan plan =
        m_planner.plan(view.remaining, view.time, m_deadline, view.region, *view.detections, m_looks);
    m_planDurations.push_back(plan.ms);
    m_route.clear();
    m_target = -1;
    m_waitUntil = m_deadline;
    if (plan.steps.empty())
        return;
    const BeliefStep &first = plan.steps.front();
    if (first.kind == BeliefStep::Kind::Wait) {
        m_waitUntil = first.end;
        return;
    }
    m_target = first.region;
    m_searchAt = first.waits ? first.arrive : 0;
    m_route = m_target == view.region ? std::vector<RegionIndex>{m_target}
                                      : m_world.navigator().route(view.region, m_target, view.time);
    if (m_route.empty()) { // not reachable now after all: wait a moment
        m_target = -1;
        m_waitUntil = std::min(m_deadline, view.time + m_world.home().params.dt);
    }
}

RobotCommand BeliefStrategy::next(const RobotView &view)
{
    settle(view);
    if (newSighting(view))
        m_replan = true;
    if (m_replan)
        replan(view);
    if (m_target < 0) {
        m_phase = Phase::Waiting;
        return RobotCommand::rest(std::max(m_waitUntil - view.time, m_world.home().params.dt));
    }
    if (m_searchAt > view.time) { // a wait for an appointment's end: outside her door, not to disturb
        const bool there = view.region == m_target;
        const bool atDoor = m_route.size() >= 2 && view.region == m_route[m_route.size() - 2];
        const Seconds enter = there ? m_searchAt : m_searchAt - m_planner.travelTime(view.region, m_target);
        if ((there || atDoor) && view.time < enter - 1e-6) {
            m_phase = Phase::Holding;
            return RobotCommand::rest(enter - view.time);
        }
    }
    if (view.region == m_target) {
        m_phase = Phase::Searching;
        m_searches.push_back({m_target, view.time, view.position, m_planner.sweepTime(m_target, view.position)});
        m_target = -1;
        m_replan = true;
        return RobotCommand::sweep(); // the room swept as nav2 would (RoomSweep), not a random walk
    }
    const auto here = std::find(m_route.begin(), m_route.end(), view.region);
    if (here == m_route.end() || here + 1 == m_route.end()) { // off the route: plan from here
        replan(view);
        if (m_target < 0 || view.region == m_target)
            return next(view);
        m_route = m_world.navigator().route(view.region, m_target, view.time);
        if (m_route.size() < 2)
            return RobotCommand::rest(m_world.home().params.dt);
        return hop(view.region, m_route[1]);
    }
    return hop(view.region, *(here + 1));
}

RobotCommand BeliefStrategy::hop(RegionIndex from, RegionIndex to)
{
    m_phase = Phase::Driving;
    m_hopFrom = from;
    m_hopTo = to;
    // Into the room to search: it is swept from its door, not from rep (as nav2 does it).
    return to == m_target ? RobotCommand::enter(to) : RobotCommand::drive(to);
}

bool BeliefStrategy::found(const RobotView &view, int)
{
    m_replan = true; // SPEC §13: after every detection
    if (m_phase == Phase::Searching)
        m_cut = view.time;
    return m_phase == Phase::Driving; // finish the drive under way; a search or wait ends here
}

} // namespace musb
