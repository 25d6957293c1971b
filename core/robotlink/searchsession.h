#pragma once
// The robot's search session (SPEC §6 "Replanning", §11), the one workflow behind `musb dispatch`
// and the studio's robot panel: plan the query and dispatch it; follow the robot — every detection
// kept, a detection of a queried, available resident removes them from the query, replans from the
// robot's region and time, cancels the old plan and dispatches the new one; react to how each nav2
// goal ended (success: the next part of the plan or the end; abort or refusal: replan from the
// robot's last pose a few times, then hand the rest to the staff); work out the progress; and end
// with a report of who was found, where and when, who was not, and why the search ended.

#include "liftride.h"
#include "plandispatch.h"
#include "rosbridgeclient.h"

#include "planning/planlegs.h"
#include "planning/planner.h"
#include "planning/searchplanner.h"

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace musb::robot {

class FollowerStore;

/// Drives one search over a RosbridgeClient: dispatch, follow, replan, progress, report.
class SearchSession final : public QObject
{
    Q_OBJECT

public:
    struct Options final
    {
        Nav2Layout nav2 = Nav2Layout::Off;
        bool autoReplan = true;   ///< false: a replan after a find waits for confirmReplan()
        double precomputeMs = 0;  ///< reported in the plans' timing_ms
        /// Goals that fail one after the other (aborted, refused) before the search ends and the
        /// staff take over; each failure before that replans from the robot's last pose.
        int maxGoalFailures = 3;
        PlannerId planner = PlannerId::MusbBelief; ///< SPEC §13: musb-belief unless told otherwise
        /// SPEC §14: a building's plan goes to the robot a leg per level and the app rides the
        /// lifts between legs (LiftRide); false: the robot's own fleet adapter rides them, and
        /// the whole plan goes at once.
        bool rideLifts = true;
        LiftRide::Limits liftLimits;
        double liftWaitFactor = 3; ///< a lift must come within this × its mean wait
        /// How often the store's detections of the day are read again while the search runs, so
        /// that a sighting staff record elsewhere (another workstation, `musb detect`) or take
        /// back reaches it (SPEC §15); 0: never.
        int storePollMs = 5000;
    };

    /// One resident found: where and when.
    struct Found final
    {
        std::string resident;
        std::string region;
        Seconds time = 0;
    };

    /// Why the search ended.
    enum class Outcome {
        Running,
        EveryoneFound,
        DeadlinePassed,
        RouteCompleted, ///< the robot finished its route with too little time left to plan more
        Stopped,        ///< by the user (Ctrl-C, Cancel, a new search)
        RobotFailed,    ///< goals aborted or refused again and again, or the plan refused
    };

    /// One goal the robot did not carry out, for the log and the report.
    struct GoalFailure final
    {
        QString planId;
        Seconds time = 0; ///< the robot's clock when it was noticed
        QString why;      ///< "nav2 aborted the goal (error 9103: …)", "no feedback or result for 10 s …"
    };

    /// One lift ride, done or failed.
    struct Ride final
    {
        QString lift;      ///< the lift's name
        QString from;      ///< level names
        QString to;
        Seconds start = 0; ///< the robot's clock
        Seconds end = 0;
        bool ok = false;
        QString why;       ///< a failure's reason
    };

    /// The outcome, for the staff to take over.
    struct Report final
    {
        std::vector<Found> found;
        std::vector<std::string> notFound; ///< in the query's order
        Seconds end = 0;                   ///< the robot's time when the search ended
        Outcome outcome = Outcome::Running;
        QString reason;                    ///< "everyone was found", "the deadline passed", … in English
        IssueText reasonText;              ///< the reason's template (context "Issue"), for the studio's language
        int plans = 0;                     ///< plans dispatched
        std::vector<GoalFailure> goalFailures;
        std::vector<Ride> rides;
        /// Whether the robot let the search down (the command exits non-zero).
        bool failed() const { return outcome == Outcome::RobotFailed; }
    };

    /// How far the robot is with the current plan: nav2 poses passed (from the goal's feedback)
    /// or, without nav2, the plan's room searches begun (from /musb/status).
    struct Progress final
    {
        enum class Unit { Waypoints, RoomsSearched };
        int done = 0;
        int total = 0;
        Unit unit = Unit::RoomsSearched;
        bool operator==(const Progress &) const = default;
    };

    /// store may be null (nothing kept). pre, client and store must outlive the session.
    SearchSession(const Precomputation &pre, RosbridgeClient &client, FollowerStore *store = nullptr,
                  QObject *parent = nullptr);
    ~SearchSession() override;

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
    /// Whether the current plan went out with a nav2 goal (a plan with no poses goes without).
    bool planHasGoal() const { return !m_dispatch.goal.isEmpty(); }
    /// The nav2 poses of the current plan (empty with nav2 off).
    const std::vector<PlanarPose> &goalPoses() const { return m_goalPoses; }
    /// The robot's clock as its messages tell it (detections, pose stamps); for a robot that
    /// sends none, the start plus the wall time since.
    Seconds robotTime() const;
    /// The level the robot is on (index into Home::levels).
    int robotLevel() const { return m_level; }
    /// The search's deadline (its query's).
    Seconds deadline() const { return m_query.deadline; }
    /// The lift ride under way (its stage and request say what the robot does with the lift), or null.
    const LiftRide *ride() const { return m_ride && m_ride->isActive() ? m_ride.get() : nullptr; }
    /// The home as the search now plans it: the session's own, less the lifts that failed it.
    const Precomputation &precomputation() const { return *m_pre; }
    Progress progress() const { return m_progress; }
    /// Per replan: from the detection arriving to the new plan handed to the socket.
    const std::vector<double> &replanMilliseconds() const { return m_replanMs; }
    /// Of which the planner (Planner::plan) took these.
    const std::vector<double> &replanPlannerMilliseconds() const { return m_replanPlannerMs; }
    const std::vector<Detection> &detections() const { return m_seen; }
    /// What the robot's searches and drives since the start saw (negative information, SPEC
    /// §13): each replan starts from it, so that it does not send the robot back to a room it has
    /// just searched in vain. Empty with the literal planner.
    const LookMemory &looks() const { return m_looks; }
    Report report() const;

    /// A sighting by staff (SPEC §15) during the search, as the robot's detection counts: it is
    /// kept in detections() and the belief, and a find of a queried, available resident removes
    /// them from the query and replans from the robot's last known region and time. The caller
    /// keeps it in the database (the session keeps only what the robot reports).
    void addSighting(const Detection &sighting);
    /// A sighting taken back (staff removed it, or the robot's was wrong): it leaves detections()
    /// and the belief; a resident it had found is sought again, in the query's order, and the
    /// search replans from the robot's last known region and time. False if the search did not
    /// hold it.
    bool removeSighting(const Detection &sighting);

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
    /// A goal failed and the session replans (or gives up: finished follows).
    void goalFailed(const musb::robot::SearchSession::GoalFailure &failure);
    /// The progress moved on, or the robot's clock (shown with it) reached a new second.
    void progressChanged(const musb::robot::SearchSession::Progress &progress);
    void finished(const musb::robot::SearchSession::Report &report);
    void log(musb::robot::LogLevel level, const QString &line);
    /// The robot's lift ride changed stage (the text: LiftRide::describe()), or it arrived on another level.
    void liftChanged(const QString &activity);
    void levelChanged(int level);

private:
    void onDetection(const DetectionReport &report);
    /// A detection from either source: kept, and a find replans at replanAt from the region from.
    /// True if it was the last one sought: the search has ended (with a robot's detection kept).
    bool takeDetection(const Detection &d, const QElapsedTimer &clock, Seconds replanAt, RegionIndex from);
    void onStatus(const PlanStatus &status);
    void onPose(const RobotPose &pose);
    void onReady();
    void onState(RosbridgeClient::State state);
    void onRobotStatus(const QString &level, const QString &text);
    void onFeedback(const QString &goalId, const QJsonObject &values);
    void onGoalEnded(const GoalOutcome &outcome);
    void advanceClock(Seconds t);
    /// Plans anew from the robot's time t in region at, after adding to the looks what the robot
    /// carried out of the current plan: up to `executed` on the plan's clock (t unless told).
    bool replan(Seconds t, RegionIndex at, std::optional<Seconds> executed = std::nullopt);
    void dispatchPlan(Plan plan);
    RegionIndex robotRegion(RegionIndex fallback) const;
    RegionIndex lastKnownRegion() const;
    void setProgress(int done);
    void finish(Outcome outcome, IssueText reason);
    void keepDetection(const Detection &d);
    /// The store's detections of the day read again: new ones are taken as addSighting() does,
    /// those gone since the last read are let go as removeSighting() does.
    void pollStore();
    /// Writes to the store, saying what could not be kept: now, or once this event is handled
    /// (Later: the database's transaction is not on the way to the robot).
    enum class When { Later, Now };
    void keep(const QString &what, std::function<void()> write, When when);
    /// Keeps the current plan's searches the robot carried out up to `until` on the plan's clock,
    /// each span once (SPEC §15): while the search runs Later, at its end Now.
    void keepSearches(Seconds until, When when);
    void say(LogLevel level, const QString &line) { emit log(level, line); }
    bool ridesLifts() const;
    void beginRide();
    void onRideFinished(const LiftRide::Result &result);
    /// Plans on without a lift that failed the robot: a copy of the home where it may not ride it.
    void excludeLift(int connector);

    const Precomputation *m_base;  ///< the session's home
    const Precomputation *m_pre;
    std::unique_ptr<Precomputation> m_amended; ///< the home less the lifts that failed, if any did
    RosbridgeClient &m_client;
    FollowerStore *m_store;
    std::unique_ptr<SearchPlanner> m_planner;
    Options m_options;
    QString m_session;             ///< prefix of this session's plan ids
    int m_plans = 0;

    bool m_active = false;
    bool m_redispatch = false;     ///< the link went down: send the current plan again on ready
    Query m_query;                 ///< the original query
    std::vector<std::string> m_remaining;
    std::vector<Found> m_found;
    std::vector<Detection> m_seen; ///< the day's detections, the store's and this search's
    LookMemory m_looks;
    std::optional<Plan> m_plan;
    Seconds m_searchesKept = 0;    ///< the robot's searches before this time are kept already
    PlanDispatch m_dispatch;
    std::vector<PlanarPose> m_goalPoses;
    Seconds m_robotTime = 0;
    std::optional<Point> m_pose;
    bool m_replanPending = false;
    RegionIndex m_pendingRegion = -1;
    std::vector<double> m_replanMs;
    std::vector<double> m_replanPlannerMs;
    int m_goalFailuresInRow = 0;
    std::vector<GoalFailure> m_goalFailures;
    Progress m_progress;
    Outcome m_outcome = Outcome::Running;
    IssueText m_endReason;
    QTimer m_wallDeadline;         ///< the deadline by the wall clock, for a robot that goes silent
    /// A robot that sends no clock (no stamped pose, no detection): its time is the wall's since
    /// the start, so that what happens is stamped when it happens.
    QTimer m_wallClock;
    QTimer m_storePoll;
    std::vector<Detection> m_stored; ///< the store's detections of the day at the last read
    QElapsedTimer m_sinceStart;
    bool m_clockHeard = false;
    int m_level = 0;               ///< the robot's level
    std::optional<PlanLeg> m_leg;  ///< the dispatched leg ends in this ride
    std::unique_ptr<LiftRide> m_ride;
    PlanLeg m_rideLeg;             ///< the leg whose ride is under way
    QString m_legEnded;            ///< the plan id of the leg that ended at the lift
    Seconds m_rideStart = 0;       ///< the robot's clock as the ride began
    Seconds m_rideExecuted = 0;    ///< the plan's clock at the ride: what the robot carried out
    std::vector<Ride> m_rides;
};

} // namespace musb::robot
