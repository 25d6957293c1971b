#include "command/planneroption.h"

#include "command/context.h"
#include "document/qtstring.h"

namespace musb::command {

void addPlannerOption(Context &ctx)
{
    ctx.addValueOption(QStringLiteral("strategy"), QStringLiteral("NAME"),
                       QStringLiteral("the planner: %1").arg(qs(planners::describe(true))),
                       qs(planners::defaultPlanner().name));
}

PlannerId plannerOption(const Context &ctx)
{
    const QString name = ctx.isSet(QStringLiteral("strategy")) ? ctx.value(QStringLiteral("strategy"))
                                                               : qs(planners::defaultPlanner().name);
    const PlannerInfo *p = planners::find(name.toStdString());
    if (!p)
        throw CommandExit::usage(QStringLiteral("--strategy '%1': not a planner (known: %2)")
                                     .arg(name, qs(planners::namesText(true))));
    if (!p->plansForRobot)
        throw CommandExit::usage(QStringLiteral("--strategy %1: %2; plan with %3")
                                     .arg(name, qs(p->simulationOnly), qs(planners::namesText(true))));
    return p->id;
}

} // namespace musb::command
