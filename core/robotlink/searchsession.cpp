#include "searchsession.h"

#include "followerstore.h"

#include "document/qtstring.h"
#include "model/error.h"
#include "model/floor.h"

#include <QDateTime>
#include <QJsonDocument>
#include <QRandomGenerator>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace musb::robot {

namespace {

QString timeText(Seconds t)
{
    return qs(formatTimeOfDay(t));
}

QString liftName(const Home &home, int connector)
{
    const Connector &c = home.connectors[size_t(connector)];
    return qs(c.name.empty() ? c.id : c.name);
}

} // namespace

SearchSession::SearchSession(const Precomputation &pre, RosbridgeClient &client, FollowerStore *store,
                           QObject *parent)
    : QObject(parent)
    , m_base(&pre)
    , m_pre(&pre)
    , m_client(client)
    , m_store(store)
    , m_planner(std::make_unique<SearchPlanner>(pre, Options().planner))
    , m_session(QString::number(QRandomGenerator::global()->generate(), 16))
{
    connect(&client, &RosbridgeClient::detectionReceived, this, &SearchSession::onDetection);
    connect(&client, &RosbridgeClient::planStatusReceived, this, &SearchSession::onStatus);
    connect(&client, &RosbridgeClient::poseChanged, this, &SearchSession::onPose);
    connect(&client, &RosbridgeClient::ready, this, &SearchSession::onReady);
    connect(&client, &RosbridgeClient::stateChanged, this, &SearchSession::onState);
    connect(&client, &RosbridgeClient::robotStatus, this, &SearchSession::onRobotStatus);
    connect(&client, &RosbridgeClient::feedbackReceived, this, &SearchSession::onFeedback);
    connect(&client, &RosbridgeClient::goalEnded, this, &SearchSession::onGoalEnded);
    m_wallDeadline.setSingleShot(true);
    connect(&m_wallDeadline, &QTimer::timeout, this, [this] {
        // The deadline is here by the wall clock: the search ends at it, and says so at its time
        // (a silent robot's clock stood still at the start).
        advanceClock(m_query.deadline);
        finish(Outcome::DeadlinePassed, IssueText{QT_TRANSLATE_NOOP("Issue", "the deadline passed")});
    });
    connect(&m_storePoll, &QTimer::timeout, this, &SearchSession::pollStore);
    connect(&m_wallClock, &QTimer::timeout, this, [this] {
        if (m_active && !m_clockHeard)
            advanceClock(m_query.start + double(m_sinceStart.elapsed()) / 1000.0);
    });
}

SearchSession::~SearchSession() = default;

void SearchSession::start(Query query)
{
    std::vector<Detection> stored;
    if (m_store) {
        try {
            stored = m_store->detections(query.date);
            query.seen.insert(query.seen.begin(), stored.begin(), stored.end());
        } catch (const std::exception &e) {
            say(LogLevel::Error, QStringLiteral("could not read the day's detections: %1").arg(QString::fromUtf8(e.what())));
        }
    }
    if (m_ride)
        m_ride->abort(QStringLiteral("a new search began"));
    if (m_pre != m_base || m_planner->kind() != m_options.planner) {
        m_planner = std::make_unique<SearchPlanner>(*m_base, m_options.planner);
        m_pre = m_base;
        m_amended.reset();
    }
    Plan plan = m_planner->plan(query); // throws InputError before anything changes
    m_query = query;
    m_seen = query.seen;
    m_looks = m_planner->noLooks();
    m_searchesKept = query.start;
    m_remaining = query.find;
    m_found.clear();
    m_replanMs.clear();
    m_replanPlannerMs.clear();
    m_robotTime = query.start;
    m_replanPending = false;
    m_goalFailuresInRow = 0;
    m_goalFailures.clear();
    m_outcome = Outcome::Running;
    m_endReason = {};
    m_rides.clear();
    m_leg.reset();
    m_level = std::max(0, m_pre->floor().level(plan.from));
    m_pose.reset();
    m_clockHeard = false;
    m_sinceStart.start();
    m_wallClock.start(1000);
    m_stored = std::move(stored);
    if (m_store && m_options.storePollMs > 0)
        m_storePoll.start(m_options.storePollMs);
    m_active = true;
    if (ridesLifts())
        m_client.enableLifts(); // before the first leg: its ride needs the lift's states
    dispatchPlan(std::move(plan));

    // A robot that goes silent must not keep the search open past the deadline on the wall clock.
    const QDateTime deadline(QDate(query.date.year, query.date.month, query.date.day),
                             QTime(0, 0).addSecs(int(std::min(query.deadline, kDaySeconds - 1))));
    qint64 ms = QDateTime::currentDateTime().msecsTo(deadline);
    // A search on another day (a simulated robot's clock, --at in the past): its window's
    // length from now, so that a silent robot never keeps it open for ever.
    if (ms <= 0 || ms >= 24 * 3600 * 1000)
        ms = qint64((query.deadline - query.start) * 1000);
    if (ms > 0)
        m_wallDeadline.start(int(std::min<qint64>(ms, 24 * 3600 * 1000)));
}

