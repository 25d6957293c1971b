// `musb dispatch HOME --robot ws://HOST:PORT --find … --at … --deadline … [--follow] [--token T]
// [--ca F] [--pin SHA256] [--nav2 off|humble|kilted] [--goal-silence S] [--lifts app|robot]
// [--lift-requests TOPIC] [--lift-states TOPIC]` (SPEC §10–§11, §14): plan,
// send the plan to the robot and, with --follow, follow it through a robot::SearchSession — the
// same class the studio's robot panel drives — printing its events, until everyone is found, the
// deadline passes, the robot keeps failing its goals, or Ctrl-C; then who was found, where and
// when, and who was not, and every lift ride. In a building the app rides the lifts between the
// plan's legs (robot::LiftRide) unless --lifts robot leaves that to the robot's fleet adapter. Exit codes (docs/robotlink.md): 0 the search ran with the robot in
// contact; 1 input faults, or the robot let the search down; 3 the robot was never reached
// (within --connect-timeout); 4 contact was lost and not back when the search ended, or the robot
// took the link and never said anything (no pose, no status); 5 the robot
// refused the link (HTTP 401: final, not retried); 6 stopped (Ctrl-C, SIGTERM).

#include "command/context.h"
#include "command/planneroption.h"
#include "command/signalquit.h"
#include "command/storeaccess.h"

#include "planning/planner.h"
#include "robotlink/databaserecorder.h"
#include "robotlink/rosbridgeclient.h"
#include "robotlink/searchsession.h"
#include "store/store.h"
#include "planning/planningcontext.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QJsonArray>
#include <QSslCertificate>
#include <QTimer>

#include <algorithm>
#include <memory>
#include <numeric>

