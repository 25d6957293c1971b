// `musb detect --db DB --home NAME RESIDENT@REGION@TIME… [--source robot|staff] [--date D] [--list]`
// (SPEC §10, §15): appends detections, the robot's or a sighting by staff, and lists the day's.

#include "command/context.h"
#include "command/storeaccess.h"

#include "store/store.h"

#include <QJsonArray>

namespace musb::command {

namespace {

/// RESIDENT@REGION@TIME arguments: bad syntax is a usage error, unknown ids an input fault each.
std::vector<Detection> detectionArguments(const QStringList &arguments, const Home &home, DetectionSource source)
{
    std::vector<Detection> detections;
    QStringList faults;
    for (const QString &text : arguments) {
        const QStringList parts = text.split(u'@');
        const auto t = parts.size() == 3 ? parseTimeOfDay(parts[2].toStdString()) : std::nullopt;
        if (!t)
            throw CommandExit::usage(u'\'' + text + QStringLiteral("' is not RESIDENT@REGION@HH:MM[:SS]"));
        if (!home.findResident(parts[0].toStdString()))
            faults << QStringLiteral("unknown resident '%1'").arg(parts[0]);
        if (!home.findRegion(parts[1].toStdString()))
            faults << QStringLiteral("unknown region '%1'").arg(parts[1]);
        detections.push_back({parts[0].toStdString(), parts[1].toStdString(), *t, source});
    }
    if (!faults.isEmpty())
        throw CommandExit::input(faults);
    return detections;
}

/// --source: who saw them, the robot unless staff say so.
DetectionSource sourceOption(const Context &ctx)
{
    const QString text = ctx.value(QStringLiteral("source"));
    const std::optional<DetectionSource> source = parseDetectionSource(text.toStdString());
    if (!source)
        throw CommandExit::usage(QStringLiteral("--source '%1' is neither 'robot' nor 'staff'").arg(text));
    return *source;
}

QJsonObject detectionJson(const Detection &d)
{
    return {{QStringLiteral("resident"), qs(d.resident)}, {QStringLiteral("region"), qs(d.region)},
            {QStringLiteral("time"), timeString(d.time)}, {QStringLiteral("source"), QLatin1String(detectionSourceName(d.source))}};
}

} // namespace

int detectCommand(Context &ctx)
{
    addDatabaseOptions(ctx, true);
    ctx.addPositional(QStringLiteral("RESIDENT@REGION@TIME…"), QStringLiteral("who was seen where, when (HH:MM[:SS])"), true);
    ctx.addValueOption(QStringLiteral("source"), QStringLiteral("robot|staff"),
                       QStringLiteral("who saw them: the robot (default) or staff in passing; both count alike"),
                       QStringLiteral("robot"));
    ctx.addFlag(QStringLiteral("list"), QStringLiteral("list the day's detections with who saw them (no argument needed)"));
    ctx.addDateOption();
    ctx.addJsonOption();
    ctx.parse();
    const QString name = requireHome(ctx);
    const QStringList arguments = ctx.positional();
    const bool list = ctx.isSet(QStringLiteral("list"));
    if (arguments.isEmpty() && !list)
        throw CommandExit::usage(QStringLiteral("missing argument RESIDENT@REGION@TIME"));
    const DetectionSource source = sourceOption(ctx);
    const Date date = ctx.date();
    const std::unique_ptr<store::Store> db = openStore(ctx, arguments.isEmpty() ? Access::Read : Access::Write);
    const Home home = storeCall([&] { return db->loadHome(name); }).document.home;
    const std::vector<Detection> detections = detectionArguments(arguments, home, source);
    if (!detections.empty())
        storeCall([&] { db->addDetections(name, date, detections); });
    const std::vector<Detection> day = storeCall([&] { return db->detections(name, date); });
    if (ctx.json()) {
        QJsonObject json{{QStringLiteral("home"), name}, {QStringLiteral("date"), qs(date.toString())},
                         {QStringLiteral("recorded"), int(detections.size())}, {QStringLiteral("day_total"), int(day.size())},
                         {QStringLiteral("source"), QLatin1String(detectionSourceName(source))}};
        if (list) {
            QJsonArray all;
            for (const Detection &d : day)
                all.append(detectionJson(d));
            json.insert(QStringLiteral("detections"), all);
        }
        ctx.writeJson(json);
        return ExitOk;
    }
    if (!detections.empty())
        ctx.out() << "recorded " << detections.size() << (source == DetectionSource::Staff ? " staff" : "")
                  << (detections.size() == 1 ? " detection" : " detections") << " of " << qs(date.toString()) << " in \""
                  << name << "\" (" << day.size() << " that day)\n";
    if (list)
        for (const Detection &d : day)
            ctx.out() << timeString(d.time) << "  " << qs(d.resident) << " in " << qs(d.region) << "  ("
                      << detectionSourceName(d.source) << ")\n";
    return ExitOk;
}

} // namespace musb::command