void SearchSession::stop(const QString &reason)
{
    if (m_active)
        finish(Outcome::Stopped, IssueText{"%1", {issuearg::words(reason.toStdString())}});
}

void SearchSession::dispatchPlan(Plan plan)
{
    const QString id = QStringLiteral("%1-%2").arg(m_session).arg(++m_plans);
    const Floor &floor = m_pre->floor();
    // A building's plan goes a leg at a time: up to the first lift ride, which the app rides.
    m_leg.reset();
    if (ridesLifts()) {
        const PlanLeg first = planLegs(plan, floor).front();
        if (first.endsInRide())
            m_leg = first;
    }
    const Plan leg = m_leg ? firstLeg(plan, floor) : Plan();
    const Plan &sent = m_leg ? leg : plan;
    m_dispatch = PlanDispatch::build(sent, floor, id, m_options.nav2, m_pre->home().params.sensingRange,
                                     m_options.precomputeMs);
    if (m_leg) {
        const Home &home = m_pre->home();
        m_dispatch.plan.plan.insert(QStringLiteral("leg"),
                                    QJsonObject{{QStringLiteral("level"), qs(m_pre->floor().levelId(m_leg->level))},
                                                {QStringLiteral("lift"), qs(home.connectors[size_t(m_leg->connector)].id)},
                                                {QStringLiteral("to_level"), qs(m_pre->floor().levelId(m_leg->toLevel))}});
        say(LogLevel::Info, QStringLiteral("plan %1 goes a leg at a time: this one ends at %2 to %3")
                                .arg(id, liftName(home, m_leg->connector), qs(home.levelName(m_leg->toLevel))));
    }
    m_goalPoses = m_dispatch.goalPoses;
    // Never a goal without poses (a plan that only rests): the running goal is cancelled by the
    // dispatch and the robot waits where it is.
    if (m_options.nav2 != Nav2Layout::Off && m_dispatch.goal.isEmpty())
        say(LogLevel::Info, QStringLiteral("plan %1 has nowhere to drive: no nav2 goal, the robot waits").arg(id));
    m_client.dispatch(m_dispatch.plan, m_dispatch.path, m_dispatch.goal);
    if (!m_dispatch.goal.isEmpty())
        m_progress = {0, int(m_goalPoses.size()), Progress::Unit::Waypoints};
    else
        m_progress = {0, int(std::count_if(sent.visits.begin(), sent.visits.end(),
                                           [](const Visit &v) { return v.searchStart.has_value(); })),
                      Progress::Unit::RoomsSearched};
    m_plan = std::move(plan); // `sent` may be it: last
    m_redispatch = false;
    emit dispatched(id, m_plans);
    emit progressChanged(m_progress);
    keep(QStringLiteral("plan %1").arg(id),
         [this, residents = m_remaining, date = m_query.date, json = m_dispatch.plan.plan] {
             m_store->recordPlan(date, residents, QJsonDocument(json).toJson(QJsonDocument::Compact));
         },
         When::Later);
}

