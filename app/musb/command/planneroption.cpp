#include "command/planneroption.h"

#include "command/context.h"

namespace musb::command {

void addPlannerOption(Context &ctx)
{
    ctx.addValueOption(QStringLiteral("strategy"), QStringLiteral("NAME"),
                       QStringLiteral("the planner: musb-belief (this project's) or musb (the paper, literal)"),
                       QStringLiteral("musb-belief"));
}

PlannerKind plannerOption(const Context &ctx)
{
    const QString name = ctx.isSet(QStringLiteral("strategy")) ? ctx.value(QStringLiteral("strategy"))
                                                               : QStringLiteral("musb-belief");
    if (const std::optional<PlannerKind> kind = plannerKind(name.toStdString()))
        return *kind;
    if (name == u"oracle")
        throw CommandExit::usage(QStringLiteral("--strategy oracle: the oracle sees where residents truly are and "
                                                "exists only in simulation; plan with musb-belief or musb"));
    throw CommandExit::usage(
        QStringLiteral("--strategy '%1': not a planner (known: musb-belief, musb)").arg(name));
}

} // namespace musb::command
