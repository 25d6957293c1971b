#include "simulation/oraclestrategy.h"

#include "model/floor.h"
#include "model/geometry.h"
#include "model/home.h"
#include "simulation/simworld.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace musb {

namespace {

constexpr Real kClose = 0.05; ///< metres: standing at the point already

} // namespace

OracleStrategy::OracleStrategy(const SimWorld &world)
    : m_world(world)
{}

Real OracleStrategy::travelTime(const RobotView &view, int resident) const
{
    const Floor &floor = m_world.floor();
    const RegionIndex there = m_truth->region(resident);
    if (there < 0)
        return std::numeric_limits<Real>::infinity();
    const Real metres = there == view.region ? distance(view.position, m_truth->position(resident))
                                             : floor.robotDistance(view.region, there);
    return metres / m_world.home().params.robotSpeed;
}

int OracleStrategy::target(const RobotView &view) const
{
    // The first in query order who is available; when that one is not, the nearest who is.
    const Floor &floor = m_world.floor();
    const auto reachable = [&](int r) {
        const RegionIndex there = m_truth->region(r);
        return there >= 0 && m_truth->available(r, view.time) && floor.robotAllowedAt(there, view.time)
            && std::isfinite(travelTime(view, r));
    };
    if (!view.remaining.empty() && reachable(view.remaining.front()))
        return view.remaining.front();
    int best = -1;
    Real bestTime = std::numeric_limits<Real>::infinity();
    for (int r : view.remaining)
        if (reachable(r) && travelTime(view, r) < bestTime) {
            bestTime = travelTime(view, r);
            best = r;
        }
    return best;
}

RobotCommand OracleStrategy::next(const RobotView &view)
{
    const Seconds tick = 1;
    const int r = m_truth ? target(view) : -1;
    if (r < 0)
        return RobotCommand::rest(tick); // nobody to go for right now: wait a moment
    const RegionIndex there = m_truth->region(r);
    if (there != view.region) {
        // One drive at a time along the shortest route, so that it follows a resident who walks on.
        const std::vector<RegionIndex> route = m_world.navigator().route(view.region, there, view.time);
        return route.size() >= 2 ? RobotCommand::drive(route[1]) : RobotCommand::rest(tick);
    }
    if (distance(view.position, m_truth->position(r)) < kClose)
        return RobotCommand::rest(tick); // beside them, out of sight around a corner: wait a moment
    return RobotCommand::approach(m_truth->position(r));
}

} // namespace musb
