#pragma once
// `musb experiment … --days D` (SPEC §15): the grid on D days in a home that learns.

#include "command/context.h"

#include "simulation/experiment.h"

namespace musb::command {

/// Runs the days from `date` with grid's options and prints them (text or JSON); the exit code.
int experimentDays(Context &ctx, const Home &home, const Date &date, ExperimentOptions grid);

} // namespace musb::command
