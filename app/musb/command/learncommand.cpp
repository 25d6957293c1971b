// `musb learn --db DB --home NAME --date D` (SPEC §10, §15): the day's detections update L_l (Eq. 5–6),
// the all-days tables and the day's weekday's.

#include "command/context.h"
#include "command/storeaccess.h"

#include "planning/learnedbehaviour.h"
#include "store/store.h"

#include <QJsonObject>
#include <QStringList>

namespace musb::command {

int learnCommand(Context &ctx)
{
    addDatabaseOptions(ctx, true);
    ctx.addDateOption();
    ctx.addJsonOption();
    ctx.parse();
    const QString name = requireHome(ctx);
    ctx.required(QStringLiteral("date"));
    const Date date = ctx.date();
    const std::unique_ptr<store::Store> db = openStore(ctx, Access::Write);
    const store::LearnOutcome outcome = storeCall([&] { return db->learn(name, date); });
    const QString day = qs(date.toString());
    const QString weekday = qs(weekdayName(date.weekday()));
    if (ctx.json()) {
        QJsonObject seen;
        for (int w = 0; w < 7; ++w)
            seen.insert(qs(weekdayName(Weekday(w))), outcome.daysSeen[size_t(w)]);
        ctx.writeJson({{QStringLiteral("home"), name}, {QStringLiteral("date"), day}, {QStringLiteral("weekday"), weekday},
                       {QStringLiteral("learned"), outcome.learned}, {QStringLiteral("detections"), outcome.detections},
                       {QStringLiteral("residents"), outcome.residents}, {QStringLiteral("days_seen"), seen},
                       {QStringLiteral("searches"), outcome.searches}, {QStringLiteral("missed_looks"), outcome.missedLooks},
                       {QStringLiteral("min_days"), outcome.minDays},
                       {QStringLiteral("learned_at"), outcome.learnedAt.toString(Qt::ISODate)}});
        return ExitOk;
    }
    if (outcome.learned)
        ctx.out() << "learned " << day << " (" << weekday << ") in \"" << name << "\": " << outcome.detections
                  << (outcome.detections == 1 ? " detection and " : " detections and ") << outcome.searches << (outcome.searches == 1 ? " search" : " searches")
                  << " by the robot (" << outcome.missedLooks << " that did not see a resident)"
                  << " updated the learned behaviour of " << outcome.residents
                  << (outcome.residents == 1 ? " resident" : " residents") << " (all days and " << weekday << ")\n";
    else
        ctx.out() << day << " was learned already at " << outcome.learnedAt.toString(QStringLiteral("yyyy-MM-dd HH:mm:ss"))
                  << ": nothing changed\n";
    // What a plan on each weekday uses: that weekday's tables once it was learned often enough.
    QStringList seen;
    for (int w = 0; w < 7; ++w)
        seen << QStringLiteral("%1 %2").arg(qs(weekdayName(Weekday(w)))).arg(outcome.daysSeen[size_t(w)]);
    ctx.out() << "days learned per weekday: " << seen.join(QStringLiteral(", ")) << "; a weekday's own tables are used from "
              << outcome.minDays << " days (the home's learned_min_days), before that the all-days tables\n";
    return ExitOk;
}

} // namespace musb::command
