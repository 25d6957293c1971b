#include "planfollower.h"

#include "followerstore.h"

#include "planner/error.h"
#include "planner/floor.h"

#include <QDateTime>
#include <QJsonDocument>
#include <QRandomGenerator>

#include <algorithm>

namespace musb::robot {

namespace {

QString qs(const std::string &s)
{
    return QString::fromStdString(s);
}

QString timeText(Seconds t)
{
    return qs(formatTimeOfDay(t));
}

} // namespace

PlanFollower::PlanFollower(const Precomputation &pre, RosbridgeClient &client, FollowerStore *store,
                           QObject *parent)
    : QObject(parent)
    , m_pre(pre)
    , m_client(client)
    , m_store(store)
    , m_planner(std::make_unique<Planner>(pre))
    , m_session(QString::number(QRandomGenerator::global()->generate(), 16))
{
    connect(&client, &RosbridgeClient::detectionReceived, this, &PlanFollower::onDetection);
    connect(&client, &RosbridgeClient::planStatusReceived, this, &PlanFollower::onStatus);
    connect(&client, &RosbridgeClient::poseChanged, this, &PlanFollower::onPose);
    connect(&client, &RosbridgeClient::ready, this, &PlanFollower::onReady);
    connect(&client, &RosbridgeClient::stateChanged, this, &PlanFollower::onState);
    connect(&client, &RosbridgeClient::robotStatus, this, &PlanFollower::onRobotStatus);
    m_wallDeadline.setSingleShot(true);
    connect(&m_wallDeadline, &QTimer::timeout, this, [this] { finish(QStringLiteral("the deadline passed")); });
}

PlanFollower::~PlanFollower() = default;

void PlanFollower::start(Query query)
{
    if (m_store) {
        try {
            std::vector<Detection> known = m_store->detections(query.date);
            query.seen.insert(query.seen.begin(), known.begin(), known.end());
        } catch (const std::exception &e) {
            say(LogLevel::Error, QStringLiteral("could not read the day's detections: %1").arg(QString::fromUtf8(e.what())));
        }
    }
    Plan plan = m_planner->plan(query); // throws InputError before anything changes
    m_query = query;
    m_seen = query.seen;
    m_remaining = query.find;
    m_found.clear();
    m_replanMs.clear();
    m_replanPlannerMs.clear();
    m_robotTime = query.start;
    m_replanPending = false;
    m_endReason.clear();
    m_active = true;
    dispatchPlan(std::move(plan));

    // A robot that goes silent must not keep the search open past the deadline on the wall clock.
    const QDateTime deadline(QDate(query.date.year, query.date.month, query.date.day),
                             QTime(0, 0).addSecs(int(std::min(query.deadline, kDaySeconds - 1))));
    const qint64 ms = QDateTime::currentDateTime().msecsTo(deadline);
    if (ms > 0 && ms < 24 * 3600 * 1000)
        m_wallDeadline.start(int(ms));
}

void PlanFollower::stop(const QString &reason)
{
    if (m_active)
        finish(reason);
}

void PlanFollower::dispatchPlan(Plan plan)
{
    const QString id = QStringLiteral("%1-%2").arg(m_session).arg(++m_plans);
    m_dispatch = PlanDispatch::build(plan, m_pre.floor(), id, m_options.nav2,
                                     m_pre.home().params.sensingRange, m_options.precomputeMs);
    m_client.dispatch(m_dispatch.plan, m_dispatch.path, m_dispatch.goal);
    m_plan = std::move(plan);
    m_redispatch = false;
    emit dispatched(id, m_plans);
    if (!m_store)
        return;
    // Kept once this event is handled: the database's transaction is not on the way to the robot.
    QTimer::singleShot(0, this, [this, id, residents = m_remaining, date = m_query.date, json = m_dispatch.plan.plan] {
        try {
            m_store->recordPlan(date, residents, QJsonDocument(json).toJson(QJsonDocument::Compact));
        } catch (const std::exception &e) {
            say(LogLevel::Error, QStringLiteral("could not keep plan %1: %2").arg(id, QString::fromUtf8(e.what())));
        }
    });
}

void PlanFollower::onDetection(const DetectionReport &report)
{
    QElapsedTimer clock;
    clock.start();
    const Home &home = m_pre.home();
    const int resident = home.residentIndex(report.resident.toStdString());
    const RegionIndex region = m_pre.floor().indexOf(report.region.toStdString());
    if (resident < 0 || region < 0) {
        say(LogLevel::Warning, QStringLiteral("ignored a detection of %1 in %2: not in this home")
                                   .arg(report.resident, report.region));
        return;
    }
    const Detection d{report.resident.toStdString(), report.region.toStdString(), report.time};
    m_seen.push_back(d);
    emit detected(d);
    const auto it = std::find(m_remaining.begin(), m_remaining.end(), d.resident);
    // Found: queried, not found yet, available (a resident met while unavailable is only seen).
    const bool found = m_active && it != m_remaining.end() && d.time < m_query.deadline
                       && m_pre.availability(resident, d.time) > 0.5;
    if (found) {
        m_remaining.erase(it);
        m_found.push_back({d.resident, d.region, d.time});
        say(LogLevel::Info, QStringLiteral("found %1 in %2 at %3").arg(report.resident, report.region, timeText(d.time)));
        emit residentFound(report.resident, report.region, d.time);
        if (m_remaining.empty()) {
            keepDetection(d);
            advanceClock(d.time);
            finish(QStringLiteral("everyone was found"));
            return;
        }
        if (m_options.autoReplan) {
            if (replan(d.time, robotRegion(region))) {
                m_replanMs.push_back(double(clock.nsecsElapsed()) / 1e6);
                m_replanPlannerMs.push_back(m_plan->planMs);
            }
        } else {
            m_replanPending = true;
            m_pendingRegion = robotRegion(region);
            emit replanWaiting(report.resident);
        }
    }
    // Kept after the replan: the database's transaction is not on the way to the robot.
    keepDetection(d);
    advanceClock(d.time);
}

void PlanFollower::keepDetection(const Detection &d)
{
    if (!m_store)
        return;
    try {
        m_store->addDetection(m_query.date, d);
    } catch (const std::exception &e) {
        say(LogLevel::Error, QStringLiteral("could not keep a detection: %1").arg(QString::fromUtf8(e.what())));
    }
}

void PlanFollower::confirmReplan()
{
    if (!m_active || !m_replanPending)
        return;
    m_replanPending = false;
    replan(m_robotTime, robotRegion(m_pendingRegion));
}

RegionIndex PlanFollower::robotRegion(RegionIndex fallback) const
{
    if (m_pose) {
        const RegionIndex r = m_pre.floor().regionAt(*m_pose);
        if (r >= 0)
            return r;
    }
    return fallback;
}

bool PlanFollower::replan(Seconds t, RegionIndex at)
{
    if (t >= m_query.deadline) {
        finish(QStringLiteral("the deadline passed"));
        return false;
    }
    Query q = m_query;
    q.find = m_remaining;
    q.start = t;
    q.from = m_pre.floor().regionId(at);
    q.seen = m_seen;
    try {
        Plan plan = m_planner->plan(q);
        m_client.cancel(planId());
        dispatchPlan(std::move(plan));
        return true;
    } catch (const InputError &e) {
        say(LogLevel::Error, QStringLiteral("cannot replan: %1").arg(QString::fromUtf8(e.what())));
        return false;
    }
}

void PlanFollower::onStatus(const PlanStatus &status)
{
    if (!m_active || !m_plan || status.planId != planId())
        return; // an earlier plan's last words
    // The step is progress, not the clock: a robot may run ahead of or behind its plan.
    switch (status.state) {
    case PlanStatus::State::Running:
        break;
    case PlanStatus::State::Done:
        finish(QStringLiteral("the deadline passed"));
        break;
    case PlanStatus::State::Cancelled:
        finish(QStringLiteral("the robot cancelled the plan"));
        break;
    case PlanStatus::State::Aborted:
        finish(QStringLiteral("the robot aborted the plan"));
        break;
    }
}

void PlanFollower::onPose(const RobotPose &pose)
{
    m_pose = Point(pose.pose.x, pose.pose.y);
    if (pose.stamp <= 0)
        return;
    // The robot's clock: its stamp as local time, when it falls on the query's date.
    const QDateTime when = QDateTime::fromMSecsSinceEpoch(qint64(pose.stamp * 1000));
    const Date &d = m_query.date;
    if (when.date() == QDate(d.year, d.month, d.day))
        advanceClock(when.time().msecsSinceStartOfDay() / 1000.0);
}

void PlanFollower::onReady()
{
    if (!m_active || !m_redispatch)
        return;
    m_client.dispatch(m_dispatch.plan, m_dispatch.path, m_dispatch.goal);
    m_redispatch = false;
    say(LogLevel::Info, QStringLiteral("re-dispatched plan %1 after reconnecting").arg(planId()));
    emit redispatched(planId());
}

void PlanFollower::onRobotStatus(const QString &level, const QString &text)
{
    // A refused plan (or goal) never runs: the search is over, the staff take over.
    if (m_active && level == u"error" && text.contains(planId()))
        finish(QStringLiteral("the robot refused the plan: %1").arg(text));
}

void PlanFollower::onState(RosbridgeClient::State state)
{
    if (state == RosbridgeClient::State::Disconnected && m_active)
        m_redispatch = true;
}

void PlanFollower::advanceClock(Seconds t)
{
    m_robotTime = std::max(m_robotTime, t);
    if (m_active && m_robotTime >= m_query.deadline)
        finish(QStringLiteral("the deadline passed"));
}

void PlanFollower::finish(const QString &reason)
{
    if (!m_active)
        return;
    m_active = false;
    m_replanPending = false;
    m_wallDeadline.stop();
    m_endReason = reason;
    if (m_plan)
        m_client.cancel(planId()); // the robot stops searching; the staff take over
    say(LogLevel::Info, QStringLiteral("search ended: %1").arg(reason));
    emit finished(report());
}

PlanFollower::Report PlanFollower::report() const
{
    Report r;
    r.found = m_found;
    r.notFound = m_remaining;
    r.end = std::min(m_robotTime, m_query.deadline);
    r.reason = m_endReason;
    r.plans = m_plans;
    return r;
}

} // namespace musb::robot
