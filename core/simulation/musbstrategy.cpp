#include "simulation/musbstrategy.h"

#include "planning/backwardinduction.h"
#include "planning/cputime.h"
#include "model/error.h"
#include "model/floor.h"
#include "model/home.h"
#include "simulation/simworld.h"
#include "planning/transitionsystem.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>

namespace musb {

namespace {

constexpr Seconds kSlack = 1e-6;

} // namespace

MusbStrategy::MusbStrategy(const SimWorld &world, Planner &planner, const StrategyContext &context,
                           MusbOptions options)
    : m_world(world)
    , m_planner(planner)
    , m_options(std::move(options))
    , m_deadline(context.deadline)
{
    if (m_options.memory > 0) {
        const Floor &floor = world.floor();
        m_system = std::make_unique<TransitionSystem>(floor, world.home().params);
        m_induction = std::make_unique<BackwardInduction>(*m_system);
        m_lookTime.assign(static_cast<size_t>(floor.regionCount()), -std::numeric_limits<Seconds>::infinity());
        m_lookCoverage.assign(static_cast<size_t>(floor.regionCount()), 0);
    }
}

MusbStrategy::~MusbStrategy() = default;

void MusbStrategy::look(RegionIndex r, Seconds t, Real coverage)
{
    // Keep whichever look leaves less to find now.
    if (1 - coverage <= memoryFactor(r, t)) {
        m_lookTime[static_cast<size_t>(r)] = t;
        m_lookCoverage[static_cast<size_t>(r)] = coverage;
    }
}

Real MusbStrategy::memoryFactor(RegionIndex r, Seconds t) const
{
    const Seconds since = std::max(0.0, t - m_lookTime[static_cast<size_t>(r)]);
    return 1 - m_lookCoverage[static_cast<size_t>(r)] * std::exp(-since / m_options.memory);
}

void MusbStrategy::solveWithMemory()
{
    const auto started = std::chrono::steady_clock::now();
    const Floor &floor = m_world.floor();
    const Parameters &params = m_world.home().params;
    Plan &plan = *m_plan;
    Matrix reward = plan.regionLikelihood;
    BackwardInduction::Mask allowed(plan.steps, floor.regionCount());
    for (int i = 0; i < plan.steps; ++i) {
        const Seconds t = plan.query.start + i * plan.dt;
        for (RegionIndex r = 0; r < floor.regionCount(); ++r) {
            reward(i, r) *= memoryFactor(r, t);
            allowed(i, r) = floor.robotAllowedAt(r, t) ? 1 : 0;
        }
    }
    m_induction->solve(reward, allowed, {params.gamma, params.cooldown, params.hDrives},
                       closedRides(*m_system, floor, plan.query.start, plan.dt, plan.steps));
    const int s0 = m_system->idleState(plan.from);
    if (!std::isfinite(m_induction->value(s0)))
        return; // keep the plain plan
    std::vector<int> actions;
    m_induction->extract(s0, actions);
    std::vector<Real> rewards;
    m_induction->rewards(actions, reward, rewards);
    plan.actions.clear();
    for (size_t i = 0; i < actions.size(); ++i) {
        const TransitionSystem::Action &a = m_system->action(actions[i]);
        const int connector = a.kind == ActionKind::Drive ? floor.drives(a.from)[static_cast<size_t>(a.drive)].connector : -1;
        plan.actions.push_back({static_cast<int>(i), plan.query.start + static_cast<Seconds>(i) * plan.dt, a.kind,
                                a.region, a.to, a.phase, a.length, rewards[i], connector});
    }
    plan.value = m_induction->value(s0);
    plan.visits.clear(); // they described the plan before the memory; only the actions are used
    plan.waypoints.clear();
    plan.track.clear();
    plan.planMs += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
}

void MusbStrategy::arrived(const RobotView &view)
{
    // Standing at rep(R) the robot sees the disc of its sensing range.
    const Real range = m_world.home().params.sensingRange;
    look(view.region, view.time, std::min(1.0, std::numbers::pi * range * range / m_world.floor().area(view.region)));
    m_lastRegion = view.region;
}

bool MusbStrategy::found(const RobotView &, int)
{
    m_replan = true;
    return m_driving; // SPEC: mid-drive, finish the drive first; otherwise plan again right after
}

bool MusbStrategy::replan(const RobotView &view)
{
    if (view.remaining.empty() || view.time >= m_deadline - kSlack)
        return false;
    const Precomputation &pre = m_world.precomputation();
    Query query;
    for (int r : view.remaining)
        query.find.push_back(pre.home().residents[static_cast<size_t>(r)].id);
    query.start = view.time;
    query.deadline = m_deadline;
    query.from = pre.floor().regionId(view.region);
    query.date = pre.date();
    query.seen = *view.detections;
    const double cpu = threadCpuMilliseconds();
    try {
        m_plan = m_planner.plan(query);
    } catch (const InputError &) {
        m_plan.reset(); // e.g. nothing allowed from here right now: wait and try again
        return false;
    }
    if (m_options.memory > 0)
        solveWithMemory();
    m_planTimes.push_back(view.time);
    m_planMs += m_plan->planMs;
    m_planDurations.push_back(threadCpuMilliseconds() - cpu); // CPU: a busy machine does not inflate it
    m_cursor = 0;
    m_expected = view.region;
    return true;
}

RobotCommand MusbStrategy::next(const RobotView &view)
{
    const Seconds dt = m_world.home().params.dt;
    m_driving = false;
    if (m_options.memory > 0 && view.region != m_lastRegion)
        arrived(view);
    if (m_plan && view.region != m_expected)
        m_replan = true; // the robot is not where the plan has it (a drive was cut short)
    if (m_replan) {
        m_replan = !replan(view);
        if (m_replan)
            return RobotCommand::rest(std::min(dt, m_deadline - view.time));
    }
    const std::vector<PlannedAction> &actions = m_plan->actions;
    while (m_cursor < actions.size()) {
        const PlannedAction &a = actions[m_cursor];
        if (m_options.keepTiming && view.time < a.time - kSlack)
            return RobotCommand::rest(a.time - view.time); // ahead of the plan: keep its timing
        switch (a.kind) {
        case ActionKind::Rest:
            ++m_cursor;
            if (!m_options.keepTiming)
                return RobotCommand::rest(dt);
            if (a.time + dt > view.time + kSlack)
                return RobotCommand::rest(a.time + dt - view.time);
            continue; // behind the plan: skip the rest
        case ActionKind::Search:
            m_cursor += static_cast<size_t>(a.length - a.phase);
            m_replan = m_options.replanAfterSearch;
            if (m_options.memory > 0)
                look(view.region, view.time + m_world.floor().area(view.region) * m_world.home().params.searchSecondsPerM2, 1);
            return RobotCommand::search();
        case ActionKind::Drive:
            m_cursor += static_cast<size_t>(a.length - a.phase);
            m_expected = a.to;
            m_driving = true;
            return RobotCommand::drive(a.to);
        }
    }
    return RobotCommand::rest(std::max(m_deadline - view.time, dt)); // the plan is over
}

} // namespace musb
