#pragma once
// The paper's Fig. 2 as TimePlots: one resident's weights w_k(t) (Eq. 10–11) and the priorities
// π_p(t) of a plan's residents (Eq. 15–16), over the query's window.

#include "rendering/timeplot.h"
#include "planning/planner.h"

namespace musb::doc {

/// w_s, w_lkr, w_l, w_env of resident (an index into the home's residents) from query.start to
/// query.deadline every sampleStep seconds (and at the deadline), with query.seen as the day's
/// detections (Fig. 2a).
TimePlot weightsPlot(const Precomputation &pre, int resident, const Query &query, Seconds sampleStep = 30);

/// π_p of each of the plan's residents, one series per resident in the query's order, one point
/// per planner step at its start (the value holds for the step), closed at the deadline (Fig. 2b).
TimePlot priorityPlot(const Plan &plan, const Home &home);

} // namespace musb::doc
