// `musb inspect` (SPEC §10): one resident's likelihoods at one time (Eq. 3–12), or the
// priorities π_p(T) of a query (Eq. 15–16).

#include "command/context.h"

#include "planning/planner.h"
#include "planning/planstep.h"
#include "planning/planningcontext.h"

#include <QJsonObject>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace musb::command {

namespace {

const QStringList kComponents{QStringLiteral("schedule"), QStringLiteral("last-known"),
                              QStringLiteral("learned"),  QStringLiteral("environment"),
                              QStringLiteral("combined"), QStringLiteral("weights"),
                              QStringLiteral("priority")};
constexpr int kTopRegions = 15;

void declareOptions(Context &ctx)
{
    ctx.addHomeOptions();
    ctx.addValueOption(QStringLiteral("component"), QStringLiteral("NAME"), kComponents.join(u'|'));
    ctx.addValueOption(QStringLiteral("resident"), QStringLiteral("ID"), QStringLiteral("the resident (likelihoods, weights)"));
    ctx.addValueOption(QStringLiteral("at"), QStringLiteral("TIME"), QStringLiteral("the time (likelihoods), or the query's start (priority)"));
    ctx.addValueOption(QStringLiteral("find"), QStringLiteral("IDS"), QStringLiteral("priority: the query's residents, in order"));
    ctx.addValueOption(QStringLiteral("deadline"), QStringLiteral("TIME"), QStringLiteral("priority: the query's deadline, or +MINUTES"));
    ctx.addValueOption(QStringLiteral("time"), QStringLiteral("TIME"), QStringLiteral("priority: the time T of π_p(T)"));
    ctx.addValueOption(QStringLiteral("from"), QStringLiteral("REGION"), QStringLiteral("priority: the robot's region (default robot.start_region)"));
    ctx.addSeenOption();
    ctx.addDateOption();
    ctx.addJsonOption();
}

/// --component's likelihood by its name ("combined" for any other).
LikelihoodComponent componentNamed(const QString &component)
{
    if (component == u"schedule")
        return LikelihoodComponent::Schedule;
    if (component == u"last-known")
        return LikelihoodComponent::LastKnown;
    if (component == u"learned")
        return LikelihoodComponent::Learned;
    if (component == u"environment")
        return LikelihoodComponent::Environment;
    return LikelihoodComponent::Combined;
}

void printRegionTable(QTextStream &out, const Floor &floor, const Vector &values)
{
    std::vector<int> order(static_cast<size_t>(values.size()));
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return values(a) > values(b); });
    const int shown = std::min<int>(kTopRegions, int(order.size()));
    for (int i = 0; i < shown; ++i)
        out << "  " << qs(floor.regionId(order[size_t(i)])).leftJustified(24)
            << QString::number(values(order[size_t(i)]), 'f', 6).rightJustified(10) << '\n';
    if (shown < int(order.size())) {
        Real rest = 0;
        for (size_t i = size_t(shown); i < order.size(); ++i)
            rest += values(order[i]);
        out << "  " << QStringLiteral("(%1 others)").arg(order.size() - size_t(shown)).leftJustified(24)
            << QString::number(rest, 'f', 6).rightJustified(10) << '\n';
    }
    out << "  " << QStringLiteral("sum").leftJustified(24) << QString::number(values.sum(), 'f', 6).rightJustified(10) << '\n';
}

