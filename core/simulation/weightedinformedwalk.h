#pragma once
// The paper's Weighted Informed Walk baseline (§3, SPEC §7): rooms drawn by stochastic universal
// sampling with class weights 0.5 (the queried residents' private rooms), 0.25 (common rooms) and
// 0.25 (all other regions), never one of the last 4 searched.

#include "simulation/simrandom.h"
#include "simulation/strategy.h"

#include <deque>
#include <vector>

namespace musb {

class SimWorld;

/// The weighted random room sampler and the walk that drives to and searches its picks.
class WeightedInformedWalk final : public Strategy
{
public:
    /// noRepeat: how many other regions must be searched before one is searched again (4).
    WeightedInformedWalk(const SimWorld &world, std::uint64_t seed, int noRepeat = 4);

    std::string name() const override { return std::string(planners::info(PlannerId::WeightedWalk).name); }
    RobotCommand next(const RobotView &view) override;

    /// The room weights for these residents still to find: each class's weight split equally over
    /// its regions; a class without regions drops out and the others are renormalised.
    std::vector<Real> weights(const std::vector<int> &remaining) const;
    /// The next region to search: drawn from a shuffled SUS batch over weights(remaining), skipping
    /// those not eligible and, with the repeat rule, the last noRepeat searched.
    RegionIndex pick(const std::vector<int> &remaining, const std::vector<bool> &eligible);
    /// Records a search of r for the repeat rule.
    void searched(RegionIndex r);
    void setRepeatRule(bool on) { m_repeatRule = on; }

private:
    bool recentlySearched(RegionIndex r) const;
    void refill(const std::vector<int> &remaining);

    const SimWorld &m_world;
    SimRandom m_random;
    int m_noRepeat;
    bool m_repeatRule = true;
    int m_commonClass = -1;
    std::deque<RegionIndex> m_recent;
    std::vector<int> m_batch;          ///< the rest of the current SUS batch, shuffled
    std::vector<int> m_batchRemaining; ///< the residents the batch was drawn for
    RegionIndex m_target = -1;
};

} // namespace musb