void SearchSession::onDetection(const DetectionReport &report)
{
    QElapsedTimer clock;
    clock.start();
    const RegionIndex region = m_pre->floor().indexOf(report.region.toStdString());
    if (m_pre->home().residentIndex(report.resident.toStdString()) < 0 || region < 0) {
        say(LogLevel::Warning, QStringLiteral("ignored a detection of %1 in %2: not in this home")
                                   .arg(report.resident, report.region));
        return;
    }
    const Detection d{report.resident.toStdString(), report.region.toStdString(), report.time, DetectionSource::Robot};
    m_clockHeard = true; // a detection carries the robot's time
    // The replan starts where the robot met them, at its time.
    if (takeDetection(d, clock, d.time, robotRegion(region)))
        return; // kept before the report
    // Kept after the replan: the database's transaction is not on the way to the robot.
    keepDetection(d);
    advanceClock(d.time);
}

void SearchSession::addSighting(const Detection &sighting)
{
    QElapsedTimer clock;
    clock.start();
    if (m_pre->home().residentIndex(sighting.resident) < 0 || m_pre->floor().indexOf(sighting.region) < 0) {
        say(LogLevel::Warning, QStringLiteral("ignored a sighting of %1 in %2: not in this home")
                                   .arg(qs(sighting.resident), qs(sighting.region)));
        return;
    }
    // Staff were elsewhere, perhaps minutes ago: their time is not the robot's clock, and the
    // replan starts from where the robot is now.
    takeDetection(sighting, clock, std::max(m_robotTime, m_query.start), lastKnownRegion());
}

bool SearchSession::removeSighting(const Detection &sighting)
{
    const auto seen = std::find(m_seen.begin(), m_seen.end(), sighting);
    if (seen == m_seen.end())
        return false;
    m_seen.erase(seen);
    const auto found = std::find_if(m_found.begin(), m_found.end(), [&](const Found &f) {
        return f.resident == sighting.resident && f.region == sighting.region && f.time == sighting.time;
    });
    if (found == m_found.end() || !m_active) {
        if (m_active)
            replan(std::max(m_robotTime, m_query.start), lastKnownRegion()); // the belief without it
        return true;
    }
    m_found.erase(found);
    // Back into the query where it had her: before the first still sought who came after her.
    const auto order = [&](const std::string &id) { return std::find(m_query.find.begin(), m_query.find.end(), id); };
    const auto at = std::find_if(m_remaining.begin(), m_remaining.end(),
                                 [&](const std::string &id) { return order(id) > order(sighting.resident); });
    m_remaining.insert(at, sighting.resident);
    say(LogLevel::Info, QStringLiteral("the sighting of %1 in %2 at %3 was taken back: %1 is sought again")
                            .arg(qs(sighting.resident), qs(sighting.region), timeText(sighting.time)));
    replan(std::max(m_robotTime, m_query.start), lastKnownRegion());
    return true;
}

void SearchSession::pollStore()
{
    if (!m_active || !m_store)
        return;
    std::vector<Detection> now;
    try {
        now = m_store->detections(m_query.date);
    } catch (const std::exception &e) {
        say(LogLevel::Warning, QStringLiteral("could not read the day's detections again: %1").arg(QString::fromUtf8(e.what())));
        return;
    }
    const std::vector<Detection> before = std::exchange(m_stored, now);
    // Taken back elsewhere: in the store at the last read, gone now.
    for (const Detection &d : before)
        if (m_active && std::find(now.begin(), now.end(), d) == now.end())
            removeSighting(d);
    // Recorded elsewhere: in the store, unknown to the search (its own robot's it knows before
    // they are kept, the studio's it was given before they were read back).
    for (const Detection &d : now)
        if (m_active && std::find(m_seen.begin(), m_seen.end(), d) == m_seen.end()) {
            say(LogLevel::Info, QStringLiteral("%1 recorded elsewhere: %2 in %3 at %4")
                                    .arg(d.source == DetectionSource::Staff ? QStringLiteral("a staff sighting")
                                                                            : QStringLiteral("a detection"),
                                         qs(d.resident), qs(d.region), timeText(d.time)));
            addSighting(d);
        }
}

