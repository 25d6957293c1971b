#pragma once
// `--strategy NAME` of plan, dispatch and bench (SPEC §13): which planner makes the plan, from the
// planner registry (core/planning/plannerregistry.h).

#include "planning/plannerregistry.h"

namespace musb::command {

class Context;

/// Declares --strategy NAME (default: the registry's default planner).
void addPlannerOption(Context &ctx);
/// Its value: a planner that plans for a robot; any other name exits 2 saying why.
PlannerId plannerOption(const Context &ctx);

} // namespace musb::command
