#include "planning/planstep.h"

#include "model/floor.h"
#include "planning/planner.h"

#include <algorithm>
#include <cmath>

namespace musb {

long planStepIndex(Seconds t, Seconds start, Seconds dt)
{
    return static_cast<long>(std::floor((t - start) / dt + 1e-9));
}

int planStep(Seconds t, Seconds start, Seconds dt, int steps)
{
    if (steps <= 0)
        return -1;
    return static_cast<int>(std::clamp(planStepIndex(t, start, dt), 0L, static_cast<long>(steps - 1)));
}

int planStep(const Plan &plan, Seconds t)
{
    return planStep(t, plan.query.start, plan.dt, plan.steps);
}

std::vector<Real> rewardPerSquareMetre(const Plan &plan, int step, const Floor &floor)
{
    std::vector<Real> values;
    if (step < 0 || step >= plan.regionLikelihood.rows())
        return values;
    for (RegionIndex r = 0; r < floor.regionCount(); ++r)
        values.push_back(plan.regionLikelihood(step, r) / floor.area(r)); // r(R,t)/A(R), Eq. 17
    return values;
}

} // namespace musb
