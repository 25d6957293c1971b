#include "planning/learnedbehaviour.h"

#include "model/floor.h"
#include "model/residentdetections.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace musb {

namespace {
constexpr Real kSlotTolerance = 1e-9; ///< t0 + i·Δt may fall a rounding error short of a slot start
} // namespace

LearnedBehaviour::LearnedBehaviour(int regionCount, Seconds slot)
    : m_slot(slot)
    , m_slotCount(std::max(1, static_cast<int>(std::ceil(kDaySeconds / slot - kSlotTolerance))))
    , m_uniform(RowVector::Constant(regionCount, 1.0 / regionCount))
{}

LearnedBehaviour::LearnedBehaviour(std::vector<std::string> regionIds, Seconds slot)
    : LearnedBehaviour(static_cast<int>(regionIds.size()), slot)
{
    m_regionIds = std::move(regionIds);
}

LearnedBehaviour::LearnedBehaviour(const Home &home)
    : LearnedBehaviour(
          [&home] {
              std::vector<std::string> ids;
              ids.reserve(home.regions.size());
              for (const Region &r : home.regions)
                  ids.push_back(r.id);
              return ids;
          }(),
          home.params.learnedSlot)
{}

bool LearnedBehaviour::covers(const Home &home) const
{
    if (home.regions.size() != static_cast<size_t>(regionCount()))
        return false;
    if (m_regionIds.empty())
        return true;
    for (size_t r = 0; r < home.regions.size(); ++r)
        if (home.regions[r].id != m_regionIds[r])
            return false;
    return true;
}

int LearnedBehaviour::slotOf(Seconds t) const
{
    return std::clamp(static_cast<int>(std::floor(t / m_slot + kSlotTolerance)), 0, m_slotCount - 1);
}

Eigen::Map<const RowVector> LearnedBehaviour::distribution(const std::string &residentId, Seconds t) const
{
    const auto it = m_tables.find(residentId);
    if (it == m_tables.end())
        return {m_uniform.data(), m_uniform.size()};
    return {it->second.row(slotOf(t)).data(), it->second.cols()};
}

void LearnedBehaviour::update(const std::string &residentId, const std::vector<Observation> &day, Real alpha)
{
    const int regions = regionCount();
    // g(p, R, t_k) as a slots × E 0/1 table.
    Matrix g = Matrix::Zero(m_slotCount, regions);
    for (const Observation &o : day)
        if (o.region >= 0 && o.region < regions)
            g(slotOf(o.time), o.region) = 1;
    if (g.sum() == 0)
        return; // f = 0 everywhere: Eq. 6 leaves L_l as it is (and no table is created)
    auto [it, inserted] = m_tables.try_emplace(residentId);
    if (inserted)
        it->second = m_uniform.replicate(m_slotCount, 1);
    Matrix &table = it->second;
    for (int k = 0; k < m_slotCount; ++k) {
        const Real f = g.row(k).sum(); // Eq. 5
        if (f >= 1)
            table.row(k) = alpha * g.row(k) / f + (1 - alpha) * table.row(k); // Eq. 6
    }
}

void LearnedBehaviour::update(const std::string &residentId, const std::vector<Detection> &day, const Floor &floor,
                              Real alpha)
{
    update(residentId, residentDetections<Observation>(residentId, day, floor), alpha);
}

namespace {

// Eq. 5–6 into one table for the slots with a sighting; the looks that missed her lower the
// regions they covered in the slots without one.
void learnInto(Matrix &table, const Matrix &g, const Matrix &missed, Real alpha)
{
    for (Eigen::Index k = 0; k < table.rows(); ++k) {
        const Real f = g.row(k).sum(); // Eq. 5
        if (f >= 1) {
            table.row(k) = alpha * g.row(k) / f + (1 - alpha) * table.row(k); // Eq. 6
        } else if (missed.row(k).sum() > 0) {
            const Real keep = 1 - alpha * LearnedBehaviour::kLookWeight;
            for (Eigen::Index r = 0; r < table.cols(); ++r)
                if (missed(k, r) > 0)
                    table(k, r) *= keep;
            table.row(k) /= table.row(k).sum();
        }
    }
}

} // namespace

