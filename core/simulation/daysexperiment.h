#pragma once
// Many days (SPEC §15): the experiment's grid on D consecutive dates in a home that learns. After
// each day what a robot's real day would have seen — at most three searches' sightings and the
// looks that missed, plus the staff's sightings — is learned overnight (Eq. 5–6, per weekday and
// for all days, LearnedBehaviour::learnDay), so that day d plans with what days 1..d−1 taught.
// Each learning strategy also runs without the learning on the same draws, beside the baselines.

#include "planning/learnedbehaviour.h"
#include "simulation/experiment.h"

#include "model/date.h"
#include "model/home.h"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace musb {

struct DaysExperimentOptions final
{
    ExperimentOptions grid;        ///< the grid of every day; its seed is day 1's (later days' derive from it)
    Date first;                    ///< day 1
    int days = 14;
    /// The strategies that learn: each runs twice a day, as itself (no learning, L_l uniform)
    /// and as "<name>+learned" with what the nights taught.
    std::vector<std::string> learners{"musb-belief"};
    int searchesPerDay = 3;        ///< the robot's real day: whose sightings and looks are learned
    /// learned_min_days: a weekday's table once seen this often; unset, the home's.
    std::optional<int> minDays;
    /// Called after each day with (days done, days in all), from the calling thread.
    std::function<void(int, int)> progress;
    /// Asked before each day (and by each day's grid): once true, the days done are returned.
    std::function<bool()> cancelled;
};

/// One day: its date, a Table2Row per strategy and N (the learned ones named "<name>+learned"),
/// and what its night learned.
struct DayResult final
{
    Date date;
    std::vector<Table2Row> rows;
    int sightings = 0;             ///< sightings learned that night (robot's and staff's)
    int missedLooks = 0;           ///< looks that missed a resident, learned that night
    double learnMs = 0;            ///< the night's learning for every resident
    bool weekdayTable = false;     ///< whether the day planned with its weekday's tables
    /// How much the learning counted: w_l of Eq. 11, the learned table's weight in L, mean over
    /// the present residents and the grid's window (every 10 min), as the day planned.
    double learnedWeight = 0;

    /// The row of strategy and N, or null.
    const Table2Row *row(const std::string &strategy, int n) const;
};

struct DaysExperimentResult final
{
    DaysExperimentOptions options;
    std::vector<std::string> strategies; ///< as in the rows: the grid's, then each learner's "+learned"
    std::vector<DayResult> days;
    LearnedBehaviour learned{0};         ///< what the last night left
    double seconds = 0;
    bool cancelled = false;              ///< stopped by DaysExperimentOptions::cancelled
};

/// Runs the days; throws InputError as Experiment does.
DaysExperimentResult runDays(const Home &home, DaysExperimentOptions options);

/// The name of a learner's learning run.
std::string learnedName(const std::string &strategy);
/// Whether a row's strategy is a learner's learning run ("musb-belief+learned").
bool isLearnedName(const std::string &row);
/// The strategy a row is of: "musb-belief" for "musb-belief+learned", else the name itself.
std::string strategyOfRow(const std::string &row);

} // namespace musb