namespace musb::command {

namespace {

/// dispatch's own exit codes beside 0, 1 and 2 (docs/robotlink.md).
enum DispatchExit : int {
    ExitNeverReached = 3, ///< no link to the robot came up within --connect-timeout
    ExitLost = 4,         ///< the link was up and was down when the search ended
    ExitRefused = 5,      ///< the robot refused the link (HTTP 401): final
    ExitStopped = 6,      ///< Ctrl-C or SIGTERM
};

using robot::LogLevel;
using robot::SearchSession;
using robot::RosbridgeClient;

void declareOptions(Context &ctx)
{
    ctx.addHomeOptions();
    ctx.addQueryOptions();
    addPlannerOption(ctx);
    ctx.addDateOption();
    ctx.addValueOption(QStringLiteral("robot"), QStringLiteral("URL"), QStringLiteral("the robot's rosbridge, ws://HOST:PORT or wss://HOST:PORT"));
    ctx.addFlag(QStringLiteral("follow"), QStringLiteral("follow the search: replan on detections until everyone is found or the deadline"));
    ctx.addValueOption(QStringLiteral("token"), QStringLiteral("T"), QStringLiteral("bearer token for the WebSocket upgrade"));
    ctx.addValueOption(QStringLiteral("ca"), QStringLiteral("FILE"), QStringLiteral("wss: trust the CA certificates of this PEM file"));
    ctx.addValueOption(QStringLiteral("pin"), QStringLiteral("SHA256"), QStringLiteral("wss: accept the certificate with this SHA-256 fingerprint"));
    ctx.addValueOption(QStringLiteral("nav2"), QStringLiteral("off|humble|kilted"),
                       QStringLiteral("also send nav2's navigate_through_poses goal in that release's layout"), QStringLiteral("off"));
    ctx.addValueOption(QStringLiteral("goal-silence"), QStringLiteral("SECONDS"),
                       QStringLiteral("a nav2 goal with neither feedback nor result for this long counts as refused"), QStringLiteral("10"));
    ctx.addValueOption(QStringLiteral("connect-timeout"), QStringLiteral("SECONDS"),
                       QStringLiteral("give up (exit 3) if the robot cannot be reached in this time"), QStringLiteral("30"));
    ctx.addValueOption(QStringLiteral("silence"), QStringLiteral("SECONDS"),
                       QStringLiteral("with --follow: warn when the robot sends nothing for this long"), QStringLiteral("30"));
    ctx.addValueOption(QStringLiteral("lifts"), QStringLiteral("app|robot"),
                       QStringLiteral("in a building, who rides the lifts: the app, a leg per level (rmf_lift_msgs), or the robot's own fleet adapter"),
                       QStringLiteral("app"));
    ctx.addValueOption(QStringLiteral("lift-requests"), QStringLiteral("TOPIC"),
                       QStringLiteral("the lift adapter's request topic"), QString::fromLatin1(robot::topic::liftRequests));
    ctx.addValueOption(QStringLiteral("lift-states"), QStringLiteral("TOPIC"),
                       QStringLiteral("the lift adapter's state topic"), QString::fromLatin1(robot::topic::liftStates));
    ctx.addJsonOption();
}

QString nameOf(const Home &home, const std::string &id)
{
    const Resident *r = home.findResident(id);
    return r && !r->name.empty() ? qs(r->name) + QStringLiteral(" (") + qs(id) + u')' : qs(id);
}

void printReport(QTextStream &out, const Home &home, const SearchSession::Report &report)
{
    out << "\nSearch ended at " << timeString(report.end) << ": " << report.reason << " (" << report.plans
        << " plan" << (report.plans == 1 ? "" : "s") << " dispatched)\n";
    out << "Found (" << report.found.size() << "):\n";
    for (const SearchSession::Found &f : report.found)
        out << "  " << nameOf(home, f.resident) << " in " << qs(f.region) << " at " << timeString(f.time) << '\n';
    if (report.found.empty())
        out << "  nobody\n";
    if (!report.goalFailures.empty()) {
        out << "The robot's goals that failed (" << report.goalFailures.size() << "):\n";
        for (const SearchSession::GoalFailure &f : report.goalFailures)
            out << "  " << timeString(f.time) << " plan " << f.planId << ": " << f.why << '\n';
    }
    if (!report.rides.empty()) {
        out << "Lift rides (" << report.rides.size() << "):\n";
        for (const SearchSession::Ride &r : report.rides)
            out << "  " << timeString(r.start) << "–" << timeString(r.end) << "  " << r.lift << ", " << r.from << " → "
                << r.to << (r.ok ? QString() : QStringLiteral(": failed: ") + r.why) << '\n';
    }
    out << "Not found (" << report.notFound.size() << "), for the staff to look for:\n";
    for (const std::string &id : report.notFound)
        out << "  " << nameOf(home, id) << '\n';
    if (report.notFound.empty())
        out << "  nobody\n";
    out.flush();
}

QJsonObject reportJson(const Home &home, const SearchSession &session, const SearchSession::Report &report)
{
    QJsonArray found;
    for (const SearchSession::Found &f : report.found) {
        const Resident *r = home.findResident(f.resident);
        found.append(QJsonObject{{QStringLiteral("resident"), qs(f.resident)},
                                 {QStringLiteral("name"), r ? qs(r->name) : QString()},
                                 {QStringLiteral("region"), qs(f.region)},
                                 {QStringLiteral("time"), timeString(f.time)}});
    }
    QJsonArray notFound;
    for (const std::string &id : report.notFound) {
        const Resident *r = home.findResident(id);
        notFound.append(QJsonObject{{QStringLiteral("resident"), qs(id)}, {QStringLiteral("name"), r ? qs(r->name) : QString()}});
    }
    QJsonArray replanMs;
    for (double ms : session.replanMilliseconds())
        replanMs.append(ms);
    QJsonArray plannerMs;
    for (double ms : session.replanPlannerMilliseconds())
        plannerMs.append(ms);
    QJsonArray failures;
    for (const SearchSession::GoalFailure &f : report.goalFailures)
        failures.append(QJsonObject{{QStringLiteral("plan_id"), f.planId},
                                    {QStringLiteral("time"), timeString(f.time)},
                                    {QStringLiteral("why"), f.why}});
    QJsonArray rides;
    for (const SearchSession::Ride &r : report.rides)
        rides.append(QJsonObject{{QStringLiteral("lift"), r.lift},
                                 {QStringLiteral("from_level"), r.from},
                                 {QStringLiteral("to_level"), r.to},
                                 {QStringLiteral("start"), timeString(r.start)},
                                 {QStringLiteral("end"), timeString(r.end)},
                                 {QStringLiteral("ok"), r.ok},
                                 {QStringLiteral("why"), r.why}});
    return {{QStringLiteral("found"), found},
            {QStringLiteral("rides"), rides},
            {QStringLiteral("not_found"), notFound},
            {QStringLiteral("reason"), report.reason},
            {QStringLiteral("robot_failed"), report.failed()},
            {QStringLiteral("goal_failures"), failures},
            {QStringLiteral("end"), timeString(report.end)},
            {QStringLiteral("plans"), report.plans},
            {QStringLiteral("replan_ms"), replanMs},
            {QStringLiteral("replan_planner_ms"), plannerMs}};
}

RosbridgeClient::Settings clientSettings(const Context &ctx)
{
    RosbridgeClient::Settings s;
    s.url = QUrl(ctx.required(QStringLiteral("robot")));
    if (!s.url.isValid() || (s.url.scheme() != u"ws" && s.url.scheme() != u"wss") || s.url.host().isEmpty())
        throw CommandExit::usage(QStringLiteral("--robot must be ws://HOST:PORT or wss://HOST:PORT"));
    s.token = ctx.value(QStringLiteral("token")).toUtf8();
    s.caFile = ctx.value(QStringLiteral("ca"));
    if (!s.caFile.isEmpty() && QSslCertificate::fromPath(s.caFile).isEmpty())
        throw CommandExit::input(s.caFile + QStringLiteral(": no PEM certificate in it"));
    s.pinnedSha256 = ctx.value(QStringLiteral("pin")).toLatin1();
    const std::optional<robot::Nav2Layout> nav2 = robot::parseNav2Layout(ctx.value(QStringLiteral("nav2")));
    if (!nav2)
        throw CommandExit::usage(QStringLiteral("--nav2 must be off, humble or kilted"));
    s.nav2 = *nav2;
    const double silence = ctx.number(QStringLiteral("goal-silence"), 10);
    if (!(silence >= 0.1 && silence <= 3600))
        throw CommandExit::usage(QStringLiteral("--goal-silence must be a number of seconds in [0.1, 3600]"));
    s.goalSilenceMs = int(silence * 1000);
    s.liftRequestsTopic = ctx.value(QStringLiteral("lift-requests"));
    s.liftStatesTopic = ctx.value(QStringLiteral("lift-states"));
    if (const QString problem = robot::liftTopicsProblem(s.liftRequestsTopic, s.liftStatesTopic); !problem.isEmpty())
        throw CommandExit::usage(problem);
    return s;
}

/// Events as they happen, one a line, prefixed with the robot's time.
void printEvents(QTextStream &out, QTextStream &err, RosbridgeClient &client, SearchSession &session)
{
    QObject::connect(&client, &RosbridgeClient::stateChanged, &session, [&](RosbridgeClient::State state) {
        if (state == RosbridgeClient::State::Ready)
            out << "robot: connected to " << client.settings().url.toDisplayString() << Qt::endl;
        else if (state == RosbridgeClient::State::Disconnected && !client.lastError().isEmpty())
            out << "robot: disconnected: " << client.lastError() << Qt::endl;
    });
    QObject::connect(&client, &RosbridgeClient::log, &session, [&](LogLevel level, const QString &line) {
        if (level != LogLevel::Info)
            err << (level == LogLevel::Error ? "error: " : "warning: ") << line << Qt::endl;
    });
    QObject::connect(&session, &SearchSession::log, &session, [&](LogLevel level, const QString &line) {
        if (level != LogLevel::Info)
            err << (level == LogLevel::Error ? "error: " : "warning: ") << line << Qt::endl;
    });
    QObject::connect(&session, &SearchSession::dispatched, &session, [&](const QString &id, int n) {
        out << timeString(session.robotTime()) << "  dispatched plan " << id << (n > 1 ? " (replanned)" : "") << Qt::endl;
    });
    QObject::connect(&session, &SearchSession::redispatched, &session, [&](const QString &id) {
        out << timeString(session.robotTime()) << "  re-dispatched plan " << id << " after reconnecting" << Qt::endl;
    });
    QObject::connect(&session, &SearchSession::detected, &session, [&](const Detection &d) {
        out << timeString(d.time) << "  seen " << qs(d.resident) << " in " << qs(d.region) << Qt::endl;
    });
    QObject::connect(&session, &SearchSession::residentFound, &session, [&](const QString &r, const QString &region, Seconds t) {
        out << timeString(t) << "  found " << r << " in " << region << Qt::endl;
    });
    QObject::connect(&session, &SearchSession::liftChanged, &session, [&](const QString &activity) {
        if (!activity.isEmpty())
            out << timeString(session.robotTime()) << "  lift: " << activity << Qt::endl;
    });
    QObject::connect(&session, &SearchSession::levelChanged, &session, [&](int level) {
        out << timeString(session.robotTime()) << "  the robot is on " << qs(session.precomputation().home().levelName(level))
            << Qt::endl;
    });
}

} // namespace

int dispatchCommand(Context &ctx)
{
    declareOptions(ctx);
    ctx.parse();
    const Date date = ctx.date();
    ctx.checkQueryUsage();
    const PlannerId kind = plannerOption(ctx); // exit 2 for the oracle or a walk
    const RosbridgeClient::Settings settings = clientSettings(ctx);
    const QString lifts = ctx.value(QStringLiteral("lifts"));
    if (lifts != u"app" && lifts != u"robot")
        throw CommandExit::usage(QStringLiteral("--lifts must be app or robot"));
    const bool follow = ctx.isSet(QStringLiteral("follow"));
    const double connectTimeout = ctx.number(QStringLiteral("connect-timeout"), 30);
    const double silence = ctx.number(QStringLiteral("silence"), 30);
    if (!(silence > 0))
        throw CommandExit::usage(QStringLiteral("--silence must be a positive number of seconds"));
    LoadedHome loaded = ctx.loadHome(date);
    Query query = ctx.query(loaded, date);

    // With a database the detections come from it (the session reads them) and go into it, and
    // every plan sent is kept in its history.
    std::unique_ptr<store::Store> database;
    std::unique_ptr<robot::DatabaseRecorder> recorder;
    if (ctx.isSet(QStringLiteral("db"))) {
        database = openStore(ctx);
        recorder = std::make_unique<robot::DatabaseRecorder>(*database, ctx.value(QStringLiteral("home")),
                                                            settings.url.toDisplayString());
        query.seen = ctx.seen(loaded.home());
    }
    PlanningContext planning(loaded.home(), loaded.learned);
    const Precomputation &pre = *planning.precomputation(date);
    RosbridgeClient client;
    client.setSettings(settings);
    SearchSession session(pre, client, recorder.get());
    SearchSession::Options options;
    options.nav2 = settings.nav2;
    options.precomputeMs = pre.milliseconds();
    options.planner = kind;
    options.rideLifts = lifts == u"app";
    session.setOptions(options);
    // With --json the report alone goes to stdout; the events then go to stderr.
    printEvents(ctx.json() ? ctx.err() : ctx.out(), ctx.err(), client, session);

    int exitCode = ExitOk;
    // What the link did, for the exit code: ever up, refused for good, stopped by the user.
    bool contact = false;
    int endCode = ExitOk; // set by what ends the search early
    // Heard: the robot said something of its own (a pose, a status, a detection, a goal's
    // feedback). A link that comes up and stays silent is no contact (it ended with exit 0).
    bool heard = false;
    QElapsedTimer sinceHeard;
    const auto hear = [&] {
        heard = true;
        sinceHeard.restart();
    };
    QObject::connect(&client, &RosbridgeClient::poseChanged, &session, hear);
    QObject::connect(&client, &RosbridgeClient::planStatusReceived, &session, hear);
    QObject::connect(&client, &RosbridgeClient::detectionReceived, &session, hear);
    QObject::connect(&client, &RosbridgeClient::feedbackReceived, &session, hear);
    QObject::connect(&client, &RosbridgeClient::robotStatus, &session, hear);
    QObject::connect(&client, &RosbridgeClient::liftStateReceived, &session, hear);
    QObject::connect(&client, &RosbridgeClient::ready, &session, [&] {
        contact = true;
        if (!heard)
            sinceHeard.start(); // silence counts from the link
    });
    QTimer silenceCheck;
    double warnedAt = 0;
    if (follow) {
        QObject::connect(&silenceCheck, &QTimer::timeout, &session, [&] {
            if (client.state() != RosbridgeClient::State::Ready || !sinceHeard.isValid())
                return;
            const double quiet = double(sinceHeard.elapsed()) / 1000;
            if (quiet < silence || quiet < warnedAt + silence)
                return;
            warnedAt = quiet;
            ctx.err() << timeString(session.robotTime()) << "  warning: the robot has sent nothing for "
                      << int(quiet) << " s (no pose, no status)" << Qt::endl;
        });
        silenceCheck.start(1000);
    }
    QObject::connect(&client, &RosbridgeClient::stateChanged, &session, [&](RosbridgeClient::State state) {
        if (state != RosbridgeClient::State::Disconnected ||
            client.lastFailure().kind != robot::LinkFailure::Kind::Unauthorized || endCode != ExitOk)
            return;
        endCode = ExitRefused; // a wrong token stays wrong: no retrying for ever
        client.close();
        if (session.isActive())
            session.stop(client.lastError());
        else
            QCoreApplication::quit();
    });
    QObject::connect(&session, &SearchSession::finished, &session, [&](const SearchSession::Report &report) {
        if (ctx.json())
            ctx.writeJson(reportJson(loaded.home(), session, report));
        else
            printReport(ctx.out(), loaded.home(), report);
        if (endCode != ExitOk) {
            exitCode = endCode;
        } else if (!contact) {
            ctx.err() << "musb dispatch: the robot was never reached: " << client.lastError() << Qt::endl;
            exitCode = ExitNeverReached;
        } else if (client.state() != RosbridgeClient::State::Ready) {
            ctx.err() << "musb dispatch: contact with the robot was lost: " << client.lastError() << Qt::endl;
            exitCode = ExitLost;
        } else if (follow && !heard) {
            ctx.err() << "musb dispatch: the robot took the link but never sent a pose or a status "
                         "(is its side of the search running?)" << Qt::endl;
            exitCode = ExitLost;
        } else if (report.failed()) {
            ctx.err() << "musb dispatch: " << report.reason << Qt::endl;
            exitCode = ExitInput;
        }
        // Let the cancel reach the robot before leaving.
        QTimer::singleShot(300, &session, [] { QCoreApplication::quit(); });
    });
    if (!follow) {
        // Dispatch only: done once the plan has been handed to a ready link; no replanning.
        QObject::disconnect(&client, &RosbridgeClient::detectionReceived, &session, nullptr);
        // Done once the plan (and its nav2 goal, on the goal's own connection) is written.
        const auto leave = [&] {
            ctx.out() << "plan " << session.planId() << " sent; not following (use --follow)" << Qt::endl;
            QTimer::singleShot(300, &session, [] { QCoreApplication::quit(); });
        };
        QObject::connect(&client, &RosbridgeClient::ready, &session, [&, leave] {
            if (!session.planHasGoal())
                leave();
        });
        QObject::connect(&client, &RosbridgeClient::goalSent, &session, [leave] { leave(); });
    }
    // Never reached within the timeout: said, and the search (if followed) ends now.
    QTimer::singleShot(int(connectTimeout * 1000), &session, [&] {
        if (contact || endCode != ExitOk)
            return;
        ctx.err() << "musb dispatch: could not reach the robot in " << connectTimeout << " s: " << client.lastError()
                  << Qt::endl;
        endCode = ExitNeverReached;
        exitCode = ExitNeverReached;
        if (follow && session.isActive())
            session.stop(QStringLiteral("the robot was never reached"));
        else
            QCoreApplication::quit();
    });
    QObject::connect(&session, &SearchSession::goalFailed, &session, [&](const SearchSession::GoalFailure &f) {
        (ctx.json() ? ctx.err() : ctx.out()) << timeString(f.time) << "  plan " << f.planId << ": " << f.why << Qt::endl;
    });
    onTerminationSignal(&session, [&] {
        if (endCode == ExitOk)
            endCode = ExitStopped;
        if (session.isActive())
            session.stop(QStringLiteral("stopped by the user"));
        else
            QCoreApplication::quit();
    });

    session.start(query); // InputError → exit 1
    client.open();
    QCoreApplication::exec();
    client.close();
    if (!follow && exitCode == ExitOk && endCode != ExitOk)
        exitCode = endCode;
    if (follow && !session.replanMilliseconds().empty()) {
        const auto &ms = session.replanMilliseconds();
        const auto &planner = session.replanPlannerMilliseconds();
        const auto mean = [](const std::vector<double> &v) { return std::accumulate(v.begin(), v.end(), 0.0) / double(v.size()); };
        ctx.err() << "replanning, detection to new plan sent: mean " << QString::number(mean(ms), 'f', 1)
                  << " ms, max " << QString::number(*std::max_element(ms.begin(), ms.end()), 'f', 1)
                  << " ms over " << ms.size() << " replans (the planner: mean " << QString::number(mean(planner), 'f', 1)
                  << " ms)" << Qt::endl;
    }
    return exitCode;
}

} // namespace musb::command
