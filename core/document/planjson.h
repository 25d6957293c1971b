#pragma once
// The plan as JSON (SPEC §10 `plan`): what `musb plan --json` prints and the robot link sends.

#include "planning/planner.h"

#include <QJsonObject>

namespace musb::doc {

/// {"query", "dt", "steps", "value", "actions", "visits", "waypoints", "warnings", "timing_ms"}:
/// times "HH:MM:SS", ids strings; warnings are the plan's, then extraWarnings not among them.
QJsonObject planToJson(const Plan &plan, const Floor &floor, double precomputeMs,
                       const Issues &extraWarnings = {});

} // namespace musb::doc
