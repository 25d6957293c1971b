#pragma once
// Following a dispatched plan (SPEC §6 "Replanning", §11): every detection is kept; a detection of
// a queried, available resident removes them from the query, replans from the robot's current
// region and time, cancels the old plan and dispatches the new one; at the deadline or when
// everyone is found, a report of who was found, where and when, and who was not.

#include "plandispatch.h"
#include "rosbridgeclient.h"

#include "planner/planner.h"

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace musb::robot {

class FollowerStore;

/// Drives one search over a RosbridgeClient: dispatch, follow, replan, report.
class PlanFollower final : public QObject
{
    Q_OBJECT

public:
    struct Options final
    {
        Nav2Layout nav2 = Nav2Layout::Off;
        bool autoReplan = true;   ///< false: a replan waits for confirmReplan()
        double precomputeMs = 0;  ///< reported in the plans' timing_ms
    };

    /// One resident found: where and when.
    struct Found final
    {
        std::string resident;
        std::string region;
        Seconds time = 0;
    };

    /// The outcome, for the staff to take over.
    struct Report final
    {
        std::vector<Found> found;
        std::vector<std::string> notFound; ///< in the query's order
        Seconds end = 0;                   ///< the robot's time when the search ended
        QString reason;                    ///< "everyone was found", "the deadline passed", …
        int plans = 0;                     ///< plans dispatched
    };

    /// store may be null (nothing kept). pre, client and store must outlive the follower.
    PlanFollower(const Precomputation &pre, RosbridgeClient &client, FollowerStore *store = nullptr,
                 QObject *parent = nullptr);
    ~PlanFollower() override;

    void setOptions(const Options &options) { m_options = options; }
    const Options &options() const { return m_options; }

    /// Plans query and dispatches it (queued until the link is ready). Throws InputError as
    /// Planner::plan does; the store's detections of the date are added to query.seen.
    void start(Query query);
    /// Ends the search now (e.g. Ctrl-C): cancels the plan on the robot and reports.
    void stop(const QString &reason = QStringLiteral("the search was stopped"));
    bool isActive() const { return m_active; }

    const Plan *plan() const { return m_plan ? &*m_plan : nullptr; }
    QString planId() const { return m_dispatch.plan.planId; }
    /// The robot's clock as its messages tell it (detections, status steps, pose stamps).
    Seconds robotTime() const { return m_robotTime; }
    /// Per replan: from the detection arriving to the new plan handed to the socket.
    const std::vector<double> &replanMilliseconds() const { return m_replanMs; }
    /// Of which the planner (Planner::plan) took these.
    const std::vector<double> &replanPlannerMilliseconds() const { return m_replanPlannerMs; }
    const std::vector<Detection> &detections() const { return m_seen; }
    Report report() const;

    /// With autoReplan off: whether a replan waits for the user, and going ahead with it.
    bool replanPending() const { return m_replanPending; }
    void confirmReplan();

signals:
    void dispatched(const QString &planId, int number);
    /// The current plan sent again after the link came back.
    void redispatched(const QString &planId);
    void detected(const musb::Detection &detection);
    void residentFound(const QString &resident, const QString &region, musb::Seconds time);
    void replanWaiting(const QString &resident);
    void finished(const musb::robot::PlanFollower::Report &report);
    void log(musb::robot::LogLevel level, const QString &line);

private:
    void onDetection(const DetectionReport &report);
    void onStatus(const PlanStatus &status);
    void onPose(const RobotPose &pose);
    void onReady();
    void onState(RosbridgeClient::State state);
    void onRobotStatus(const QString &level, const QString &text);
    void advanceClock(Seconds t);
    bool replan(Seconds t, RegionIndex at);
    void dispatchPlan(Plan plan);
    RegionIndex robotRegion(RegionIndex fallback) const;
    void finish(const QString &reason);
    void keepDetection(const Detection &d);
    void say(LogLevel level, const QString &line) { emit log(level, line); }

    const Precomputation &m_pre;
    RosbridgeClient &m_client;
    FollowerStore *m_store;
    std::unique_ptr<Planner> m_planner;
    Options m_options;
    QString m_session;             ///< prefix of this follower's plan ids
    int m_plans = 0;

    bool m_active = false;
    bool m_redispatch = false;     ///< the link went down: send the current plan again on ready
    Query m_query;                 ///< the original query
    std::vector<std::string> m_remaining;
    std::vector<Found> m_found;
    std::vector<Detection> m_seen; ///< the day's detections, the store's and this search's
    std::optional<Plan> m_plan;
    PlanDispatch m_dispatch;
    Seconds m_robotTime = 0;
    std::optional<Point> m_pose;
    bool m_replanPending = false;
    RegionIndex m_pendingRegion = -1;
    std::vector<double> m_replanMs;
    std::vector<double> m_replanPlannerMs;
    QString m_endReason;
    QTimer m_wallDeadline;         ///< the deadline by the wall clock, for a robot that goes silent
};

} // namespace musb::robot
