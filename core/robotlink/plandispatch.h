#pragma once
// Everything the app publishes for one plan (SPEC §11): the plan JSON of SPEC §10 with its plan_id,
// the path of its waypoints in the map frame, and, if nav2 is on, the NavigateThroughPoses goal.

#include "rosbridgeclient.h"
#include "rosbridgemessage.h"

#include "planning/planner.h"

#include <QJsonObject>

#include <vector>

namespace musb::robot {

/// One plan ready to send: RosbridgeClient::dispatch(plan, path, goal).
struct PlanDispatch final
{
    PlanMessage plan;
    PathMessage path;
    QJsonObject goal; ///< empty when nav2 is off or the plan has no poses (never a goal without)
    std::vector<PlanarPose> goalPoses; ///< the goal's poses

    /// sweepSpacing: lane spacing of the in-room sweeps (the robot's sensing range).
    static PlanDispatch build(const Plan &plan, const Floor &floor, const QString &planId,
                              Nav2Layout nav2, Real sweepSpacing, double precomputeMs = 0);
};

} // namespace musb::robot
