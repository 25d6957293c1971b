#pragma once
// The oracle (SPEC §13): a measuring stick, not a planner. It sees every resident's true position
// through the simulator's privileged ResidentTruth and goes for them, so that an experiment shows
// how much room there is above the walks. No plan of it ever reaches a robot.

#include "simulation/strategy.h"

namespace musb {

class SimWorld;

/// Where every resident truly is. Only the simulator implements it, and it hands it only to the
/// OracleStrategy: every other strategy sees what a robot would (RobotView).
class ResidentTruth
{
public:
    virtual ~ResidentTruth() = default;
    virtual Point position(int resident) const = 0;
    virtual RegionIndex region(int resident) const = 0;
    /// β_p(t) as lived: false while the resident keeps an appointment with available: false.
    virtual bool available(int resident, Seconds t) const = 0;
};

/// Drives to the next queried, available, unfound resident in query order (the nearest by travel
/// time when that one is unavailable) and walks up to them; meets them as every strategy does.
class OracleStrategy final : public Strategy
{
public:
    explicit OracleStrategy(const SimWorld &world);

    std::string name() const override { return std::string(planners::info(PlannerId::Oracle).name); }
    RobotCommand next(const RobotView &view) override;
    bool found(const RobotView &, int) override { return false; } // decide afresh after the meeting

    /// The simulator's privileged door (SPEC §13); null: the oracle knows nothing and rests.
    void see(const ResidentTruth *truth) { m_truth = truth; }

private:
    int target(const RobotView &view) const;
    Real travelTime(const RobotView &view, int resident) const;

    const SimWorld &m_world;
    const ResidentTruth *m_truth = nullptr;
};

} // namespace musb
