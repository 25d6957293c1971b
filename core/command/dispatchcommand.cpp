// `musb dispatch HOME --robot ws://HOST:PORT --find … --at … --deadline … [--follow] [--token T]
// [--ca F] [--pin SHA256] [--nav2 off|humble|kilted]` (SPEC §10–§11): plan, send the plan to the
// robot and, with --follow, follow it — printing events, replanning on detections — until everyone
// is found, the deadline passes or Ctrl-C; then who was found, where and when, and who was not.

#include "context.h"
#include "signalquit.h"
#include "storeaccess.h"

#include "planner/planner.h"
#include "robotlink/databaserecorder.h"
#include "robotlink/planfollower.h"
#include "robotlink/rosbridgeclient.h"
#include "store/store.h"

#include <QCoreApplication>
#include <QJsonArray>
#include <QSslCertificate>
#include <QTimer>

#include <algorithm>
#include <memory>
#include <numeric>

namespace musb::command {

namespace {

using robot::LogLevel;
using robot::PlanFollower;
using robot::RosbridgeClient;

void declareOptions(Context &ctx)
{
    ctx.addHomeOptions();
    ctx.addQueryOptions();
    ctx.addDateOption();
    ctx.addValueOption(QStringLiteral("robot"), QStringLiteral("URL"), QStringLiteral("the robot's rosbridge, ws://HOST:PORT or wss://HOST:PORT"));
    ctx.addFlag(QStringLiteral("follow"), QStringLiteral("follow the search: replan on detections until everyone is found or the deadline"));
    ctx.addValueOption(QStringLiteral("token"), QStringLiteral("T"), QStringLiteral("bearer token for the WebSocket upgrade"));
    ctx.addValueOption(QStringLiteral("ca"), QStringLiteral("FILE"), QStringLiteral("wss: trust the CA certificates of this PEM file"));
    ctx.addValueOption(QStringLiteral("pin"), QStringLiteral("SHA256"), QStringLiteral("wss: accept the certificate with this SHA-256 fingerprint"));
    ctx.addValueOption(QStringLiteral("nav2"), QStringLiteral("off|humble|kilted"),
                       QStringLiteral("also send nav2's navigate_through_poses goal in that release's layout"), QStringLiteral("off"));
    ctx.addValueOption(QStringLiteral("connect-timeout"), QStringLiteral("SECONDS"),
                       QStringLiteral("without --follow: give up if the robot cannot be reached in this time"), QStringLiteral("30"));
    ctx.addJsonOption();
}

QString nameOf(const Home &home, const std::string &id)
{
    const Resident *r = home.findResident(id);
    return r && !r->name.empty() ? qs(r->name) + QStringLiteral(" (") + qs(id) + u')' : qs(id);
}

void printReport(QTextStream &out, const Home &home, const PlanFollower::Report &report)
{
    out << "\nSearch ended at " << timeString(report.end) << ": " << report.reason << " (" << report.plans
        << " plan" << (report.plans == 1 ? "" : "s") << " dispatched)\n";
    out << "Found (" << report.found.size() << "):\n";
    for (const PlanFollower::Found &f : report.found)
        out << "  " << nameOf(home, f.resident) << " in " << qs(f.region) << " at " << timeString(f.time) << '\n';
    if (report.found.empty())
        out << "  nobody\n";
    out << "Not found (" << report.notFound.size() << "), for the staff to look for:\n";
    for (const std::string &id : report.notFound)
        out << "  " << nameOf(home, id) << '\n';
    if (report.notFound.empty())
        out << "  nobody\n";
    out.flush();
}

QJsonObject reportJson(const Home &home, const PlanFollower &follower, const PlanFollower::Report &report)
{
    QJsonArray found;
    for (const PlanFollower::Found &f : report.found) {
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
    for (double ms : follower.replanMilliseconds())
        replanMs.append(ms);
    QJsonArray plannerMs;
    for (double ms : follower.replanPlannerMilliseconds())
        plannerMs.append(ms);
    return {{QStringLiteral("found"), found},
            {QStringLiteral("not_found"), notFound},
            {QStringLiteral("reason"), report.reason},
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
    return s;
}

/// Events as they happen, one a line, prefixed with the robot's time.
void printEvents(QTextStream &out, QTextStream &err, RosbridgeClient &client, PlanFollower &follower)
{
    QObject::connect(&client, &RosbridgeClient::stateChanged, &follower, [&](RosbridgeClient::State state) {
        if (state == RosbridgeClient::State::Ready)
            out << "robot: connected to " << client.settings().url.toDisplayString() << Qt::endl;
        else if (state == RosbridgeClient::State::Disconnected && !client.lastError().isEmpty())
            out << "robot: disconnected: " << client.lastError() << Qt::endl;
    });
    QObject::connect(&client, &RosbridgeClient::log, &follower, [&](LogLevel level, const QString &line) {
        if (level != LogLevel::Info)
            err << (level == LogLevel::Error ? "error: " : "warning: ") << line << Qt::endl;
    });
    QObject::connect(&follower, &PlanFollower::log, &follower, [&](LogLevel level, const QString &line) {
        if (level != LogLevel::Info)
            err << (level == LogLevel::Error ? "error: " : "warning: ") << line << Qt::endl;
    });
    QObject::connect(&follower, &PlanFollower::dispatched, &follower, [&](const QString &id, int n) {
        out << timeString(follower.robotTime()) << "  dispatched plan " << id << (n > 1 ? " (replanned)" : "") << Qt::endl;
    });
    QObject::connect(&follower, &PlanFollower::redispatched, &follower, [&](const QString &id) {
        out << timeString(follower.robotTime()) << "  re-dispatched plan " << id << " after reconnecting" << Qt::endl;
    });
    QObject::connect(&follower, &PlanFollower::detected, &follower, [&](const Detection &d) {
        out << timeString(d.time) << "  seen " << qs(d.resident) << " in " << qs(d.region) << Qt::endl;
    });
    QObject::connect(&follower, &PlanFollower::residentFound, &follower, [&](const QString &r, const QString &region, Seconds t) {
        out << timeString(t) << "  found " << r << " in " << region << Qt::endl;
    });
}

} // namespace

int dispatchCommand(Context &ctx)
{
    declareOptions(ctx);
    ctx.parse();
    const Date date = ctx.date();
    ctx.checkQueryUsage();
    const RosbridgeClient::Settings settings = clientSettings(ctx);
    const bool follow = ctx.isSet(QStringLiteral("follow"));
    const double connectTimeout = ctx.number(QStringLiteral("connect-timeout"), 30);
    LoadedHome loaded = ctx.loadHome(date);
    Query query = ctx.query(loaded, date);

    // With a database the detections come from it (the follower reads them) and go into it, and
    // every plan sent is kept in its history.
    std::unique_ptr<store::Store> database;
    std::unique_ptr<robot::DatabaseRecorder> recorder;
    if (ctx.isSet(QStringLiteral("db"))) {
        database = openStore(ctx);
        recorder = std::make_unique<robot::DatabaseRecorder>(*database, ctx.value(QStringLiteral("home")),
                                                            settings.url.toDisplayString());
        query.seen = ctx.seen(loaded.home());
    }
    const Precomputation pre(loaded.home(), date, loaded.learned.get());
    RosbridgeClient client;
    client.setSettings(settings);
    PlanFollower follower(pre, client, recorder.get());
    follower.setOptions({settings.nav2, true, pre.milliseconds()});
    // With --json the report alone goes to stdout; the events then go to stderr.
    printEvents(ctx.json() ? ctx.err() : ctx.out(), ctx.err(), client, follower);

    int exitCode = ExitOk;
    QObject::connect(&follower, &PlanFollower::finished, &follower, [&](const PlanFollower::Report &report) {
        if (ctx.json())
            ctx.writeJson(reportJson(loaded.home(), follower, report));
        else
            printReport(ctx.out(), loaded.home(), report);
        // Let the cancel reach the robot before leaving.
        QTimer::singleShot(300, &follower, [] { QCoreApplication::quit(); });
    });
    if (!follow) {
        // Dispatch only: done once the plan has been handed to a ready link; no replanning.
        QObject::disconnect(&client, &RosbridgeClient::detectionReceived, &follower, nullptr);
        QObject::connect(&client, &RosbridgeClient::ready, &follower, [&] {
            ctx.out() << "plan " << follower.planId() << " sent; not following (use --follow)" << Qt::endl;
            QTimer::singleShot(300, &follower, [] { QCoreApplication::quit(); });
        });
        QTimer::singleShot(int(connectTimeout * 1000), &follower, [&] {
            if (client.state() == RosbridgeClient::State::Ready)
                return;
            ctx.err() << "musb dispatch: could not reach the robot: " << client.lastError() << Qt::endl;
            exitCode = ExitInput;
            QCoreApplication::quit();
        });
    }
    onTerminationSignal(&follower, [&] { follower.stop(QStringLiteral("stopped by the user")); });

    follower.start(query); // InputError → exit 1
    client.open();
    QCoreApplication::exec();
    client.close();
    if (follow && !follower.replanMilliseconds().empty()) {
        const auto &ms = follower.replanMilliseconds();
        const auto &planner = follower.replanPlannerMilliseconds();
        const auto mean = [](const std::vector<double> &v) { return std::accumulate(v.begin(), v.end(), 0.0) / double(v.size()); };
        ctx.err() << "replanning, detection to new plan sent: mean " << QString::number(mean(ms), 'f', 1)
                  << " ms, max " << QString::number(*std::max_element(ms.begin(), ms.end()), 'f', 1)
                  << " ms over " << ms.size() << " replans (the planner: mean " << QString::number(mean(planner), 'f', 1)
                  << " ms)" << Qt::endl;
    }
    return exitCode;
}

} // namespace musb::command
