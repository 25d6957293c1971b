#include "plandispatch.h"

#include "nav2goal.h"

#include "document/planjson.h"

namespace musb::robot {

PlanDispatch PlanDispatch::build(const Plan &plan, const Floor &floor, const QString &planId,
                                 Nav2Layout nav2, Real sweepSpacing, double precomputeMs)
{
    PlanDispatch d;
    d.plan = {planId, doc::planToJson(plan, floor, precomputeMs)};
    d.plan.plan.insert(QStringLiteral("plan_id"), planId);
    d.path = planPath(plan);
    if (nav2 != Nav2Layout::Off)
        d.goalPoses = Nav2Goal::poses(plan, floor, sweepSpacing);
    if (!d.goalPoses.empty())
        d.goal = Nav2Goal::goal(d.goalPoses, nav2);
    return d;
}

} // namespace musb::robot
