// `musb simulate HOME --strategy … --find … --at … --deadline … --seed S` (SPEC §7, §10): one run
// of the simulator with its trace — the robot's and the residents' positions over time, the robot's
// actions and detections — and its metrics; `--png` draws the floor with the robot's path.

#include "command/context.h"

#include "rendering/simulationimage.h"
#include "model/error.h"
#include "simulation/experiment.h"
#include "model/floor.h"
#include "planning/planner.h"
#include "simulation/simulate.h"
#include "simulation/strategy.h"
#include "planning/planningcontext.h"

#include <QJsonArray>

#include <cmath>

namespace musb::command {

namespace {

const char *actionName(SimAction::Kind kind)
{
    switch (kind) {
    case SimAction::Kind::Rest:
        return "rest";
    case SimAction::Kind::Search:
        return "search";
    case SimAction::Kind::Drive:
        return "drive";
    case SimAction::Kind::Interact:
        return "interact";
    }
    return "";
}

void declareOptions(Context &ctx)
{
    ctx.addHomeOptions();
    ctx.addQueryOptions();
    ctx.addWorldOptions();
    ctx.addValueOption(QStringLiteral("strategy"), QStringLiteral("NAME"),
                       QStringLiteral("one of %1").arg(qs(planners::describe())), qs(planners::defaultPlanner().name));
    ctx.addValueOption(QStringLiteral("seed"), QStringLiteral("S"), QStringLiteral("the run's seed: the same seed, the same run"), QStringLiteral("1"));
    ctx.addValueOption(QStringLiteral("draw"), QStringLiteral("N"),
                       QStringLiteral("instead of --find: the N residents that musb experiment's run with this --seed (its CSV's "
                                      "seed) looks for, in its order; with its --at, --from and deadline, the same run"));
    ctx.addValueOption(QStringLiteral("trace-step"), QStringLiteral("SECONDS"),
                       QStringLiteral("seconds between the trace's frames; 0: no trace"), QStringLiteral("10"));
    ctx.addValueOption(QStringLiteral("png"), QStringLiteral("FILE"), QStringLiteral("draw the floor with the robot's path"));
    ctx.addDateOption();
    ctx.addJsonOption();
}

QJsonObject point(const Point &p, const Floor &floor, RegionIndex region)
{
    QJsonObject o{{QStringLiteral("x"), p.x()}, {QStringLiteral("y"), p.y()},
                  {QStringLiteral("region"), region >= 0 ? qs(floor.regionId(region)) : QJsonValue(QJsonValue::Null)}};
    if (floor.isMultiLevel() && region >= 0) // a building: the frame x and y are in (SPEC §14)
        o.insert(QStringLiteral("level"), qs(floor.levelId(floor.level(region))));
    return o;
}

QJsonArray actionsJson(const SimulationResult &r, const Floor &floor)
{
    QJsonArray actions;
    for (const SimAction &a : r.actions) {
        QJsonObject o{{QStringLiteral("start"), timeString(a.start)},
                      {QStringLiteral("end"), timeString(a.end)},
                      {QStringLiteral("action"), QString::fromLatin1(actionName(a.kind))},
                      {QStringLiteral("region"), qs(floor.regionId(a.region))},
                      {QStringLiteral("completed"), a.completed}};
        if (a.kind == SimAction::Kind::Drive)
            o.insert(QStringLiteral("to"), qs(floor.regionId(a.to)));
        actions.append(o);
    }
    return actions;
}

QJsonArray traceJson(const SimulationResult &r, const Home &home, const Floor &floor)
{
    QJsonArray trace;
    for (const TraceFrame &f : r.trace) {
        QJsonArray residents;
        for (size_t i = 0; i < f.residents.size(); ++i) {
            if (f.residentRegions[i] < 0)
                continue; // absent that day
            QJsonObject o = point(f.residents[i], floor, f.residentRegions[i]);
            o.insert(QStringLiteral("id"), qs(home.residents[i].id));
            residents.append(o);
        }
        trace.append(QJsonObject{{QStringLiteral("time"), timeString(f.time)},
                                 {QStringLiteral("robot"), point(f.robot, floor, f.robotRegion)},
                                 {QStringLiteral("residents"), residents}});
    }
    return trace;
}

QJsonObject toJson(const SimulationResult &r, const Query &query, const std::string &strategy, std::uint64_t seed,
                   const Home &home, const Floor &floor)
{
    QJsonArray find, found, detections, visits;
    for (const std::string &id : query.find)
        find.append(qs(id));
    for (const SimFound &f : r.found)
        found.append(QJsonObject{{QStringLiteral("resident"), qs(home.residents[size_t(f.resident)].id)},
                                 {QStringLiteral("region"), qs(floor.regionId(f.region))},
                                 {QStringLiteral("time"), timeString(f.time)},
                                 {QStringLiteral("search_time_min"), (f.time - query.start) / 60}});
    for (const SimDetection &d : r.detections)
        detections.append(QJsonObject{{QStringLiteral("resident"), qs(home.residents[size_t(d.resident)].id)},
                                      {QStringLiteral("region"), qs(floor.regionId(d.region))},
                                      {QStringLiteral("time"), timeString(d.first)},
                                      {QStringLiteral("last"), timeString(d.last)},
                                      {QStringLiteral("available"), d.available},
                                      {QStringLiteral("queried"), d.queried}});
    for (const SimVisit &v : r.visits)
        visits.append(QJsonObject{{QStringLiteral("region"), qs(floor.regionId(v.region))},
                                  {QStringLiteral("time"), timeString(v.time)}});
    const double mean = r.meanSearchTimeMinutes();
    return {{QStringLiteral("query"), QJsonObject{{QStringLiteral("find"), find},
                                                  {QStringLiteral("at"), timeString(query.start)},
                                                  {QStringLiteral("deadline"), timeString(query.deadline)},
                                                  {QStringLiteral("from"), qs(query.from)},
                                                  {QStringLiteral("date"), qs(query.date.toString())}}},
            {QStringLiteral("strategy"), qs(strategy)},
            {QStringLiteral("seed"), seedJson(seed)},
            {QStringLiteral("end"), timeString(r.end)},
            {QStringLiteral("found"), found},
            {QStringLiteral("success_rate"), r.successRate()},
            {QStringLiteral("mean_search_time_min"), jsonNumber(mean)},
            {QStringLiteral("visited_regions"), r.visitedRegions()},
            {QStringLiteral("plans"), r.plans},
            {QStringLiteral("plan_ms"), r.planMs},
            {QStringLiteral("actions"), actionsJson(r, floor)},
            {QStringLiteral("visits"), visits},
            {QStringLiteral("detections"), detections},
            {QStringLiteral("trace"), traceJson(r, home, floor)}};
}

void printRun(QTextStream &out, const SimulationResult &r, const Query &query, const std::string &strategy,
              const Home &home, const Floor &floor)
{
    out << "Simulation (" << qs(strategy) << "): find " << qs(query.find.empty() ? std::string() : query.find.front());
    for (size_t i = 1; i < query.find.size(); ++i)
        out << ", " << qs(query.find[i]);
    out << " from " << timeString(query.start) << " to " << timeString(query.deadline) << ", starting in "
        << qs(query.from) << "\n\nActions:\n";
    for (const SimAction &a : r.actions) {
        out << "  " << timeString(a.start) << "–" << timeString(a.end) << "  "
            << QString::fromLatin1(actionName(a.kind)).leftJustified(9) << qs(floor.regionId(a.region));
        if (a.kind == SimAction::Kind::Drive)
            out << " → " << qs(floor.regionId(a.to));
        out << (a.completed ? "" : "  (cut short)") << '\n';
    }
    out << "\nFound " << r.found.size() << " of " << query.find.size() << ":\n";
    for (const SimFound &f : r.found)
        out << "  " << qs(home.residents[size_t(f.resident)].id) << " in " << qs(floor.regionId(f.region)) << " at "
            << timeString(f.time) << " (" << QString::number((f.time - query.start) / 60, 'f', 1) << " min)\n";
    const double mean = r.meanSearchTimeMinutes();
    out << "\nSuccess rate " << QString::number(r.successRate(), 'f', 2) << ", mean search time "
        << (std::isfinite(mean) ? QString::number(mean, 'f', 1) + QStringLiteral(" min") : QStringLiteral("–"))
        << ", " << r.visitedRegions() << " regions entered, " << r.detections.size() << " detections";
    if (r.plans > 0)
        out << ", " << r.plans << " plans (" << QString::number(r.planMs, 'f', 1) << " ms)";
    out << '\n';
}

} // namespace

int simulateCommand(Context &ctx)
{
    declareOptions(ctx);
    ctx.parse();
    const Date date = ctx.date();
    const bool draw = ctx.isSet(QStringLiteral("draw"));
    if (draw && ctx.isSet(QStringLiteral("find")))
        throw CommandExit::usage(QStringLiteral("--draw and --find: give one of them"));
    ctx.checkQueryUsage(!draw);
    const int drawn = draw ? ctx.integer(QStringLiteral("draw"), 1, 1) : 0;
    const std::string strategy = ctx.value(QStringLiteral("strategy")).toStdString();
    if (!planners::find(strategy))
        throw CommandExit::usage(QStringLiteral("--strategy: unknown strategy '%1' (known: %2)")
                                     .arg(qs(strategy), qs(planners::namesText())));
    const std::uint64_t seed = ctx.seed(QStringLiteral("seed"), 1);
    const double traceStep = ctx.number(QStringLiteral("trace-step"), 10);
    if (traceStep < 0)
        throw CommandExit::usage(QStringLiteral("--trace-step must not be negative"));
    ctx.checkOutputs({"png"});
    const LoadedHome loaded = ctx.loadHome(date);
    const Home &home = loaded.home();
    Query query = ctx.query(loaded, date, !draw);

    PlanningContext planning(home, loaded.learned);
    const Precomputation &pre = *planning.precomputation(date);
    const Floor &floor = pre.floor();
    SimulationOptions options = SimulationOptions::forHome(home);
    options.traceInterval = traceStep;
    options.recordPath = ctx.isSet(QStringLiteral("png"));
    ctx.applyWorld(options.residents);
    SimulationResult result;
    try {
        if (draw)
            for (int r : drawResidents(pre, drawn, seed, query.start, query.deadline))
                query.find.push_back(home.residents[static_cast<size_t>(r)].id);
        result = simulate(pre, query, strategy, seed, options);
    } catch (const InputError &error) {
        QStringList lines;
        for (const Issue &issue : error.issues())
            lines << issueText(issue);
        throw CommandExit::input(lines);
    }
    const SimQuery &q = result.query;

    if (ctx.isSet(QStringLiteral("png"))) {
        doc::SimulationImage image(home, floor, result);
        image.setTitle(QStringLiteral("%1: found %2 of %3 between %4 and %5 (seed %6)")
                           .arg(qs(strategy))
                           .arg(result.found.size())
                           .arg(q.residents.size())
                           .arg(timeString(q.start).left(5), timeString(q.deadline).left(5))
                           .arg(static_cast<qulonglong>(seed)));
        QString error;
        if (!image.writePng(ctx.value(QStringLiteral("png")), &error))
            throw CommandExit::input(ctx.value(QStringLiteral("png")) + QStringLiteral(": ") + error);
    }
    if (ctx.json())
        ctx.writeJson(toJson(result, query, strategy, seed, home, floor));
    else
        printRun(ctx.out(), result, query, strategy, home, floor);
    return ExitOk;
}

} // namespace musb::command
