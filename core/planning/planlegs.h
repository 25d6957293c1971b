#pragma once
// A building's plan in legs (SPEC §14 "The robot across levels"): the part on one level, up to
// the lift ride that ends it. Between legs the app, not the robot's navigation, rides the lift.

#include "planner.h"

#include <vector>

namespace musb {

class Floor;

/// One leg: consecutive actions on one level, and the ride that ends it, if any.
struct PlanLeg final
{
    int level = 0;         ///< index into Home::levels
    int firstStep = 0;     ///< its first action
    int endStep = 0;       ///< one past its last action: the ride's first step, or plan.steps
    int connector = -1;    ///< the lift ride that ends it (index into Home::connectors), or −1
    int rideEnd = 0;       ///< one past the ride's last action
    RegionIndex rideFrom = -1;
    RegionIndex rideTo = -1;
    int toLevel = -1;

    bool endsInRide() const { return connector >= 0; }
};

/// The plan's legs in order; a plan without rides is one leg.
std::vector<PlanLeg> planLegs(const Plan &plan, const Floor &floor);

/// What goes to the robot of a plan whose first leg ends in a ride: the plan cut after that
/// ride's actions (kept, so that the robot knows which lift to wait at), its waypoints and track
/// ending at the lift's door on the leg's level, the visits of the leg. A plan that stays on one
/// level is returned whole.
Plan firstLeg(const Plan &plan, const Floor &floor);

} // namespace musb