int likelihoodCommand(Context &ctx, const QString &component)
{
    const Date date = ctx.date();
    const Seconds at = ctx.time(QStringLiteral("at"));
    const QString residentId = ctx.required(QStringLiteral("resident"));
    const LoadedHome loaded = ctx.loadHome(date);
    const Home &home = loaded.home();
    const int resident = home.residentIndex(residentId.toStdString());
    if (resident < 0)
        throw CommandExit::input(QStringLiteral("--resident: unknown resident '") + residentId + u'\'');
    std::vector<Detection> seen = loaded.detections;
    for (Detection &d : ctx.seen(home))
        seen.push_back(std::move(d));

    PlanningContext planning(home, loaded.learned);
    const Precomputation &pre = *planning.precomputation(date);
    if (pre.isAbsent(resident))
        ctx.printWarning({}, Issue::warning(residentId.toStdString(), "absent on " + date.toString()));
    const ResidentLikelihood l = pre.likelihood(resident, at, seen);
    const Floor &floor = pre.floor();

    QJsonObject values;
    if (component == u"weights") {
        const char *names[] = {"s", "lkr", "l", "env"};
        for (int k = 0; k < 4; ++k)
            values.insert(QString::fromLatin1(names[k]), l.weights[k]);
    } else {
        const Vector &v = l.component(componentNamed(component));
        for (int r = 0; r < floor.regionCount(); ++r)
            values.insert(qs(floor.regionId(r)), v(r));
    }
    if (ctx.json()) {
        ctx.writeJson({{QStringLiteral("resident"), residentId},
                       {QStringLiteral("time"), timeString(at)},
                       {QStringLiteral("date"), qs(date.toString())},
                       {QStringLiteral("component"), component},
                       {QStringLiteral("values"), values}});
        return ExitOk;
    }
    ctx.out() << component << " of " << residentId << " at " << timeString(at) << " on "
              << qs(date.toString()) << ":\n";
    if (component == u"weights") {
        const char *names[] = {"w_s (schedule)", "w_lkr (last known)", "w_l (learned)", "w_env (environment)"};
        for (int k = 0; k < 4; ++k)
            ctx.out() << "  " << QString::fromLatin1(names[k]).leftJustified(24)
                      << QString::number(l.weights[k], 'f', 6).rightJustified(10) << '\n';
    } else {
        printRegionTable(ctx.out(), floor, l.component(componentNamed(component)));
    }
    return ExitOk;
}

int priorityCommand(Context &ctx)
{
    const Date date = ctx.date();
    ctx.checkQueryUsage();
    const Seconds t = ctx.time(QStringLiteral("time"));
    const LoadedHome loaded = ctx.loadHome(date);
    const Home &home = loaded.home();
    const Query query = ctx.query(loaded, date);
    const Seconds at = query.start;
    const Seconds deadline = query.deadline;
    PlanningContext planning(home, loaded.learned);
    const Precomputation &pre = *planning.precomputation(date);
    Planner planner(pre);
    const Plan plan = planner.plan(query);

    // π_p(T) is the value of the step containing T, 0 outside the window (SPEC §6).
    const long step = t < at ? -1 : planStepIndex(t, at, plan.dt);
    const bool inside = step >= 0 && step < plan.steps;
    QJsonObject values;
    for (size_t i = 0; i < query.find.size(); ++i)
        values.insert(qs(query.find[i]), plan.priorityAt(int(i), t));
    if (ctx.json()) {
        ctx.writeJson({{QStringLiteral("time"), timeString(t)},
                       {QStringLiteral("date"), qs(date.toString())},
                       {QStringLiteral("component"), QStringLiteral("priority")},
                       {QStringLiteral("values"), values}});
        return ExitOk;
    }
    ctx.out() << "priority π_p at " << timeString(t) << " (query " << timeString(at) << "–"
              << timeString(deadline) << (inside ? QStringLiteral(", step %1").arg(step) : QStringLiteral(", outside the window"))
              << "):\n  " << QStringLiteral("resident").leftJustified(12) << QStringLiteral("π").rightJustified(10)
              << QStringLiteral("β").rightJustified(4) << '\n';
    for (size_t i = 0; i < query.find.size(); ++i) {
        const auto row = Eigen::Index(i);
        ctx.out() << "  " << qs(query.find[i]).leftJustified(12)
                  << QString::number(inside ? plan.priority(row, step) : 0.0, 'f', 6).rightJustified(10)
                  << QString::number(inside ? plan.availability(row, step) : 0.0).rightJustified(4) << '\n';
    }
    return ExitOk;
}

} // namespace

int inspectCommand(Context &ctx)
{
    declareOptions(ctx);
    ctx.parse();
    const QString component = ctx.required(QStringLiteral("component"));
    if (!kComponents.contains(component))
        throw CommandExit::usage(QStringLiteral("--component '") + component + QStringLiteral("' is not one of ")
                                 + kComponents.join(u'|'));
    return component == u"priority" ? priorityCommand(ctx) : likelihoodCommand(ctx, component);
}

} // namespace musb::command
