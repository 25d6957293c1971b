#pragma once
// L_l (Eq. 5–6) in the learned table: per resident the slots learned so far, each slot's
// distribution keyed by region id, so that the tables survive edits of the floor.

#include "model/home.h"
#include "planning/learnedbehaviour.h"

#include <QtGlobal>

#include <map>
#include <string>
#include <vector>

namespace musb::store {

class Connection;

/// The learned behaviour of one home with, per resident, which slots have ever been learned.
struct LearnedState final
{
    LearnedBehaviour behaviour;
    std::map<std::string, std::vector<bool>> learnedSlots; ///< per resident, per slot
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
    /// Replaces resident's row by their learned slots in state.
    void write(qint64 homeId, const Home &home, const LearnedState &state, const std::string &resident) const;

private:
    const Connection &m_connection;
};

} // namespace musb::store
