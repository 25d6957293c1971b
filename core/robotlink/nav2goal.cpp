#include "nav2goal.h"

#include "planning/roomsweep.h"

#include "document/plansequence.h"

#include <QJsonArray>

#include <cmath>

namespace musb::robot {

namespace {

Real distanceBetween(const Point &a, const Point &b)
{
    return std::hypot(a.x() - b.x(), a.y() - b.y());
}

void appendPoint(std::vector<Point> &points, const Point &p)
{
    if (points.empty() || distanceBetween(points.back(), p) > 0.05)
        points.push_back(p);
}

// Yaw of each point towards the next one; the last keeps the previous heading.
std::vector<PlanarPose> withHeadings(const std::vector<Point> &points)
{
    std::vector<PlanarPose> poses;
    poses.reserve(points.size());
    double yaw = 0;
    for (size_t i = 0; i < points.size(); ++i) {
        if (i + 1 < points.size())
            yaw = std::atan2(points[i + 1].y() - points[i].y(), points[i + 1].x() - points[i].x());
        poses.push_back({points[i].x(), points[i].y(), yaw});
    }
    return poses;
}

// The drive k→l from `at` (rep(k) or wherever a sweep ended): inside k to the door midpoint, then
// the drive path's own second leg to rep(l), or not if the robot stops at the door (to sweep l
// from there).
void appendDrive(std::vector<Point> &points, const Floor &floor, const DrivePath &drive, const Point &at,
                 bool stopAtDoor)
{
    for (const Point &p : floor.pathInside(drive.from, at, drive.door()))
        appendPoint(points, p);
    if (stopAtDoor)
        return;
    for (size_t v = drive.doorVertex; v < drive.path.size(); ++v)
        appendPoint(points, drive.path[v]);
}

QJsonArray poseArray(const std::vector<PlanarPose> &poses)
{
    QJsonArray array;
    for (const PlanarPose &p : poses)
        array.append(encodePoseStamped(p, QStringLiteral("map")));
    return array;
}

} // namespace

std::vector<PlanarPose> Nav2Goal::poses(const Plan &plan, const Floor &floor, Real sweepSpacing)
{
    const RoomSweep sweeper(floor, sweepSpacing);
    std::vector<Point> points;
    Point at = floor.rep(plan.from);
    RegionIndex region = plan.from; // a drive's origin: region(α) may already be its target
    const std::vector<doc::PlanSequence> sequences = doc::planSequences(plan);
    for (size_t i = 0; i < sequences.size(); ++i) {
        const doc::PlanSequence &s = sequences[i];
        if (s.kind == ActionKind::Search) {
            const std::vector<Point> sweep = sweeper.route(s.region, at);
            for (const Point &p : sweep)
                appendPoint(points, p);
            at = sweep.back();
        } else if (s.kind == ActionKind::Drive && s.connector >= 0) {
            // A lift ride ends the leg: the robot waits at the lift's door on its level, and the
            // app rides the lift (SPEC §14); nav2 drives nothing across levels.
            if (const DrivePath *drive = floor.drive(region, s.to, s.connector))
                for (const Point &p : floor.pathInside(drive->from, at, drive->path[drive->rideVertex]))
                    appendPoint(points, p);
            break;
        } else if (s.kind == ActionKind::Drive) {
            if (const DrivePath *drive = floor.drive(region, s.to)) {
                // Into a room to search: its sweep begins at the door, as musb-belief times it.
                const bool searchNext = doc::drivesInToSearch(sequences, i);
                appendDrive(points, floor, *drive, at, searchNext);
                at = searchNext ? drive->door() : floor.rep(s.to);
            }
            region = s.to;
        }
    }
    return withHeadings(points);
}

QJsonObject Nav2Goal::goal(const std::vector<PlanarPose> &poses, Nav2Layout layout)
{
    switch (layout) {
    case Nav2Layout::Off:
        return {};
    case Nav2Layout::Humble:
        return {{QStringLiteral("poses"), poseArray(poses)}, {QStringLiteral("behavior_tree"), QString()}};
    case Nav2Layout::Kilted: {
        // Kilted's goal holds a nav_msgs/Goals: a header and the list.
        const QJsonObject header = encodePoseStamped({}, QStringLiteral("map")).value(QStringLiteral("header")).toObject();
        return {{QStringLiteral("poses"), QJsonObject{{QStringLiteral("header"), header},
                                                      {QStringLiteral("goals"), poseArray(poses)}}},
                {QStringLiteral("behavior_tree"), QString()}};
    }
    }
    return {};
}

std::optional<std::vector<PlanarPose>> Nav2Goal::read(const QJsonObject &goal, QString *error)
{
    QJsonValue list = goal.value(QStringLiteral("poses"));
    if (list.isObject())
        list = list.toObject().value(QStringLiteral("goals"));
    if (!list.isArray()) {
        if (error)
            *error = QStringLiteral("the goal's poses must be a list (Humble) or {header, goals} (Kilted)");
        return std::nullopt;
    }
    // Each pose is a PoseStamped: read it as a one-pose nav_msgs/Path through the frame parser.
    const QJsonObject path{{QStringLiteral("poses"), list}};
    const ParseResult r = parseRosbridgeFrame(toFrame(makePublish(QLatin1String(topic::planPath), path)));
    if (!r.ok()) {
        if (error)
            *error = QStringLiteral("goal: ") + r.error.section(QStringLiteral("msg."), 1);
        return std::nullopt;
    }
    return std::get<PathMessage>(r.message->payload).poses;
}

PathMessage planPath(const Plan &plan)
{
    std::vector<Point> points;
    for (const Waypoint &w : plan.waypoints)
        appendPoint(points, w.position);
    return {QStringLiteral("map"), withHeadings(points)};
}

} // namespace musb::robot
