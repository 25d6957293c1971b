#pragma once
// A /musb/plan as the robot reads it (SPEC §10 `plan` JSON + plan_id): the query and the plan's
// action sequences, checked once against the robot's own home.

#include "model/date.h"
#include "planning/planner.h"

#include <QJsonObject>
#include <QString>

#include <optional>
#include <vector>

namespace musb::robot {

/// The plan a robot executes: whom it looks for and what it does, sequence by sequence.
struct ReceivedPlan final
{
    /// Consecutive steps of one rest run, search or drive.
    struct Sequence final
    {
        ActionKind kind = ActionKind::Rest;
        RegionIndex region = -1;
        RegionIndex to = -1; ///< drives only
        int connector = -1;  ///< a lift ride (a drive): its index in Home::connectors
        int firstStep = 0;
        int steps = 1;
    };

    QString planId;
    Date date;
    Seconds start = 0;
    Seconds deadline = 0;
    Seconds dt = 10;
    int steps = 0;
    RegionIndex from = -1;
    std::vector<int> queried; ///< resident indices of query.find, in order
    std::vector<Sequence> sequences;

    /// Reads and checks the plan JSON against home and floor: every id known, every drive between
    /// robot neighbours, steps consecutive. nullopt with *error saying what is wrong.
    static std::optional<ReceivedPlan> read(const QString &planId, const QJsonObject &plan,
                                            const Home &home, const Floor &floor, QString *error);

    /// The plan's step at time t (clamped to [0, steps − 1]).
    int stepAt(Seconds t) const;
    /// Whether it is a building's leg (SPEC §14): it ends with a lift ride, which the robot
    /// does not drive; it goes to the lift's door and is done there.
    bool endsInRide() const { return !sequences.empty() && sequences.back().connector >= 0; }
};

} // namespace musb::robot
