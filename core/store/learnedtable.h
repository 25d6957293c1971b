#pragma once
// L_l (Eq. 5–6) in the learned table: per resident the slots learned so far, each slot's
// distribution keyed by region id, so that the tables survive edits of the floor.

#include "model/home.h"
#include "planning/learnedbehaviour.h"

#include <QtGlobal>

#include <array>
#include <map>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

namespace musb::store {

class Connection;

/// The learned behaviour of one home with, per resident, which slots have ever been learned.
struct LearnedState final
{
    using Slots = std::map<std::string, std::vector<bool>>; ///< per resident, per slot
    LearnedBehaviour behaviour;
    Slots learnedSlots;
    std::array<Slots, 7> weekdaySlots; ///< the same for each weekday's tables (SPEC §15)
};

/// Reads and writes a home's L_l rows; the caller holds the transaction. Only learned slots are
/// stored (the others are uniform): a few kilobytes per resident, read in milliseconds.
class LearnedTable final
{
public:
    explicit LearnedTable(const Connection &connection) : m_connection(connection) {}

    /// L_l over home's regions. A learned slot whose regions changed since (a room added or
    /// removed) gives the new room the uniform value and is normalised again; a row of another
    /// slot length is ignored (uniform).
    LearnedState read(qint64 homeId, const Home &home) const;
    /// Per weekday (Mon first), the days learned into its tables.
    std::array<int, 7> daysSeen(qint64 homeId) const;
    /// Replaces resident's rows (all days, and each weekday's) by their learned slots in state.
    void write(qint64 homeId, const Home &home, const LearnedState &state, const std::string &resident) const;

private:
    /// The rows of learned (weekday nullopt) or of learned_weekdays for that weekday.
    void readTables(qint64 homeId, const Home &home, const std::unordered_map<std::string, int> &regionIndex,
                    std::optional<Weekday> weekday, LearnedState &state) const;
    void writeTable(qint64 homeId, const Home &home, const Matrix &table, const std::vector<bool> &learnedSlots,
                    const std::string &resident, std::optional<Weekday> weekday) const;

    const Connection &m_connection;
};

} // namespace musb::store
