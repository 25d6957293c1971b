#pragma once
// Arithmetic on a plan that renderers, widgets and the robot all need, in one place: which step
// time t is, and the reward per m² the heatmap shows.

#include "model/types.h"

#include <vector>

namespace musb {

class Floor;
struct Plan;

/// Which step of a plan (starting at `start`, steps of dt) time t falls in: ⌊(t − start)/Δt⌋, a
/// time a nanosecond short of a step boundary counted on it; not clamped. The one reading of
/// "which step is time t" (Plan::priorityAt, the renderers, the robot's ReceivedPlan::stepAt).
long planStepIndex(Seconds t, Seconds start, Seconds dt);
/// planStepIndex clamped to the plan's steps [0, steps − 1]; −1 for a plan without steps.
int planStep(Seconds t, Seconds start, Seconds dt, int steps);
/// The step of plan under way at t, clamped to its window; −1 for a plan without steps.
int planStep(const Plan &plan, Seconds t);

/// r(R,t)/A(R) at a step of plan for every region: the reward of Eq. 17 before δ, per m² (what
/// the heatmap shows); empty for a step outside the plan.
std::vector<Real> rewardPerSquareMetre(const Plan &plan, int step, const Floor &floor);

} // namespace musb
