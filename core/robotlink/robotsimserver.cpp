#include "robotsimserver.h"

#include "nav2goal.h"

#include "document/qtstring.h"
#include "model/floor.h"
#include "planning/planner.h"
#include "simulation/simworld.h"

#include <QDateTime>
#include <QJsonArray>

#include <algorithm>
#include <cmath>
#include <utility>

namespace musb::robot {

namespace {

constexpr int kGoalSucceeded = goal_status::succeeded;
constexpr int kGoalCanceled = goal_status::canceled;
constexpr int kGoalAborted = goal_status::aborted;
constexpr int kNav2Unknown = 9100; ///< NavigateThroughPoses's UNKNOWN error code (Kilted)

/// A plan whose start is this close to the running clock continues the robot's day (a replan);
/// any other resets the simulated home to the plan's start.
constexpr Seconds kContinueAhead = 60;
constexpr Seconds kContinueBehind = 600;

} // namespace

std::optional<RobotSimServer::Nav2Release> parseNav2Release(const QString &name)
{
    using R = RobotSimServer::Nav2Release;
    static const std::pair<const char *, R> names[] = {{"any", R::Any}, {"humble", R::Humble}, {"jazzy", R::Jazzy}, {"kilted", R::Kilted}};
    for (const auto &[n, r] : names)
        if (name == QLatin1String(n))
            return r;
    return std::nullopt;
}

RobotSimServer::RobotSimServer(Home home, QObject *parent)
    : QObject(parent)
    , m_planning(std::move(home))
{
    connect(&m_server, &RosbridgeServer::received, this, &RobotSimServer::onReceived);
    connect(&m_server, &RosbridgeServer::log, this, &RobotSimServer::log);
    connect(&m_tick, &QTimer::timeout, this, &RobotSimServer::onTick);
    connect(&m_report, &QTimer::timeout, this, &RobotSimServer::onReport);
    m_server.serve(QLatin1String(topic::loadMap));
}

RobotSimServer::~RobotSimServer()
{
    stop();
    m_sim.reset();
    m_world.reset();
}

bool RobotSimServer::start(const Options &options, QString *error)
{
    m_options = options;
    build(options.date);
    if (!m_server.listen(options.server, error))
        return false;
    m_realClock.start();
    m_lastTickMs = 0;
    m_tick.start(options.tickIntervalMs);
    m_report.start(options.poseIntervalMs);
    return true;
}

void RobotSimServer::stop()
{
    m_tick.stop();
    m_report.stop();
    m_server.close();
}

void RobotSimServer::build(const Date &date)
{
    m_sim.reset();
    m_world.reset();
    m_pre = m_planning.precomputation(date);
    m_world = std::make_unique<SimWorld>(*m_pre);
    m_sim = std::make_unique<LiveSimulation>(*m_world, SimulationOptions::forHome(m_planning.home()), m_options.seed);
    const Home &home = m_planning.home();
    m_lifts.reset();
    if (std::any_of(home.connectors.begin(), home.connectors.end(), [](const Connector &c) { return c.isLift(); }))
        m_lifts = std::make_unique<SimulatedLifts>(home, m_pre->floor(), m_options.seed, m_options.liftFault);
    m_mapLevel = std::max(0, m_pre->floor().level(m_sim->region()));
    m_date = date;
    m_running = false;
}

void RobotSimServer::onReceived(RosbridgeServer::ClientId client, const RosbridgeMessage &m)
{
    if (const auto *plan = std::get_if<PlanMessage>(&m.payload))
        onPlan(client, *plan);
    else if (const auto *cancel = std::get_if<CancelMessage>(&m.payload))
        onCancel(cancel->planId);
    else if (m.op == Op::SendActionGoal)
        onGoal(client, m);
    else if (m.op == Op::CancelActionGoal)
        onCancelGoal(client, m.id);
    else if (std::holds_alternative<LiftRequest>(m.payload))
        onLiftRequest(client, m);
    else if (const auto *pose = std::get_if<InitialPose>(&m.payload))
        onInitialPose(*pose);
    else if (m.op == Op::CallService && m.service == QLatin1String(topic::loadMap))
        onLoadMap(client, m);
    // /musb/plan_path is for RViz; the robot has nothing to do with it.
}

void RobotSimServer::onPlan(RosbridgeServer::ClientId client, const PlanMessage &message)
{
    if (m_plan && m_plan->planId == message.planId) {
        emit log(QStringLiteral("plan %1 is already running").arg(message.planId));
        return; // an app re-dispatching after a reconnect
    }
    QString error;
    std::optional<ReceivedPlan> plan = ReceivedPlan::read(message.planId, message.plan, m_planning.home(), m_pre->floor(), &error);
    if (!plan) {
        emit log(QStringLiteral("refused: %1").arg(error));
        if (m_options.server.statusOps)
            m_server.send(client, makeStatus(QStringLiteral("error"), error));
        return;
    }
    if (m_plan)
        endPlan(PlanStatus::State::Cancelled); // superseded without a cancel
    if (plan->date != m_date)
        build(plan->date);
    const bool continues = m_running && plan->start <= m_sim->time() + kContinueAhead
                           && plan->start >= m_sim->time() - kContinueBehind;
    if (!continues) {
        // A new day for the simulated home: residents as at the plan's start, the robot at `from`.
        m_sim->reset(plan->start, plan->from);
        m_goalId.clear();
        m_mapLevel = std::max(0, m_pre->floor().level(plan->from));
        if (m_lifts)
            m_lifts = std::make_unique<SimulatedLifts>(m_planning.home(), m_pre->floor(), m_options.seed, m_options.liftFault);
    }
    m_sim->follow(*plan);
    m_plan = std::move(plan);
    m_running = true;
    emit log(QStringLiteral("executing plan %1 from %2 at %3 (%4)")
                 .arg(m_plan->planId, qs(m_pre->floor().regionId(m_plan->from)),
                      qs(formatTimeOfDay(m_sim->time())),
                      continues ? QStringLiteral("continuing") : QStringLiteral("clock set")));
    publishStatus(PlanStatus::State::Running);
    emit planStarted(m_plan->planId);
}

void RobotSimServer::onCancel(const QString &planId)
{
    if (!m_plan || m_plan->planId != planId)
        return; // not ours, or over already
    m_sim->stop();
    if (!m_goalId.isEmpty())
        endGoal(kGoalCanceled);
    endPlan(PlanStatus::State::Cancelled);
}

void RobotSimServer::onGoal(RosbridgeServer::ClientId client, const RosbridgeMessage &m)
{
    const QString goalId = m.id.isEmpty() ? QStringLiteral("goal") : m.id;
    if (goalId == m_goalId) {
        m_goalClient = client; // re-sent after a reconnect: under way, answered on the new connection
        return;
    }
    // rosbridge converts the goal into the release's NavigateThroughPoses first; a layout that
    // does not fit is its exception's text in a result-false action_result.
    const bool kilted = m.args.value(QStringLiteral("poses")).isObject();
    const bool fits = m_options.nav2 == Nav2Release::Any || (kilted == (m_options.nav2 == Nav2Release::Kilted));
    QString error;
    const std::optional<std::vector<PlanarPose>> poses = fits ? Nav2Goal::read(m.args, &error) : std::nullopt;
    if (!poses) {
        if (!fits) // rosbridge's FieldTypeMismatchException, as message_conversion words it
            error = QStringLiteral("nav2_msgs/action/NavigateThroughPoses_Goal message requires a %1 for field poses, but got a %2")
                        .arg(kilted ? QStringLiteral("sequence<geometry_msgs/PoseStamped>") : QStringLiteral("nav_msgs/Goals"),
                             kilted ? QStringLiteral("<class 'dict'>") : QStringLiteral("<class 'list'>"));
        emit log(QStringLiteral("goal %1 refused: %2").arg(goalId, error));
        m_server.send(client, makeActionResult(m.id, goal_status::unknown, false, error));
        return;
    }
    if (!m_goalId.isEmpty())
        endGoal(kGoalAborted, QStringLiteral("preempted by goal %1").arg(goalId)); // nav2 aborts the old one
    if (m_options.fault == GoalFault::Reject) {
        // nav2's handle_goal says no; rosbridge's send_goal waits for a result that never comes.
        emit log(QStringLiteral("goal %1 rejected (--goal-fault reject): no answer, the connection stays held").arg(goalId));
        return;
    }
    std::vector<Point> points;
    for (const PlanarPose &p : *poses)
        points.emplace_back(p.x, p.y);
    m_goalId = goalId;
    m_goalClient = client;
    m_goalKilted = kilted;
    m_goalStart = m_sim->time();
    m_running = true;
    emit goalStarted(goalId);
    if (points.empty()) {
        // nav2 accepts it and its behaviour tree fails at once: no path through no poses.
        endGoal(kGoalAborted, QStringLiteral("the goal has no poses"));
        return;
    }
    m_sim->followPoses(points);
    emit log(QStringLiteral("driving goal %1 through %2 poses").arg(m_goalId).arg(points.size()));
}

void RobotSimServer::onCancelGoal(RosbridgeServer::ClientId client, const QString &goalId)
{
    // rosbridge finds the goal by id, whichever connection sent it; an unknown id is ignored.
    Q_UNUSED(client);
    if (goalId.isEmpty() || goalId != m_goalId) {
        emit log(QStringLiteral("cancel of goal %1: none under way").arg(goalId));
        return;
    }
    m_sim->stop();
    endGoal(kGoalCanceled);
}

void RobotSimServer::onTick()
{
    const qint64 now = m_realClock.elapsed();
    // A stalled process does not make the robot jump: at most one second of real time per tick.
    const double real = std::min<qint64>(now - m_lastTickMs, 1000) / 1000.0;
    m_lastTickMs = now;
    if (!m_running)
        return;
    m_sim->advance(real * m_options.speedup);
    publishSightings();
    if (m_plan && m_sim->time() >= m_plan->deadline) {
        m_sim->stop();
        if (!m_goalId.isEmpty())
            endGoal(kGoalCanceled);
        endPlan(PlanStatus::State::Done);
    }
    if (!m_goalId.isEmpty() && m_options.fault == GoalFault::Abort && m_sim->time() >= m_goalStart + m_options.faultAfter) {
        m_sim->stop();
        endGoal(kGoalAborted, QStringLiteral("the controller failed (--goal-fault abort)"));
    }
    if (!m_goalId.isEmpty() && !m_sim->busy())
        endGoal(kGoalSucceeded);
    // A building's leg is done at the lift's door: the app rides the lift (SPEC §14).
    if (m_plan && m_plan->endsInRide() && m_goalId.isEmpty() && !m_sim->busy())
        endPlan(PlanStatus::State::Done);
    if (m_lifts) {
        m_lifts->advance(m_sim->time(), *m_sim);
        if (m_lifts->takeChanged())
            publishLiftStates();
    }
}

int RobotSimServer::robotLevel() const
{
    return m_sim->aboard() ? -1 : m_pre->floor().level(m_sim->region());
}

void RobotSimServer::publishLiftStates()
{
    for (const LiftState &s : m_lifts->states(stamp()))
        m_server.publish(m_options.liftStatesTopic, encodeLiftState(s));
}

void RobotSimServer::onLiftRequest(RosbridgeServer::ClientId client, const RosbridgeMessage &m)
{
    const LiftRequest &r = std::get<LiftRequest>(m.payload);
    QString error;
    if (m.topic != m_options.liftRequestsTopic)
        error = QStringLiteral("lift requests are read on %1, not %2").arg(m_options.liftRequestsTopic, m.topic);
    else if (!m_lifts)
        error = QStringLiteral("this home has no lifts");
    else if (m_lifts->request(r, m_sim->time(), &error)) {
        emit log(QStringLiteral("lift %1: %2 from session %3%4")
                     .arg(r.liftName,
                          r.requestType == lift::requestEndSession ? QStringLiteral("end of session")
                                                                   : QStringLiteral("request for %1").arg(r.destinationFloor),
                          r.sessionId,
                          m_lifts->fault() == SimulatedLifts::Fault::None ? QString() : QStringLiteral(" (--lift-fault)")));
        if (m_lifts->takeChanged())
            publishLiftStates();
        return;
    }
    emit log(QStringLiteral("refused a lift request: %1").arg(error));
    if (m_options.server.statusOps)
        m_server.send(client, makeStatus(QStringLiteral("error"), error, m.id));
}

void RobotSimServer::onLoadMap(RosbridgeServer::ClientId client, const RosbridgeMessage &m)
{
    // nav2_msgs/srv/LoadMap: the map of the level whose `map` (or, without one, whose id) it names.
    const QString url = m.args.value(QStringLiteral("map_url")).toString();
    const Home &home = m_planning.home();
    int level = -1;
    for (size_t i = 0; i < home.levels.size(); ++i)
        if (url == QString::fromStdString(home.levels[i].map) || url == QString::fromStdString(home.levels[i].id))
            level = static_cast<int>(i);
    const bool faulted = m_lifts && m_lifts->fault() == SimulatedLifts::Fault::Map;
    const int result = faulted || level < 0 || url.isEmpty() ? lift::loadMapDoesNotExist : lift::loadMapSuccess;
    if (result == lift::loadMapSuccess)
        m_mapLevel = level;
    // The response's map is an empty grid: the simulated robot's floor is the home's, not pixels.
    const QJsonObject grid{{QStringLiteral("header"), encodePoseStamped({}, QStringLiteral("map"), stamp()).value(QStringLiteral("header"))},
                           {QStringLiteral("info"), QJsonObject{{QStringLiteral("resolution"), 0.05},
                                                                {QStringLiteral("width"), 0},
                                                                {QStringLiteral("height"), 0}}},
                           {QStringLiteral("data"), QJsonArray()}};
    m_server.send(client, makeServiceResponse(m.service, true, QJsonObject{{QStringLiteral("map"), grid}, {QStringLiteral("result"), result}}, m.id));
    emit log(result == lift::loadMapSuccess ? QStringLiteral("loaded the map %1").arg(url)
                                            : QStringLiteral("could not load the map %1%2").arg(url, faulted ? QStringLiteral(" (--lift-fault map)") : QString()));
}

void RobotSimServer::onInitialPose(const InitialPose &pose)
{
    const Real off = std::hypot(pose.pose.pose.x - m_sim->position().x(), pose.pose.pose.y - m_sim->position().y());
    emit log(off <= 1.0 ? QStringLiteral("initial pose set at (%1, %2)").arg(pose.pose.pose.x).arg(pose.pose.pose.y)
                        : QStringLiteral("initial pose (%1, %2) is %3 m from where the robot stands")
                              .arg(pose.pose.pose.x).arg(pose.pose.pose.y).arg(off, 0, 'f', 1));
}

void RobotSimServer::publishSightings()
{
    for (const LiveSimulation::Sighting &s : m_sim->takeSightings()) {
        const DetectionReport d{qs(m_planning.home().residents[size_t(s.resident)].id), qs(m_pre->floor().regionId(s.region)), s.time};
        m_server.publish(QLatin1String(topic::detections), encodeDetection(d));
        emit log(QStringLiteral("saw %1 in %2 at %3%4")
                     .arg(d.resident, d.region, qs(formatTimeOfDay(d.time)),
                          s.found ? QStringLiteral(" (found)") : s.available ? QString() : QStringLiteral(" (unavailable)")));
    }
}

void RobotSimServer::onReport()
{
    const RobotPose pose{{m_sim->position().x(), m_sim->position().y(), m_sim->yaw()}, QStringLiteral("map"), stamp()};
    m_server.publish(QLatin1String(topic::pose), encodePose(pose));
    if (m_lifts)
        publishLiftStates();
    if (m_plan)
        publishStatus(PlanStatus::State::Running);
    if (!m_goalId.isEmpty()) {
        const Seconds elapsed = m_sim->time() - m_goalStart;
        // NavigateThroughPoses's feedback (every release; Kilted adds waypoint_statuses).
        const auto duration = [](Seconds s) {
            const qint64 sec = qint64(std::max(0.0, s));
            return QJsonObject{{QStringLiteral("sec"), sec}, {QStringLiteral("nanosec"), qint64((std::max(0.0, s) - double(sec)) * 1e9)}};
        };
        const double speed = std::max(0.01, m_planning.home().params.robotSpeed);
        QJsonObject values{
            {QStringLiteral("current_pose"), encodePoseStamped(pose.pose, QStringLiteral("map"), pose.stamp)},
            {QStringLiteral("navigation_time"), duration(elapsed)},
            {QStringLiteral("estimated_time_remaining"), duration(m_sim->distanceRemaining() / speed)},
            {QStringLiteral("number_of_recoveries"), 0},
            {QStringLiteral("distance_remaining"), m_sim->distanceRemaining()},
            {QStringLiteral("number_of_poses_remaining"), m_sim->posesRemaining()}};
        if (kiltedShape())
            values.insert(QStringLiteral("waypoint_statuses"), QJsonArray());
        m_server.send(m_goalClient, makeActionFeedback(m_goalId, values));
    }
}

void RobotSimServer::publishStatus(PlanStatus::State state)
{
    // With a nav2 goal driving the robot, the plan's step is where the plan's clock is.
    const int step = m_goalId.isEmpty() ? m_sim->planStep() : m_plan->stepAt(m_sim->time());
    m_server.publish(QLatin1String(topic::status), encodeStatus({m_plan->planId, step, state}));
}

void RobotSimServer::endPlan(PlanStatus::State state)
{
    publishStatus(state);
    emit log(QStringLiteral("plan %1 %2 at %3").arg(m_plan->planId, planStateName(state),
                                                    qs(formatTimeOfDay(m_sim->time()))));
    m_plan.reset();
}

bool RobotSimServer::kiltedShape() const
{
    return m_options.nav2 == Nav2Release::Kilted || (m_options.nav2 == Nav2Release::Any && m_goalKilted);
}

QJsonObject RobotSimServer::resultValues(int goalStatus, const QString &errorText) const
{
    // rosbridge's values are GetResult's `result` member: Humble's result is one std_msgs/Empty
    // named result; Jazzy's is error_code and error_msg; Kilted adds waypoint_statuses.
    const bool humble = m_options.nav2 == Nav2Release::Humble || (m_options.nav2 == Nav2Release::Any && !m_goalKilted);
    if (humble)
        return {{QStringLiteral("result"), QJsonObject()}};
    const bool error = goalStatus == kGoalAborted;
    QJsonObject values{{QStringLiteral("error_code"), error ? kNav2Unknown : 0},
                       {QStringLiteral("error_msg"), error ? errorText : QString()}};
    if (kiltedShape())
        values.insert(QStringLiteral("waypoint_statuses"), QJsonArray());
    return values;
}

void RobotSimServer::endGoal(int goalStatus, const QString &errorText)
{
    // rosbridge's _success: every final status is result true, with nav2's result object.
    m_server.send(m_goalClient, makeActionResult(m_goalId, goalStatus, true, resultValues(goalStatus, errorText)));
    const QString what = goalStatus == kGoalSucceeded ? QStringLiteral("succeeded")
                         : goalStatus == kGoalCanceled ? QStringLiteral("was cancelled")
                                                       : QStringLiteral("was aborted: %1").arg(errorText);
    emit log(QStringLiteral("goal %1 %2").arg(m_goalId, what));
    const QString ended = std::exchange(m_goalId, QString());
    emit goalEnded(ended, goalStatus);
}

double RobotSimServer::stamp() const
{
    if (!m_running)
        return 0;
    // Local time of the simulated day, as a robot's clock would give it.
    const QDateTime midnight(QDate(m_date.year, m_date.month, m_date.day), QTime(0, 0));
    return double(midnight.toMSecsSinceEpoch()) / 1000.0 + m_sim->time();
}

} // namespace musb::robot
