#include "receivedplan.h"

#include "jsonfault.h"

#include "model/floor.h"
#include "model/home.h"

#include "planning/planstep.h"

#include <QJsonArray>

#include <algorithm>
#include <cmath>

namespace musb::robot {

namespace {

using detail::JsonFault;
using detail::reject; // inside read() only

Seconds readTime(const QJsonObject &o, const char *key, const QString &path)
{
    const QJsonValue v = o.value(QLatin1String(key));
    const std::optional<double> t = v.isString() ? parseTimeOfDay(v.toString().toStdString()) : std::nullopt;
    if (!t)
        reject(QStringLiteral("%1.%2 must be a time HH:MM[:SS]").arg(path, QLatin1String(key)));
    return *t;
}

RegionIndex readRegion(const QJsonObject &o, const char *key, const Floor &floor, const QString &path)
{
    const QJsonValue v = o.value(QLatin1String(key));
    if (!v.isString())
        reject(QStringLiteral("%1.%2 must be a region id").arg(path, QLatin1String(key)));
    const RegionIndex r = floor.indexOf(v.toString().toStdString());
    if (r < 0)
        reject(QStringLiteral("%1.%2: unknown region %3").arg(path, QLatin1String(key), v.toString()));
    return r;
}

int readInt(const QJsonObject &o, const char *key, const QString &path, int minimum)
{
    const QJsonValue v = o.value(QLatin1String(key));
    const double d = v.toDouble(-1);
    if (!v.isDouble() || std::floor(d) != d || d < minimum || d > 1e7)
        reject(QStringLiteral("%1.%2 must be an integer ≥ %3").arg(path, QLatin1String(key)).arg(minimum));
    return int(d);
}

ActionKind readKind(const QJsonObject &o, const QString &path, bool *ride)
{
    const QString name = o.value(QLatin1String("action")).toString();
    *ride = name == u"ride";
    if (name == u"rest")
        return ActionKind::Rest;
    if (name == u"search")
        return ActionKind::Search;
    if (name == u"drive" || *ride)
        return ActionKind::Drive;
    reject(QStringLiteral("%1.action must be rest, search, drive or ride").arg(path));
}

int readConnector(const QJsonObject &o, const Home &home, const QString &path)
{
    const QJsonValue v = o.value(QLatin1String("connector"));
    const Connector *c = v.isString() ? home.findConnector(v.toString().toStdString()) : nullptr;
    if (!c || !c->isLift())
        reject(QStringLiteral("%1.connector must name a lift of this home").arg(path));
    return static_cast<int>(c - home.connectors.data());
}

void readQuery(const QJsonObject &plan, const Home &home, const Floor &floor, ReceivedPlan &p)
{
    const QJsonValue q = plan.value(QLatin1String("query"));
    if (!q.isObject())
        reject(QStringLiteral("query must be an object"));
    const QJsonObject query = q.toObject();
    const QString path = QStringLiteral("query");
    p.start = readTime(query, "at", path);
    p.deadline = readTime(query, "deadline", path);
    if (p.deadline <= p.start)
        reject(QStringLiteral("query.deadline must be after query.at"));
    p.from = readRegion(query, "from", floor, path);
    const QJsonValue date = query.value(QLatin1String("date"));
    const std::optional<Date> d = date.isString() ? Date::parse(date.toString().toStdString()) : std::nullopt;
    if (!d)
        reject(QStringLiteral("query.date must be YYYY-MM-DD"));
    p.date = *d;
    const QJsonValue find = query.value(QLatin1String("find"));
    if (!find.isArray())
        reject(QStringLiteral("query.find must be an array of resident ids"));
    for (const QJsonValue &id : find.toArray()) {
        const int r = home.residentIndex(id.toString().toStdString());
        if (!id.isString() || r < 0)
            reject(QStringLiteral("query.find: unknown resident %1").arg(id.toString()));
        p.queried.push_back(r);
    }
}

// Consecutive actions of one kind and place form a sequence; phase 0 starts a new search or drive.
// A drive's `region` is region(α): its origin k before the crossing step and l from it on (SPEC
// §10), so the origin is where the robot is, the region the previous sequence ended in.
void addAction(ReceivedPlan &p, ActionKind kind, RegionIndex region, RegionIndex to, int connector, int phase,
               int step, RegionIndex &at)
{
    if (!p.sequences.empty()) {
        ReceivedPlan::Sequence &last = p.sequences.back();
        const bool continues = last.kind == kind && last.to == to && last.connector == connector
                               && (kind == ActionKind::Drive ? phase > 0
                                                             : last.region == region && (kind == ActionKind::Rest || phase > 0));
        if (continues) {
            ++last.steps;
            return;
        }
    }
    p.sequences.push_back({kind, kind == ActionKind::Drive ? at : region, to, connector, step, 1});
    at = kind == ActionKind::Drive ? to : region;
}

void readActions(const QJsonObject &plan, const Home &home, const Floor &floor, ReceivedPlan &p)
{
    const QJsonValue actions = plan.value(QLatin1String("actions"));
    if (!actions.isArray() || actions.toArray().isEmpty())
        reject(QStringLiteral("actions must be a non-empty array"));
    const QJsonArray array = actions.toArray();
    RegionIndex at = p.from;
    for (qsizetype i = 0; i < array.size(); ++i) {
        const QString path = QStringLiteral("actions[%1]").arg(i);
        if (!array.at(i).isObject())
            reject(path + QStringLiteral(" must be an object"));
        const QJsonObject a = array.at(i).toObject();
        if (readInt(a, "step", path, 0) != int(i))
            reject(path + QStringLiteral(".step must be %1").arg(i));
        bool ride = false;
        const ActionKind kind = readKind(a, path, &ride);
        const RegionIndex region = readRegion(a, "region", floor, path);
        const int phase = a.contains(QLatin1String("phase")) ? readInt(a, "phase", path, 0) : 0;
        RegionIndex to = -1;
        const int connector = ride ? readConnector(a, home, path) : -1;
        if (kind == ActionKind::Drive) {
            to = readRegion(a, "to", floor, path);
            if (phase == 0 && !floor.drive(at, to, ride ? connector : -2))
                reject(QStringLiteral("%1: the robot cannot drive from %2 to %3")
                           .arg(path, QString::fromStdString(floor.regionId(at)),
                                QString::fromStdString(floor.regionId(to))));
        } else if (region != at) {
            reject(QStringLiteral("%1: the robot is in %2, not %3").arg(path, QString::fromStdString(floor.regionId(at)),
                                                                   QString::fromStdString(floor.regionId(region))));
        }
        addAction(p, kind, region, to, connector, phase, int(i), at);
    }
    p.steps = int(array.size());
}

} // namespace

std::optional<ReceivedPlan> ReceivedPlan::read(const QString &planId, const QJsonObject &plan,
                                               const Home &home, const Floor &floor, QString *error)
{
    try {
        ReceivedPlan p;
        p.planId = planId;
        readQuery(plan, home, floor, p);
        const double dt = plan.value(QLatin1String("dt")).toDouble(-1);
        if (!(dt > 0 && dt <= 3600))
            reject(QStringLiteral("dt must be a number of seconds > 0"));
        p.dt = dt;
        readActions(plan, home, floor, p);
        return p;
    } catch (const JsonFault &bad) {
        if (error)
            *error = QStringLiteral("plan %1: %2").arg(planId, bad.why);
        return std::nullopt;
    }
}

int ReceivedPlan::stepAt(Seconds t) const
{
    return std::max(0, planStep(t, start, dt, steps));
}

} // namespace musb::robot
