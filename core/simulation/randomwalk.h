#pragma once
// The paper's Random Walk baseline (§3): drive to a region chosen uniformly at random, search it,
// repeat.

#include "simulation/simrandom.h"
#include "simulation/strategy.h"

namespace musb {

class SimWorld;

/// Picks any region the robot may reach and search, uniformly; the current one included.
class RandomWalk final : public Strategy
{
public:
    RandomWalk(const SimWorld &world, std::uint64_t seed);

    std::string name() const override { return std::string(planners::info(PlannerId::RandomWalk).name); }
    RobotCommand next(const RobotView &view) override;

private:
    const SimWorld &m_world;
    SimRandom m_random;
    RegionIndex m_target = -1; ///< the region driven to, to be searched on arrival
};

} // namespace musb