bool SearchSession::takeDetection(const Detection &d, const QElapsedTimer &clock, Seconds replanAt, RegionIndex from)
{
    m_seen.push_back(d);
    emit detected(d);
    const int resident = m_pre->home().residentIndex(d.resident);
    const RegionIndex region = m_pre->floor().indexOf(d.region);
    const auto it = std::find(m_remaining.begin(), m_remaining.end(), d.resident);
    // Found: queried, not found yet, available (a resident met while unavailable is only seen;
    // one met away from such an appointment's room has skipped it and is free).
    const bool found = m_active && it != m_remaining.end() && d.time < m_query.deadline
                       && m_pre->availableWhenSeen(resident, d.time, region);
    if (!found)
        return false;
    const bool byRobot = d.source == DetectionSource::Robot;
    if (byRobot)
        advanceClock(d.time); // the replan it causes comes after it, and is stamped so
    m_remaining.erase(it);
    m_found.push_back({d.resident, d.region, d.time});
    say(LogLevel::Info, QString::fromLatin1(byRobot ? "found %1 in %2 at %3" : "staff saw %1 in %2 at %3")
                            .arg(qs(d.resident), qs(d.region), timeText(d.time)));
    emit residentFound(qs(d.resident), qs(d.region), d.time);
    if (m_remaining.empty()) {
        if (byRobot) {
            keepDetection(d);
            advanceClock(d.time);
        }
        finish(Outcome::EveryoneFound, IssueText{QT_TRANSLATE_NOOP("Issue", "everyone was found")});
        return true;
    }
    if (m_options.autoReplan) {
        if (replan(replanAt, from)) {
            m_replanMs.push_back(double(clock.nsecsElapsed()) / 1e6);
            m_replanPlannerMs.push_back(m_plan->planMs);
        }
    } else {
        m_replanPending = true;
        m_pendingRegion = from;
        emit replanWaiting(qs(d.resident));
    }
    return false;
}

void SearchSession::keepDetection(const Detection &d)
{
    keep(QStringLiteral("a detection"), [this, d, date = m_query.date] { m_store->addDetection(date, d); }, When::Now);
}

void SearchSession::keep(const QString &what, std::function<void()> write, When when)
{
    if (!m_store)
        return;
    auto attempt = [this, what, write = std::move(write)] {
        try {
            write();
        } catch (const std::exception &e) {
            say(LogLevel::Error, QStringLiteral("could not keep %1: %2").arg(what, QString::fromUtf8(e.what())));
        }
    };
    if (when == When::Now)
        attempt();
    else
        QTimer::singleShot(0, this, std::move(attempt));
}

void SearchSession::confirmReplan()
{
    if (!m_active || !m_replanPending)
        return;
    m_replanPending = false;
    replan(m_robotTime, robotRegion(m_pendingRegion));
}

RegionIndex SearchSession::robotRegion(RegionIndex fallback) const
{
    if (m_pose) {
        const RegionIndex r = m_pre->floor().regionAt(*m_pose, m_level);
        if (r >= 0)
            return r;
    }
    return fallback;
}

RegionIndex SearchSession::lastKnownRegion() const
{
    // The robot's last pose; else where the plan has it now; else where the search began.
    const Floor &floor = m_pre->floor();
    RegionIndex planned = m_plan ? floor.regionAt(m_plan->positionAt(m_robotTime)) : -1;
    if (planned < 0)
        planned = m_plan ? m_plan->from : floor.indexOf(m_query.from);
    return robotRegion(planned);
}