std::vector<int> LearnedBehaviour::learnDay(const std::string &residentId, Weekday day,
                                            const std::vector<Observation> &seen, const std::vector<Look> &missed,
                                            Real alpha)
{
    const int regions = regionCount();
    Matrix g = Matrix::Zero(m_slotCount, regions);
    for (const Observation &o : seen)
        if (o.region >= 0 && o.region < regions)
            g(slotOf(o.time), o.region) = 1;
    Matrix m = Matrix::Zero(m_slotCount, regions);
    for (const Look &l : missed) {
        if (l.region < 0 || l.region >= regions || l.end <= l.start)
            continue;
        // Every slot the look overlaps (its last instant excluded).
        for (int k = slotOf(l.start); k <= slotOf(std::max(l.start, l.end - 1e-6)); ++k)
            m(k, l.region) = 1;
    }
    std::vector<int> learned;
    for (int k = 0; k < m_slotCount; ++k)
        if (g.row(k).sum() > 0 || m.row(k).sum() > 0)
            learned.push_back(k);
    if (learned.empty())
        return learned; // no evidence: no table is created
    for (std::map<std::string, Matrix> *tables : {&m_tables, &m_weekdayTables[static_cast<size_t>(day)]}) {
        auto [it, inserted] = tables->try_emplace(residentId);
        if (inserted)
            it->second = m_uniform.replicate(m_slotCount, 1);
        learnInto(it->second, g, m, alpha);
    }
    return learned;
}

std::vector<LearnedBehaviour::Look> LearnedBehaviour::missedBy(const std::vector<Look> &looks,
                                                               const std::vector<Look> &seen)
{
    std::vector<Look> missed;
    for (const Look &look : looks) {
        const bool seenThere = std::any_of(seen.begin(), seen.end(), [&](const Look &s) {
            return s.region == look.region && s.start <= look.end && s.end >= look.start;
        });
        if (!seenThere)
            missed.push_back(look);
    }
    return missed;
}

bool LearnedBehaviour::hasWeekdayTable(const std::string &residentId, Weekday day) const
{
    return m_weekdayTables[static_cast<size_t>(day)].count(residentId) > 0;
}

LearnedBehaviour LearnedBehaviour::forWeekday(Weekday day, int minDays) const
{
    LearnedBehaviour view(regionCount(), m_slot);
    view.m_regionIds = m_regionIds;
    view.m_tables = m_tables;
    view.m_daysSeen = m_daysSeen;
    if (daysSeen(day) < minDays)
        return view;
    for (const auto &[resident, table] : m_weekdayTables[static_cast<size_t>(day)])
        view.m_tables[resident] = table;
    return view;
}

std::vector<std::string> LearnedBehaviour::weekdayResidents(Weekday day) const
{
    std::vector<std::string> ids;
    for (const auto &entry : m_weekdayTables[static_cast<size_t>(day)])
        ids.push_back(entry.first);
    return ids;
}

Matrix LearnedBehaviour::weekdayTable(const std::string &residentId, Weekday day) const
{
    const auto &tables = m_weekdayTables[static_cast<size_t>(day)];
    const auto it = tables.find(residentId);
    return it == tables.end() ? m_uniform.replicate(m_slotCount, 1) : it->second;
}

void LearnedBehaviour::setWeekdayTable(const std::string &residentId, Weekday day, Matrix table)
{
    if (table.rows() != m_slotCount || table.cols() != regionCount())
        throw std::invalid_argument("learned behaviour of " + residentId + " on " + std::string(weekdayName(day)) +
                                    ": expected a " + std::to_string(m_slotCount) + " × " +
                                    std::to_string(regionCount()) + " table");
    m_weekdayTables[static_cast<size_t>(day)][residentId] = std::move(table);
}

std::vector<std::string> LearnedBehaviour::residents() const
{
    std::vector<std::string> ids;
    for (const auto &entry : m_tables)
        ids.push_back(entry.first);
    return ids;
}

Matrix LearnedBehaviour::table(const std::string &residentId) const
{
    const auto it = m_tables.find(residentId);
    if (it == m_tables.end())
        return m_uniform.replicate(m_slotCount, 1);
    return it->second;
}

void LearnedBehaviour::setTable(const std::string &residentId, Matrix table)
{
    if (table.rows() != m_slotCount || table.cols() != regionCount())
        throw std::invalid_argument("learned behaviour of " + residentId + ": expected a " +
                                    std::to_string(m_slotCount) + " × " + std::to_string(regionCount()) +
                                    " table");
    m_tables[residentId] = std::move(table);
}

} // namespace musb
