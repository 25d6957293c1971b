#include "simulation/randomwalk.h"

#include "model/floor.h"
#include "simulation/simworld.h"

namespace musb {

RandomWalk::RandomWalk(const SimWorld &world, std::uint64_t seed)
    : m_world(world)
    , m_random(seed)
{}

RobotCommand RandomWalk::next(const RobotView &view)
{
    if (m_target >= 0 && view.region == m_target) {
        m_target = -1;
        return RobotCommand::search();
    }
    // A new target (also when the drive to the last one was cut short).
    const Floor &floor = m_world.floor();
    const std::vector<bool> reachable = m_world.navigator().reachable(view.region, view.time);
    std::vector<RegionIndex> candidates;
    for (RegionIndex r = 0; r < floor.regionCount(); ++r)
        if (reachable[static_cast<size_t>(r)] && floor.robotAllowedAt(r, view.time))
            candidates.push_back(r);
    if (candidates.empty())
        return RobotCommand::rest(m_world.home().params.dt);
    m_target = candidates[static_cast<size_t>(m_random.below(static_cast<int>(candidates.size())))];
    if (m_target == view.region) {
        m_target = -1;
        return RobotCommand::search();
    }
    return RobotCommand::goTo(m_target);
}

} // namespace musb