bool SearchSession::replan(Seconds t, RegionIndex at, std::optional<Seconds> executed)
{
    if (t >= m_query.deadline) {
        finish(Outcome::DeadlinePassed, IssueText{QT_TRANSLATE_NOOP("Issue", "the deadline passed")});
        return false;
    }
    LookMemory looks = m_looks; // the current plan's looks are added once, with the plan replacing it
    if (m_plan)
        m_planner->recordPlan(*m_plan, executed.value_or(t), looks);
    keepSearches(executed.value_or(t), When::Later);
    Query q = m_query;
    q.find = m_remaining;
    q.start = t;
    q.from = m_pre->floor().regionId(at);
    q.seen = m_seen;
    try {
        Plan plan = m_planner->plan(q, &looks);
        m_looks = std::move(looks);
        m_client.cancel(planId());
        dispatchPlan(std::move(plan));
        return true;
    } catch (const InputError &e) {
        say(LogLevel::Error, QStringLiteral("cannot replan: %1").arg(QString::fromUtf8(e.what())));
        return false;
    }
}

void SearchSession::onStatus(const PlanStatus &status)
{
    if (!m_active || !m_plan || status.planId != planId() || m_legEnded == planId())
        return; // an earlier plan's last words, or a leg's whose ride is under way
    // The step is progress, not the clock: a robot may run ahead of or behind its plan.
    if (m_progress.unit == Progress::Unit::RoomsSearched) {
        // Rooms searched: the plan's searches begun by the robot's step.
        const Seconds t = m_plan->query.start + status.step * m_plan->dt;
        const int searched = int(std::count_if(m_plan->visits.begin(), m_plan->visits.end(), [t](const Visit &v) {
            return v.searchStart && *v.searchStart < t;
        }));
        setProgress(status.state == PlanStatus::State::Done ? m_progress.total : searched);
    }
    switch (status.state) {
    case PlanStatus::State::Running:
        break;
    case PlanStatus::State::Done:
        if (m_leg) // at the lift's door: the ride is the app's
            beginRide();
        else
            finish(Outcome::DeadlinePassed, IssueText{QT_TRANSLATE_NOOP("Issue", "the deadline passed")});
        break;
    case PlanStatus::State::Cancelled:
        finish(Outcome::Stopped, IssueText{QT_TRANSLATE_NOOP("Issue", "the robot cancelled the plan")});
        break;
    case PlanStatus::State::Aborted:
        finish(Outcome::RobotFailed, IssueText{QT_TRANSLATE_NOOP("Issue", "the robot aborted the plan")});
        break;
    }
}

void SearchSession::setProgress(int done)
{
    const Progress p{std::clamp(done, 0, m_progress.total), m_progress.total, m_progress.unit};
    if (p == m_progress)
        return;
    m_progress = p;
    emit progressChanged(m_progress);
}

void SearchSession::onFeedback(const QString &goalId, const QJsonObject &values)
{
    if (!m_active || goalId != RosbridgeClient::goalIdFor(planId()) || m_progress.unit != Progress::Unit::Waypoints)
        return;
    // NavigateThroughPoses feedback (every nav2 release): number_of_poses_remaining.
    const QJsonValue remaining = values.value(QStringLiteral("number_of_poses_remaining"));
    if (remaining.isDouble())
        setProgress(m_progress.total - remaining.toInt());
}

