#pragma once
// L_l (Eq. 5–6): what the robot has learned about where each resident spends each 5-minute slot.

#include "model/date.h"
#include "model/home.h"
#include "model/types.h"

#include <array>
#include <map>
#include <string>
#include <vector>

namespace musb {

class Floor;

/// Per resident a (slots × E) table of L_l, uniform until learned, updated once a day by Eq. 6;
/// and the same per weekday (SPEC §15), which the planner takes once that weekday has been seen
/// often enough.
class LearnedBehaviour final
{
public:
    /// A day's detection with its region resolved.
    struct Observation final
    {
        Seconds time = 0;
        RegionIndex region = -1;
    };
    /// A search of a region by the robot that did not see the resident (SPEC §15): evidence
    /// that she was elsewhere then.
    struct Look final
    {
        Seconds start = 0;
        Seconds end = 0;
        RegionIndex region = -1;
    };
    /// How much a look that missed her lowers its slot, relative to α: a look may miss someone
    /// (coverage, a person behind a door); a sighting does not see someone who is not there.
    static constexpr Real kLookWeight = 0.5;

    /// Tables are keyed by region index of one floor with regionCount regions; slot in seconds.
    /// Regions known by index alone: covers() any floor of regionCount regions (tests, tools).
    LearnedBehaviour(int regionCount, Seconds slot = 300);
    /// Over these regions (a home's, by id, in its order): covers() only a floor of the same ids.
    LearnedBehaviour(std::vector<std::string> regionIds, Seconds slot);
    /// Over home's regions, with its slot length (params.learnedSlot).
    explicit LearnedBehaviour(const Home &home);

    int regionCount() const { return static_cast<int>(m_uniform.size()); }
    /// The regions the tables are keyed by, by id (empty: by index alone).
    const std::vector<std::string> &regionIds() const { return m_regionIds; }
    /// Whether the tables still describe home's floor: the same regions by id in the same order
    /// (a room added, removed or renamed since: no), or, known by index alone, as many regions.
    bool covers(const Home &home) const;
    Seconds slot() const { return m_slot; }
    int slotCount() const { return m_slotCount; }
    /// The slot t_k containing t, clamped to the day.
    int slotOf(Seconds t) const;

    /// L_l(p, ·, t_k) for the slot containing t; uniform for a resident not learned yet.
    Eigen::Map<const RowVector> distribution(const std::string &residentId, Seconds t) const;

    /// Eq. 5–6: g(p, R, t_k) = 1 if p was seen in R in slot k, f = Σ_R g; where f ≥ 1 the slot
    /// becomes α·g/f + (1 − α)·L_l, other slots stay as they are.
    void update(const std::string &residentId, const std::vector<Observation> &day, Real alpha);
    /// The same from a day's detections (only residentId's count); throws InputError naming an
    /// unknown region.
    void update(const std::string &residentId, const std::vector<Detection> &day, const Floor &floor, Real alpha);

    /// One night's learning from a day of weekday `day` (SPEC §15), into the all-days table and
    /// that weekday's: Eq. 5–6 for the slots she was seen in; in a slot she was not seen in, each
    /// region a look covered keeps 1 − α·kLookWeight of its value and the row is normalised again
    /// (the mass goes to the other regions; every row stays a distribution).
    /// Returns the slots it learned (ascending): where she was seen or a look missed her.
    std::vector<int> learnDay(const std::string &residentId, Weekday day, const std::vector<Observation> &seen,
                              const std::vector<Look> &missed, Real alpha);
    /// The looks that missed a resident: each of `looks` in whose region she was not seen while it
    /// lasted. `seen` are her sightings as spans (an instant's start and end are equal).
    static std::vector<Look> missedBy(const std::vector<Look> &looks, const std::vector<Look> &seen);
    /// A day of that weekday learned (once per day, for all residents).
    void countDay(Weekday day) { ++m_daysSeen[static_cast<size_t>(day)]; }
    int daysSeen(Weekday day) const { return m_daysSeen[static_cast<size_t>(day)]; }
    bool hasWeekdayTable(const std::string &residentId, Weekday day) const;
    /// learned_min_days' default (SPEC §15): a weekday's tables are used once it was seen this often.
    static constexpr int kMinDays = 3;
    /// What a planner uses on a day of weekday `day`: that weekday's tables once it has been seen
    /// on at least minDays days (learned_min_days), else the all-days tables. The view holds no
    /// weekday tables of its own, so that taking it again is the same view.
    LearnedBehaviour forWeekday(Weekday day, int minDays) const;

    /// For persistence: the residents with a table, and each table (slots × E).
    std::vector<std::string> residents() const;
    bool hasTable(const std::string &residentId) const { return m_tables.count(residentId) > 0; }
    /// The resident's table, or a uniform one if not learned yet.
    Matrix table(const std::string &residentId) const;
    /// Installs a stored table; it must be slotCount() × regionCount() (std::invalid_argument if not).
    void setTable(const std::string &residentId, Matrix table);
    void clear(const std::string &residentId) { m_tables.erase(residentId); }
    /// The same for the tables of one weekday, and how many days of it were learned.
    std::vector<std::string> weekdayResidents(Weekday day) const;
    Matrix weekdayTable(const std::string &residentId, Weekday day) const;
    void setWeekdayTable(const std::string &residentId, Weekday day, Matrix table);
    void setDaysSeen(Weekday day, int days) { m_daysSeen[static_cast<size_t>(day)] = days; }

private:
    Seconds m_slot = 300;
    int m_slotCount = 288;
    std::vector<std::string> m_regionIds;
    RowVector m_uniform;
    std::map<std::string, Matrix> m_tables;
    std::array<std::map<std::string, Matrix>, 7> m_weekdayTables;
    std::array<int, 7> m_daysSeen{};
};

} // namespace musb
