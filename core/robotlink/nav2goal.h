#pragma once
// nav2's NavigateThroughPoses goal for a plan (SPEC §11): the plan's drives as poses through the
// doorways and each search expanded into an in-room sweep, in the Humble/Jazzy or Kilted+ layout.

#include "rosbridgeclient.h"
#include "rosbridgemessage.h"

#include "planning/planner.h"

#include <QJsonObject>

#include <optional>
#include <vector>

namespace musb::robot {

/// Builds and reads navigate_through_poses goals.
class Nav2Goal final
{
public:
    /// The poses a plain nav2 robot drives to carry out plan: along each drive path (up to the
    /// door where the room is searched next), and through a sweep of lanes `sweepSpacing` apart in
    /// each searched region, begun where the robot is; yaw towards the next pose. A lift ride
    /// ends them at the lift's door (a building's plan goes to the robot a leg at a time).
    static std::vector<PlanarPose> poses(const Plan &plan, const Floor &floor, Real sweepSpacing);
    /// The goal message: Humble/Jazzy {"poses": [PoseStamped…]}, Kilted+ {"poses": {"header",
    /// "goals": [PoseStamped…]}}; both with "behavior_tree": "". Empty for Nav2Layout::Off.
    static QJsonObject goal(const std::vector<PlanarPose> &poses, Nav2Layout layout);
    /// The poses of a goal in either layout; nullopt with *error if it is neither.
    static std::optional<std::vector<PlanarPose>> read(const QJsonObject &goal, QString *error);
};

/// The path of a plan's waypoints for /musb/plan_path, yaw along the direction of travel.
PathMessage planPath(const Plan &plan);

} // namespace musb::robot