void SearchSession::onGoalEnded(const GoalOutcome &outcome)
{
    if (!m_active || !m_plan || outcome.goalId != RosbridgeClient::goalIdFor(planId()) || m_legEnded == planId())
        return; // an earlier plan's goal, or a leg's whose ride is under way
    if (outcome.kind == GoalOutcome::Kind::Succeeded) {
        m_goalFailuresInRow = 0;
        setProgress(m_progress.total);
        if (m_leg) { // at the lift's door: the ride is the app's
            beginRide();
            return;
        }
        // The route is done before the plan's time is up (nav2 keeps its own pace): the next
        // part of the search is a new plan from here, unless that would be a moment's worth.
        const Seconds routeStart = m_plan->query.start;
        if (m_query.deadline - m_robotTime <= m_plan->dt || m_robotTime <= routeStart) {
            finish(Outcome::RouteCompleted, IssueText{QT_TRANSLATE_NOOP("Issue", "the robot completed its route")});
            return;
        }
        say(LogLevel::Info, QStringLiteral("the robot completed the route of plan %1 at %2: planning the next part")
                                .arg(planId(), timeText(m_robotTime)));
        // The whole route is driven, every search of it done, whatever the plan's clock says.
        if (!replan(m_robotTime, lastKnownRegion(), std::numeric_limits<Seconds>::infinity()) && m_active)
            finish(Outcome::RouteCompleted, IssueText{QT_TRANSLATE_NOOP("Issue", "the robot completed its route")});
        return;
    }
    // Aborted, refused, or cancelled by someone else: replan from the last pose, a few times.
    const QString why = outcome.kind == GoalOutcome::Kind::Canceled
                            ? QStringLiteral("the robot cancelled the goal")
                            : outcome.why;
    const GoalFailure failure{planId(), m_robotTime, why};
    m_goalFailures.push_back(failure);
    ++m_goalFailuresInRow;
    emit goalFailed(failure);
    if (m_goalFailuresInRow > m_options.maxGoalFailures) {
        finish(Outcome::RobotFailed,
               IssueText{QT_TRANSLATE_NOOP("Issue", "the robot failed %1 goals in a row (the last: %2); the staff take over the search"),
                         {issuearg::count(size_t(m_goalFailuresInRow)), issuearg::words(why.toStdString())}});
        return;
    }
    say(LogLevel::Warning, QStringLiteral("plan %1: %2; replanning from the robot's last pose (retry %3 of %4)")
                               .arg(planId(), why).arg(m_goalFailuresInRow).arg(m_options.maxGoalFailures));
    if (!replan(m_robotTime, lastKnownRegion()) && m_active)
        finish(Outcome::RobotFailed,
               IssueText{QT_TRANSLATE_NOOP("Issue", "%1, and no new plan could be made; the staff take over the search"),
                         {issuearg::words(why.toStdString())}});
}

void SearchSession::onPose(const RobotPose &pose)
{
    m_pose = Point(pose.pose.x, pose.pose.y);
    if (pose.stamp <= 0)
        return;
    // The robot's clock: its stamp as local time, when it falls on the query's date.
    const QDateTime when = QDateTime::fromMSecsSinceEpoch(qint64(pose.stamp * 1000));
    const Date &d = m_query.date;
    if (when.date() == QDate(d.year, d.month, d.day)) {
        m_clockHeard = true;
        advanceClock(when.time().msecsSinceStartOfDay() / 1000.0);
    }
}

void SearchSession::onReady()
{
    if (!m_active || !m_redispatch || (m_ride && m_ride->isActive()))
        return; // a ride under way goes on (or goes stale); its end plans anew
    m_redispatch = false;
    // The robot's clock has moved on past the plan's first step: sent again, the plan would
    // restart a robot that lost it (a restarted robot) from its own start. Plan from now instead.
    if (m_plan && m_robotTime > m_plan->query.start + m_plan->dt) {
        if (replan(m_robotTime, lastKnownRegion())) {
            say(LogLevel::Info, QStringLiteral("planned again from %1 after reconnecting: plan %2").arg(timeText(m_robotTime), planId()));
            emit redispatched(planId());
        }
        return;
    }
    m_client.dispatch(m_dispatch.plan, m_dispatch.path, m_dispatch.goal);
    say(LogLevel::Info, QStringLiteral("re-dispatched plan %1 after reconnecting").arg(planId()));
    emit redispatched(planId());
}

void SearchSession::onRobotStatus(const QString &level, const QString &text)
{
    // A refused plan (or goal) never runs: the search is over, the staff take over.
    if (m_active && level == u"error" && text.contains(planId()))
        finish(Outcome::RobotFailed, IssueText{QT_TRANSLATE_NOOP("Issue", "the robot refused the plan: %1"),
                                               {issuearg::words(text.toStdString())}});
}

