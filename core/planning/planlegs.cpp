#include "planlegs.h"

#include "model/floor.h"

#include <algorithm>

namespace musb {

std::vector<PlanLeg> planLegs(const Plan &plan, const Floor &floor)
{
    std::vector<PlanLeg> legs;
    PlanLeg leg;
    leg.level = plan.from >= 0 ? floor.level(plan.from) : 0;
    const int n = static_cast<int>(plan.actions.size());
    for (int i = 0; i < n;) {
        const PlannedAction &a = plan.actions[static_cast<size_t>(i)];
        if (a.connector < 0) {
            ++i;
            continue;
        }
        // The ride's sequence: its phases from 0 to length − 1.
        int end = i + 1;
        while (end < n && plan.actions[static_cast<size_t>(end)].connector == a.connector
               && plan.actions[static_cast<size_t>(end)].phase > 0)
            ++end;
        leg.endStep = i;
        leg.connector = a.connector;
        leg.rideEnd = end;
        leg.rideFrom = a.region;
        leg.rideTo = a.to;
        leg.toLevel = floor.level(a.to);
        legs.push_back(leg);
        leg = PlanLeg{};
        leg.level = floor.level(a.to);
        leg.firstStep = end;
        i = end;
    }
    leg.endStep = n;
    leg.rideEnd = n;
    legs.push_back(leg);
    return legs;
}

Plan firstLeg(const Plan &plan, const Floor &floor)
{
    const std::vector<PlanLeg> legs = planLegs(plan, floor);
    const PlanLeg &leg = legs.front();
    if (!leg.endsInRide())
        return plan;
    const DrivePath *drive = floor.drive(leg.rideFrom, leg.rideTo, leg.connector);
    Plan cut = plan;
    cut.actions.resize(static_cast<size_t>(leg.rideEnd));
    cut.steps = leg.rideEnd;
    const Seconds rideStart = plan.query.start + leg.endStep * plan.dt;
    const Seconds atDoor = rideStart + (drive ? drive->boardSeconds : 0);
    const auto onLeg = [&](const Waypoint &w) { return w.level == leg.level && w.time <= atDoor; };
    const auto cutPath = [&](std::vector<Waypoint> &points) {
        points.erase(std::remove_if(points.begin(), points.end(), [&](const Waypoint &w) { return !onLeg(w); }),
                     points.end());
        if (drive)
            points.push_back({atDoor, drive->path[drive->rideVertex], leg.level});
    };
    cutPath(cut.waypoints);
    if (!cut.track.empty())
        cutPath(cut.track);
    cut.visits.erase(std::remove_if(cut.visits.begin(), cut.visits.end(),
                                    [&](const Visit &v) { return v.arrive > rideStart || floor.level(v.region) != leg.level; }),
                     cut.visits.end());
    const auto rows = static_cast<Eigen::Index>(cut.steps);
    if (cut.regionLikelihood.rows() > rows)
        cut.regionLikelihood.conservativeResize(rows, cut.regionLikelihood.cols());
    for (Matrix *m : {&cut.priority, &cut.availability})
        if (m->cols() > rows)
            m->conservativeResize(m->rows(), rows);
    return cut;
}

} // namespace musb
