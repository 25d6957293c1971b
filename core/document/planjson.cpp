#include "planjson.h"

#include "plansequence.h"
#include "qtstring.h"

#include <QJsonArray>

#include <algorithm>

namespace musb::doc {

namespace {

QString timeText(Seconds t) { return qs(formatTimeOfDay(t)); }

QJsonObject queryJson(const Plan &plan, const Floor &floor)
{
    QJsonArray find;
    for (const std::string &id : plan.query.find)
        find.append(qs(id));
    return {{QStringLiteral("find"), find},
            {QStringLiteral("at"), timeText(plan.query.start)},
            {QStringLiteral("deadline"), timeText(plan.query.deadline)},
            {QStringLiteral("from"), plan.from >= 0 ? qs(floor.regionId(plan.from)) : qs(plan.query.from)},
            {QStringLiteral("date"), qs(plan.query.date.toString())}};
}

QJsonArray actionsJson(const Plan &plan, const Floor &floor)
{
    QJsonArray actions;
    const bool levels = floor.isMultiLevel(); // one-level plans stay as they were
    RegionIndex from = plan.from; // where the drive under way began
    RegionIndex at = plan.from;
    for (const PlannedAction &a : plan.actions) {
        if (a.kind == ActionKind::Drive && a.phase == 0)
            from = at;
        QJsonObject o{{QStringLiteral("step"), a.step},
                      {QStringLiteral("time"), timeText(a.time)},
                      {QStringLiteral("action"), QString::fromLatin1(actionName(a.kind, a.connector))},
                      {QStringLiteral("region"), qs(floor.regionId(a.region))},
                      {QStringLiteral("phase"), a.phase},
                      {QStringLiteral("length"), a.length},
                      {QStringLiteral("reward"), a.reward}};
        if (a.kind == ActionKind::Drive)
            o.insert(QStringLiteral("to"), qs(floor.regionId(a.to)));
        if (levels)
            o.insert(QStringLiteral("level"), qs(floor.levelId(floor.level(a.region))));
        if (a.kind == ActionKind::Drive && a.connector >= 0) {
            o.insert(QStringLiteral("connector"), qs(floor.connectorId(a.connector)));
            o.insert(QStringLiteral("from_level"), qs(floor.levelId(floor.level(from))));
            o.insert(QStringLiteral("to_level"), qs(floor.levelId(floor.level(a.to))));
        }
        at = a.kind == ActionKind::Drive ? (a.phase + 1 == a.length ? a.to : at) : a.region;
        actions.append(o);
    }
    return actions;
}

QJsonArray visitsJson(const Plan &plan, const Floor &floor)
{
    QJsonArray visits;
    for (const Visit &v : plan.visits) {
        QJsonObject o{{QStringLiteral("region"), qs(floor.regionId(v.region))},
                      {QStringLiteral("arrive"), timeText(v.arrive)}};
        if (floor.isMultiLevel())
            o.insert(QStringLiteral("level"), qs(floor.levelId(floor.level(v.region))));
        if (v.searchStart)
            o.insert(QStringLiteral("search_start"), timeText(*v.searchStart));
        if (v.searchEnd)
            o.insert(QStringLiteral("search_end"), timeText(*v.searchEnd));
        visits.append(o);
    }
    return visits;
}

QJsonArray waypointsJson(const Plan &plan, const Floor &floor)
{
    QJsonArray waypoints;
    for (const Waypoint &w : plan.waypoints) {
        QJsonObject o{{QStringLiteral("time"), timeText(w.time)},
                      {QStringLiteral("x"), w.position.x()},
                      {QStringLiteral("y"), w.position.y()}};
        if (floor.isMultiLevel())
            o.insert(QStringLiteral("level"), qs(floor.levelId(w.level)));
        waypoints.append(o);
    }
    return waypoints;
}

QJsonArray warningsJson(const Plan &plan, const Issues &extra)
{
    Issues all = plan.warnings;
    for (const Issue &issue : extra)
        if (std::none_of(all.begin(), all.end(), [&](const Issue &i) {
                return i.feature == issue.feature && i.message == issue.message;
            }))
            all.push_back(issue);
    QJsonArray warnings;
    for (const Issue &issue : all)
        warnings.append(QJsonObject{{QStringLiteral("feature"), qs(issue.feature)},
                                    {QStringLiteral("message"), qs(issue.message)}});
    return warnings;
}

} // namespace

QJsonObject planToJson(const Plan &plan, const Floor &floor, double precomputeMs, const Issues &extraWarnings)
{
    return {{QStringLiteral("query"), queryJson(plan, floor)},
            {QStringLiteral("dt"), plan.dt},
            {QStringLiteral("steps"), plan.steps},
            {QStringLiteral("value"), plan.value},
            {QStringLiteral("actions"), actionsJson(plan, floor)},
            {QStringLiteral("visits"), visitsJson(plan, floor)},
            {QStringLiteral("waypoints"), waypointsJson(plan, floor)},
            {QStringLiteral("warnings"), warningsJson(plan, extraWarnings)},
            {QStringLiteral("timing_ms"), QJsonObject{{QStringLiteral("precompute"), precomputeMs},
                                                      {QStringLiteral("plan"), plan.planMs}}}};
}

} // namespace musb::doc