void SearchSession::onState(RosbridgeClient::State state)
{
    if (state == RosbridgeClient::State::Disconnected && m_active)
        m_redispatch = true;
}

void SearchSession::advanceClock(Seconds t)
{
    // The progress shows the robot's clock to the second: a new second is news.
    const bool newSecond = std::floor(t) > std::floor(m_robotTime);
    m_robotTime = std::max(m_robotTime, t);
    if (newSecond)
        emit progressChanged(m_progress);
    if (m_active && m_robotTime >= m_query.deadline)
        finish(Outcome::DeadlinePassed, IssueText{QT_TRANSLATE_NOOP("Issue", "the deadline passed")});
}

void SearchSession::keepSearches(Seconds until, When when)
{
    if (!m_plan || !m_store)
        return;
    std::vector<RegionSearch> searches;
    for (const Visit &v : m_plan->visits) {
        if (!v.searchStart || !v.searchEnd)
            continue;
        const Seconds start = std::max(*v.searchStart, m_searchesKept);
        const Seconds end = std::min(*v.searchEnd, until);
        if (end > start)
            searches.push_back({m_pre->floor().regionId(v.region), start, end});
    }
    m_searchesKept = std::max(m_searchesKept, until);
    if (!searches.empty())
        keep(QStringLiteral("the robot's searches"),
             [this, date = m_query.date, searches = std::move(searches)] { m_store->addSearches(date, searches); }, when);
}

void SearchSession::finish(Outcome outcome, IssueText reasonText)
{
    const QString reason = qs(reasonText.english());
    if (!m_active)
        return;
    m_active = false;
    m_outcome = outcome;
    m_replanPending = false;
    m_wallDeadline.stop();
    m_wallClock.stop();
    m_storePoll.stop();
    m_endReason = std::move(reasonText);
    if (m_ride && m_ride->isActive())
        m_ride->abort(reason);
    if (m_plan) {
        keepSearches(std::min(m_robotTime, m_query.deadline), When::Now);
        m_client.cancel(planId()); // the robot stops searching; the staff take over
    }
    say(outcome == Outcome::RobotFailed ? LogLevel::Error : LogLevel::Info, QStringLiteral("search ended: %1").arg(reason));
    emit finished(report());
}

SearchSession::Report SearchSession::report() const
{
    Report r;
    r.found = m_found;
    r.notFound = m_remaining;
    r.end = std::min(m_robotTime, m_query.deadline);
    r.outcome = m_outcome;
    r.reason = qs(m_endReason.english());
    r.reasonText = m_endReason;
    r.plans = m_plans;
    r.goalFailures = m_goalFailures;
    r.rides = m_rides;
    return r;
}

Seconds SearchSession::robotTime() const
{
    if (m_clockHeard || !m_active || !m_sinceStart.isValid())
        return m_robotTime;
    return std::max(m_robotTime, std::min(m_query.deadline, m_query.start + double(m_sinceStart.elapsed()) / 1000.0));
}

bool SearchSession::ridesLifts() const
{
    return m_options.rideLifts && m_pre->floor().isMultiLevel();
}

