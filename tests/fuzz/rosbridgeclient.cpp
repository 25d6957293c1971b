// Fuzzes the app side of the rosbridge link (SPEC §11): the robot's frames (pose, detections,
// status, action feedback and results) parse to typed messages with finite numbers or to an
// error that the client logs, never a crash.

#include "fuzzsupport.h"

#include "robotlink/rosbridgemessage.h"

#include <cmath>

using namespace musb;
using namespace musb::robot;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const ParseResult parsed = parseRosbridgeFrame(fuzz::bytesOf(data, size));
    if (!parsed.ok()) {
        fuzz::require(!parsed.error.isEmpty(), "a refused frame says why");
        return 0;
    }
    const RosbridgeMessage &m = *parsed.message;
    if (const auto *pose = std::get_if<RobotPose>(&m.payload)) {
        fuzz::require(std::isfinite(pose->pose.x) && std::isfinite(pose->pose.y) && std::isfinite(pose->pose.yaw),
                      "a pose has finite coordinates");
        (void)encodePose(*pose);
    } else if (const auto *d = std::get_if<DetectionReport>(&m.payload)) {
        fuzz::require(d->time >= 0 && d->time <= kDaySeconds, "a detection's time lies within the day");
        fuzz::require(!d->resident.isEmpty() && !d->region.isEmpty(), "a detection names a resident and a region");
        (void)encodeDetection(*d);
    } else if (const auto *s = std::get_if<PlanStatus>(&m.payload)) {
        fuzz::require(s->step >= 0, "a status step is not negative");
        (void)planStateName(s->state);
    } else if (const auto *path = std::get_if<PathMessage>(&m.payload)) {
        for (const PlanarPose &p : path->poses)
            fuzz::require(std::isfinite(p.x) && std::isfinite(p.y), "a path pose has finite coordinates");
    }
    return 0;
}
