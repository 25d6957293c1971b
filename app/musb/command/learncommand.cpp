// `musb learn --db DB --home NAME --date D` (SPEC §10): the day's detections update L_l (Eq. 5–6).

#include "command/context.h"
#include "command/storeaccess.h"

#include "store/store.h"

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
    if (ctx.json()) {
        ctx.writeJson({{QStringLiteral("home"), name}, {QStringLiteral("date"), day},
                       {QStringLiteral("learned"), outcome.learned}, {QStringLiteral("detections"), outcome.detections},
                       {QStringLiteral("residents"), outcome.residents},
                       {QStringLiteral("learned_at"), outcome.learnedAt.toString(Qt::ISODate)}});
        return ExitOk;
    }
    if (outcome.learned)
        ctx.out() << "learned " << day << " in \"" << name << "\": " << outcome.detections << " detections updated the "
                  << "learned behaviour of " << outcome.residents << (outcome.residents == 1 ? " resident\n" : " residents\n");
    else
        ctx.out() << day << " was learned already at " << outcome.learnedAt.toString(QStringLiteral("yyyy-MM-dd HH:mm:ss"))
                  << ": nothing changed\n";
    return ExitOk;
}

} // namespace musb::command