void SearchSession::beginRide()
{
    if (!m_leg || (m_ride && m_ride->isActive()))
        return;
    const PlanLeg leg = *std::exchange(m_leg, std::nullopt);
    m_legEnded = planId(); // its status and its goal's end may both say so: one ride
    const Home &home = m_pre->home();
    const Connector &lift = home.connectors[size_t(leg.connector)];
    const auto stopOn = [&](int level) -> const ConnectorStop * {
        for (const ConnectorStop &s : lift.stops)
            if (home.levelIndex(s.level) == level)
                return &s;
        return nullptr;
    };
    const ConnectorStop *there = stopOn(leg.toLevel);
    LiftRide::Request r;
    r.lift = qs(lift.id);
    r.liftLabel = liftName(home, leg.connector);
    r.fromFloor = qs(m_pre->floor().levelId(leg.level));
    r.toFloor = qs(m_pre->floor().levelId(leg.toLevel));
    r.fromFloorName = qs(home.levelName(leg.level));
    r.toFloorName = qs(home.levelName(leg.toLevel));
    if (size_t(leg.toLevel) < home.levels.size())
        r.mapUrl = qs(home.levels[size_t(leg.toLevel)].map);
    if (there)
        r.arrival = {there->door.x(), there->door.y(), 0};
    const Seconds fixed = lift.fixedSeconds(leg.level, leg.toLevel);
    r.waitLimit = m_options.liftWaitFactor * std::max<Real>(lift.meanWaitSeconds, 1);
    r.doorSeconds = lift.doorSeconds;
    r.rideLimit = m_options.liftWaitFactor * std::max<Real>(fixed, 10);
    if (!m_ride) {
        m_ride = std::make_unique<LiftRide>(m_client, QStringLiteral("musb-") + m_session);
        connect(m_ride.get(), &LiftRide::log, this, &SearchSession::log);
        connect(m_ride.get(), &LiftRide::stageChanged, this, [this](LiftRide::Stage, const QString &text) {
            emit liftChanged(text);
        });
        connect(m_ride.get(), &LiftRide::finished, this, &SearchSession::onRideFinished);
    }
    m_ride->setLimits(m_options.liftLimits);
    m_rideStart = m_robotTime;
    m_rideExecuted = m_plan ? m_plan->query.start + leg.endStep * m_plan->dt : m_robotTime;
    m_rideLeg = leg;
    m_ride->start(r, m_client.hasPose() ? m_client.latestPose().stamp : 0);
}

void SearchSession::onRideFinished(const LiftRide::Result &result)
{
    const PlanLeg leg = m_rideLeg;
    const LiftRide::Request &r = m_ride->request();
    m_rides.push_back({r.liftLabel, r.fromFloorName, r.toFloorName, m_rideStart, m_robotTime, result.ok, result.why});
    if (result.failure == LiftRide::Failure::Stopped || !m_active)
        return;
    const Floor &floor = m_pre->floor();
    if (result.ok) {
        m_level = leg.toLevel;
        m_pose = Point(r.arrival.x, r.arrival.y);
        emit levelChanged(m_level);
        say(LogLevel::Info, QStringLiteral("on %1 at %2: planning from %3")
                                .arg(r.toFloorName, timeText(m_robotTime), qs(floor.regionId(leg.rideTo))));
        replan(m_robotTime, leg.rideTo, m_rideExecuted);
        return;
    }
    if (!result.whereabouts) {
        finish(Outcome::RobotFailed,
               IssueText{QT_TRANSLATE_NOOP("Issue", "%1; the robot may be in %2 between floors, and the staff take over"),
                         {issuearg::words(result.why.toStdString()), issuearg::words(r.liftLabel.toStdString())}});
        return;
    }
    // Where it started, at the lift's door: on without that lift.
    m_level = leg.level;
    m_pose.reset();
    excludeLift(leg.connector);
    say(LogLevel::Warning, QStringLiteral("%1: planning again without %2").arg(result.why, r.liftLabel));
    if (replan(m_robotTime, leg.rideFrom, m_rideExecuted) && m_plan)
        for (const Issue &w : m_plan->warnings)
            say(LogLevel::Warning, QStringLiteral("without %1: %2").arg(r.liftLabel, qs(w.message)));
}

void SearchSession::excludeLift(int connector)
{
    Home home = m_pre->home();
    home.connectors[size_t(connector)].robotAllowed = false;
    auto amended = std::make_unique<Precomputation>(home, m_pre->date(), &m_pre->learned());
    m_planner = std::make_unique<SearchPlanner>(*amended, m_options.planner);
    m_pre = amended.get();
    m_amended = std::move(amended);
}

} // namespace musb::robot
