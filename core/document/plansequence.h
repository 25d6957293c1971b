#pragma once
// A plan's steps grouped into the sequences a person reads (rest, search, drive), for tables,
// timelines and drawings of the trajectory.

#include "planning/planner.h"

#include <QString>

#include <optional>
#include <vector>

namespace musb::doc {

/// Consecutive steps of one action sequence: a full or cut search, a drive, or a run of rests.
struct PlanSequence final
{
    ActionKind kind = ActionKind::Rest;
    RegionIndex region = -1; ///< where it happens; a drive's origin k
    RegionIndex to = -1;     ///< a drive's target l
    int firstStep = 0;
    int steps = 0;           ///< steps of the plan it covers
    int length = 1;          ///< T^s or T^d (rests: steps); steps < length when cut at the horizon
    Seconds start = 0;
    Seconds end = 0;
    Real reward = 0;         ///< Σ R′ over its steps (undiscounted)
    int connector = -1;      ///< a lift ride: its index in Home::connectors

    bool isCut() const { return kind != ActionKind::Rest && steps < length; }
};

/// The plan's sequences in order; rests in one region are merged into one sequence.
std::vector<PlanSequence> planSequences(const Plan &plan);

/// Whether sequences[i] is a drive into the room sequences[i + 1] searches: the robot stops at its
/// door and sweeps the room from there (SPEC §11, §13). For any sequence with kind, region, to.
template <class Sequence>
bool drivesInToSearch(const std::vector<Sequence> &sequences, size_t i)
{
    return sequences[i].kind == ActionKind::Drive && i + 1 < sequences.size()
           && sequences[i + 1].kind == ActionKind::Search && sequences[i + 1].region == sequences[i].to;
}

/// Where the plan ends in a long rest (at least 10 minutes, and a sixth of its window): when
/// that rest begins. The planner expects to have found whom it can by then; a robot following
/// the search replans after every look and sighting, so the rest is no giving up.
std::optional<Seconds> trailingRest(const Plan &plan);

/// Where a sequence happens as a timeline's bar says it: the room, for a drive "→" and the room it
/// goes to; by the room's name when named and it has one (home may be null), else by its id.
QString sequencePlace(const PlanSequence &s, const Home *home, const Floor &floor, bool named);

/// "rest", "search" or "drive".
const char *actionName(ActionKind kind);
/// The same, and "ride" for a drive on a lift (SPEC §14).
const char *actionName(ActionKind kind, int connector);

} // namespace musb::doc
