#include "robotsimserver.h"

#include "nav2goal.h"

#include "planner/floor.h"
#include "planner/planner.h"
#include "planner/simworld.h"

#include <QDateTime>

#include <cmath>

namespace musb::robot {

namespace {

/// action_msgs/msg/GoalStatus.
constexpr int kGoalSucceeded = 4;
constexpr int kGoalCanceled = 5;
constexpr int kGoalAborted = 6;

/// A plan whose start is this close to the running clock continues the robot's day (a replan);
/// any other resets the simulated home to the plan's start.
constexpr Seconds kContinueAhead = 60;
constexpr Seconds kContinueBehind = 600;

QString qs(const std::string &s)
{
    return QString::fromStdString(s);
}

} // namespace

RobotSimServer::RobotSimServer(Home home, QObject *parent)
    : QObject(parent)
    , m_home(std::move(home))
{
    connect(&m_server, &RosbridgeServer::received, this, &RobotSimServer::onReceived);
    connect(&m_server, &RosbridgeServer::log, this, &RobotSimServer::log);
    connect(&m_tick, &QTimer::timeout, this, &RobotSimServer::onTick);
    connect(&m_report, &QTimer::timeout, this, &RobotSimServer::onReport);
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
    m_pre = std::make_unique<Precomputation>(m_home, date);
    m_world = std::make_unique<SimWorld>(*m_pre);
    m_sim = std::make_unique<LiveSimulation>(*m_world, SimulationOptions::forHome(m_home), m_options.seed);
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
    // /musb/plan_path is for RViz; the robot has nothing to do with it.
}

void RobotSimServer::onPlan(RosbridgeServer::ClientId client, const PlanMessage &message)
{
    if (m_plan && m_plan->planId == message.planId) {
        emit log(QStringLiteral("plan %1 is already running").arg(message.planId));
        return; // an app re-dispatching after a reconnect
    }
    QString error;
    std::optional<ReceivedPlan> plan = ReceivedPlan::read(message.planId, message.plan, m_home, m_pre->floor(), &error);
    if (!plan) {
        emit log(QStringLiteral("refused: %1").arg(error));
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
        endGoal(kGoalCanceled, false);
    endPlan(PlanStatus::State::Cancelled);
}

void RobotSimServer::onGoal(RosbridgeServer::ClientId client, const RosbridgeMessage &m)
{
    if (!m.id.isEmpty() && m.id == m_goalId)
        return; // re-sent after a reconnect: already under way
    QString error;
    const std::optional<std::vector<PlanarPose>> poses = Nav2Goal::read(m.args, &error);
    if (!poses) {
        m_server.send(client, makeStatus(QStringLiteral("error"), error, m.id));
        m_server.send(client, makeActionResult(m.id, kGoalAborted, false));
        return;
    }
    if (!m_goalId.isEmpty())
        endGoal(kGoalCanceled, false); // preempted by the new goal
    std::vector<Point> points;
    for (const PlanarPose &p : *poses)
        points.emplace_back(p.x, p.y);
    m_sim->followPoses(points);
    m_goalId = m.id.isEmpty() ? QStringLiteral("goal") : m.id;
    m_goalClient = client;
    m_goalStart = m_sim->time();
    m_running = true;
    emit log(QStringLiteral("driving goal %1 through %2 poses").arg(m_goalId).arg(points.size()));
}

void RobotSimServer::onCancelGoal(RosbridgeServer::ClientId client, const QString &goalId)
{
    if (goalId == m_endedGoalId)
        return; // over already (e.g. cancelled with its plan a moment ago)
    if (goalId != m_goalId || m_goalId.isEmpty()) {
        m_server.send(client, makeStatus(QStringLiteral("warning"), QStringLiteral("no goal %1 under way").arg(goalId), goalId));
        return;
    }
    m_sim->stop();
    endGoal(kGoalCanceled, false);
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
            endGoal(kGoalCanceled, false);
        endPlan(PlanStatus::State::Done);
    }
    if (!m_goalId.isEmpty() && !m_sim->busy())
        endGoal(kGoalSucceeded, true);
}

void RobotSimServer::publishSightings()
{
    for (const LiveSimulation::Sighting &s : m_sim->takeSightings()) {
        const DetectionReport d{qs(m_home.residents[size_t(s.resident)].id), qs(m_pre->floor().regionId(s.region)), s.time};
        m_server.publish(QLatin1String(topic::detections), encodeDetection(d));
        emit detectionPublished(d.resident, d.region, d.time);
        emit log(QStringLiteral("saw %1 in %2 at %3%4")
                     .arg(d.resident, d.region, qs(formatTimeOfDay(d.time)),
                          s.found ? QStringLiteral(" (found)") : s.available ? QString() : QStringLiteral(" (unavailable)")));
    }
}

void RobotSimServer::onReport()
{
    const RobotPose pose{{m_sim->position().x(), m_sim->position().y(), m_sim->yaw()}, QStringLiteral("map"), stamp()};
    m_server.publish(QLatin1String(topic::pose), encodePose(pose));
    if (m_plan)
        publishStatus(PlanStatus::State::Running);
    if (!m_goalId.isEmpty()) {
        const Seconds elapsed = m_sim->time() - m_goalStart;
        const QJsonObject values{
            {QStringLiteral("current_pose"), encodePoseStamped(pose.pose, QStringLiteral("map"), pose.stamp)},
            {QStringLiteral("navigation_time"), QJsonObject{{QStringLiteral("sec"), int(elapsed)}, {QStringLiteral("nanosec"), 0}}},
            {QStringLiteral("number_of_poses_remaining"), m_sim->posesRemaining()},
            {QStringLiteral("distance_remaining"), m_sim->distanceRemaining()},
            {QStringLiteral("number_of_recoveries"), 0}};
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

void RobotSimServer::endGoal(int goalStatus, bool success)
{
    m_server.send(m_goalClient, makeActionResult(m_goalId, goalStatus, success,
                                                 {{QStringLiteral("error_code"), 0}, {QStringLiteral("error_msg"), QString()}}));
    emit log(QStringLiteral("goal %1 %2").arg(m_goalId, success ? QStringLiteral("succeeded") : QStringLiteral("ended")));
    m_endedGoalId = m_goalId;
    m_goalId.clear();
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
