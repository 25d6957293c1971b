// `musb detect --db DB --home NAME RESIDENT@REGION@TIME… [--date D]` (SPEC §10): appends detections.

#include "command/context.h"
#include "command/storeaccess.h"

#include "store/store.h"

namespace musb::command {

namespace {

/// RESIDENT@REGION@TIME arguments: bad syntax is a usage error, unknown ids an input fault each.
std::vector<Detection> detectionArguments(const QStringList &arguments, const Home &home)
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
        detections.push_back({parts[0].toStdString(), parts[1].toStdString(), *t});
    }
    if (!faults.isEmpty())
        throw CommandExit::input(faults);
    return detections;
}

} // namespace

int detectCommand(Context &ctx)
{
    addDatabaseOptions(ctx, true);
    ctx.addPositional(QStringLiteral("RESIDENT@REGION@TIME…"), QStringLiteral("who was seen where, when (HH:MM[:SS])"), true);
    ctx.addDateOption();
    ctx.addJsonOption();
    ctx.parse();
    const QString name = requireHome(ctx);
    const QStringList arguments = ctx.positional();
    if (arguments.isEmpty())
        throw CommandExit::usage(QStringLiteral("missing argument RESIDENT@REGION@TIME"));
    const Date date = ctx.date();
    const std::unique_ptr<store::Store> db = openStore(ctx, Access::Write);
    const Home home = storeCall([&] { return db->loadHome(name); }).document.home;
    const std::vector<Detection> detections = detectionArguments(arguments, home);
    storeCall([&] { db->addDetections(name, date, detections); });
    const size_t total = storeCall([&] { return db->detections(name, date); }).size();
    if (ctx.json()) {
        ctx.writeJson({{QStringLiteral("home"), name}, {QStringLiteral("date"), qs(date.toString())},
                       {QStringLiteral("recorded"), int(detections.size())}, {QStringLiteral("day_total"), int(total)}});
        return ExitOk;
    }
    ctx.out() << "recorded " << detections.size() << (detections.size() == 1 ? " detection" : " detections") << " of "
              << qs(date.toString()) << " in \"" << name << "\" (" << total << " that day)\n";
    return ExitOk;
}

} // namespace musb::command
