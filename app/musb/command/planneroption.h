#pragma once
// `--strategy NAME` of plan, dispatch and bench (SPEC §13): which planner makes the plan.

#include "planning/searchplanner.h"

namespace musb::command {

class Context;

/// Declares --strategy NAME (default musb-belief).
void addPlannerOption(Context &ctx);
/// Its value: musb-belief or musb; the walks and the oracle are no planners (exit 2).
PlannerKind plannerOption(const Context &ctx);

} // namespace musb::command
