#pragma once
// Every planner and strategy by name (SPEC §13), what each may do, and which is the default. The
// command line (plan, dispatch, bench, simulate, experiment), the studio's Planner box, its
// simulation panel and its experiment dialog all read this list; nothing else compares a name.

#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace musb {

/// The planners and strategies, in the order every list shows them.
enum class PlannerId {
    Musb,         ///< the paper's M-USB, literal (Planner, SPEC §6)
    MusbMemory,   ///< the paper's planner replanned with a memory of where the robot looked
    MusbBelief,   ///< this project's planner (BeliefPlanner): the default
    WeightedWalk, ///< the paper's Weighted Informed Walk
    RandomWalk,   ///< the paper's Random Walk
    Oracle,       ///< sees where every resident truly is: the limit, in simulation only
};

struct PlannerInfo final
{
    PlannerId id;
    std::string_view name;    ///< as the command line, the files and the charts spell it
    std::string_view summary; ///< a few words, English, for help texts
    /// Makes a plan a robot can carry out (plan, dispatch, bench, the studio's preview). The
    /// others exist only as strategies of the simulated robot.
    bool plansForRobot = false;
    /// Why a strategy cannot plan for a robot (empty for those that can).
    std::string_view simulationOnly;
    /// The simulated robot's strategy plans with a BeliefPlanner (one per thread).
    bool usesBeliefPlanner = false;
};

namespace planners {

/// Every entry, in PlannerId's order.
std::span<const PlannerInfo> all();
/// The entry called name, or null.
const PlannerInfo *find(std::string_view name);
const PlannerInfo &info(PlannerId id);
/// musb-belief: the studio's, plan's and dispatch's planner unless told otherwise (SPEC §13).
const PlannerInfo &defaultPlanner();
/// The names, in order; only those that plan for a robot if robotOnly.
std::vector<std::string> names(bool robotOnly = false);
/// The same as one line, "musb, musb-memory, …".
std::string namesText(bool robotOnly = false);
/// Each name with its summary, "musb (the paper's M-USB, literal), …", for help texts.
std::string describe(bool robotOnly = false);

} // namespace planners

} // namespace musb
