#include "planning/backwardinduction.h"

#include "planning/transitionsystem.h"

#include <algorithm>
#include <cassert>
#include <cstdint>
#include <limits>
#include <utility>

namespace musb {

namespace {
constexpr Real kDeadEnd = -std::numeric_limits<Real>::infinity();
} // namespace

BackwardInduction::BackwardInduction(const TransitionSystem &system)
    : m_system(system)
{}

namespace {

/// The h lists of one plan P*_{t,s}: the regions of its next `cooldown` search starts and of its
/// next `cooldown` region entries, each with a 64-bit filter (bit region mod 64) so that most
/// membership tests are one AND — and all of them when the floor has at most 64 regions.
struct ListView
{
    std::uint64_t *bits; ///< [searches, entries]
    int *counts;         ///< [searches, entries]
    int *items;          ///< searches[cooldown], entries[cooldown]
};

inline std::uint64_t bitOf(int region)
{
    return std::uint64_t(1) << (static_cast<unsigned>(region) & 63u);
}

/// Whether region is among list[0..count), given the list's filter.
inline bool contains(std::uint64_t bits, const int *list, int count, int region, bool exactBits)
{
    if (!(bits & bitOf(region)))
        return false;
    if (exactBits)
        return true;
    for (int i = 0; i < count; ++i)
        if (list[i] == region)
            return true;
    return false;
}

/// out = [front] + next, truncated to cooldown, with its filter.
inline void push(int front, const int *next, int nextCount, int cooldown, int *out, int &outCount,
                 std::uint64_t &outBits)
{
    out[0] = front;
    const int n = std::min(nextCount, cooldown - 1);
    std::uint64_t bits = bitOf(front);
    for (int i = 0; i < n; ++i) {
        out[i + 1] = next[i];
        bits |= bitOf(next[i]);
    }
    outCount = n + 1;
    outBits = bits;
}

} // namespace

void BackwardInduction::solve(const Matrix &regionReward, const Mask &allowed, const Options &options,
                              const Mask &closedRides)
{
    m_options = options;
    m_options.cooldown = std::max(0, options.cooldown);
    m_steps = static_cast<int>(regionReward.rows());
    const int states = m_system.stateCount();
    assert(regionReward.cols() == m_system.regionCount());
    assert(allowed.size() == 0 || (allowed.rows() == m_steps && allowed.cols() == m_system.regionCount()));

    if (m_policy.rows() < m_steps || m_policy.cols() != states)
        m_policy.resize(std::max<Eigen::Index>(m_steps, m_policy.rows()), states);
    if (m_value.size() != states) {
        m_value.resize(states);
        m_next.resize(states);
    }
    // Per state and layer: counts [searches, entries], then cooldown searches, cooldown entries.
    m_listStride = 2 + 2 * m_options.cooldown;
    for (int layer = 0; layer < 2; ++layer) {
        m_lists[layer].assign(static_cast<size_t>(states) * static_cast<size_t>(m_listStride), 0);
        m_listBits[layer].assign(2 * static_cast<size_t>(states), 0);
    }

    const bool masked = allowed.size() != 0;
    if (m_options.cooldown == 0)
        masked ? run<true, false>(regionReward, allowed, closedRides)
               : run<false, false>(regionReward, allowed, closedRides);
    else
        masked ? run<true, true>(regionReward, allowed, closedRides)
               : run<false, true>(regionReward, allowed, closedRides);
}

template<bool Masked, bool WithH>
void BackwardInduction::run(const Matrix &regionReward, const Mask &allowed, const Mask &closedRides)
{
    assert(closedRides.size() == 0 ||
           (closedRides.rows() == m_steps && closedRides.cols() == static_cast<Eigen::Index>(m_system.rides().size())));
    const bool rides = closedRides.size() != 0;
    const int states = m_system.stateCount();
    const int cooldown = m_options.cooldown;
    const int stride = m_listStride;
    const Real gamma = m_options.gamma;
    const bool hDrives = m_options.hDrives;
    const bool exactBits = m_system.regionCount() <= 64;
    const TransitionSystem::Action *actions = m_system.actions().data();
    const int *begin = m_system.actionBegins();
    Real *next = m_next.data();
    Real *current = m_value.data();
    m_next.setZero(); // U_H = 0
    int *nextLists = m_lists[1].data();
    int *currentLists = m_lists[0].data();
    std::uint64_t *nextBits = m_listBits[1].data();
    std::uint64_t *currentBits = m_listBits[0].data();
    const auto view = [&](int *lists, std::uint64_t *bits, int s) {
        int *base = lists + static_cast<ptrdiff_t>(s) * stride;
        return ListView{bits + 2 * static_cast<ptrdiff_t>(s), base, base + 2};
    };

    for (int t = m_steps - 1; t >= 0; --t) {
        const Real *r = regionReward.row(t).data();
        const unsigned char *ok = Masked ? allowed.row(t).data() : nullptr;
        const unsigned char *closed = rides ? closedRides.row(t).data() : nullptr;
        int *policy = m_policy.row(t).data();
        for (int s = 0; s < states; ++s) {
            int best = -1;
            Real bestValue = kDeadEnd;
            for (int a = begin[s], end = begin[s + 1]; a < end; ++a) {
                const TransitionSystem::Action &act = actions[a];
                if (Masked && act.barrable && !ok[act.region])
                    continue; // SPEC §3: not offered while its region is barred
                if (closed && act.ride >= 0 && closed[act.ride])
                    continue; // SPEC §14: no ride on a lift out of service
                const Real future = next[act.successor];
                if (future == kDeadEnd)
                    continue;
                Real reward = act.attractivity * r[act.region]; // Eq. 17
                if (WithH && reward != 0) {
                    // Eq. 20: h = 0 when the rest of the plan searches k again (rest, search) or,
                    // for drives, enters region(α) again, within the cool-down.
                    const ListView after = view(nextLists, nextBits, act.successor);
                    if (act.kind != ActionKind::Drive) {
                        if (contains(after.bits[0], after.items, after.counts[0], act.from, exactBits))
                            reward = 0;
                    } else if (hDrives &&
                               contains(after.bits[1], after.items + cooldown, after.counts[1], act.region, exactBits)) {
                        reward = 0;
                    }
                }
                const Real value = reward + gamma * future; // Eq. 18
                if (best < 0 || value > bestValue) {       // ties: the first action wins
                    best = a;
                    bestValue = value;
                }
            }
            current[s] = bestValue;
            policy[s] = best; // Eq. 19
            if (!WithH)
                continue;
            const ListView mine = view(currentLists, currentBits, s);
            if (best < 0) {
                mine.counts[0] = mine.counts[1] = 0;
                mine.bits[0] = mine.bits[1] = 0;
                continue;
            }
            // P*_{t,s} = α followed by P*_{t+1,succ(α)}: its lists are the successor's, plus α's
            // search start or region entry in front.
            const TransitionSystem::Action &act = actions[best];
            const ListView after = view(nextLists, nextBits, act.successor);
            std::copy_n(after.counts, stride, mine.counts);
            mine.bits[0] = after.bits[0];
            mine.bits[1] = after.bits[1];
            if (act.startsSearch)
                push(act.from, after.items, after.counts[0], cooldown, mine.items, mine.counts[0], mine.bits[0]);
            if (act.entersRegion)
                push(act.to, after.items + cooldown, after.counts[1], cooldown, mine.items + cooldown, mine.counts[1],
                     mine.bits[1]);
        }
        std::swap(current, next);
        std::swap(currentLists, nextLists);
        std::swap(currentBits, nextBits);
    }
    // After the last swap `next` holds U_0; keep it in m_value.
    if (next != m_value.data())
        m_value.swap(m_next);
}

void BackwardInduction::extract(int s0, std::vector<int> &plan) const
{
    plan.clear();
    plan.reserve(static_cast<size_t>(m_steps));
    int s = s0;
    for (int t = 0; t < m_steps; ++t) { // Algorithm 1
        const int a = m_policy(t, s);
        assert(a >= 0 && "extract needs a finite value(s0)");
        if (a < 0)
            break;
        plan.push_back(a);
        s = m_system.action(a).successor;
    }
}

void BackwardInduction::rewards(const std::vector<int> &plan, const Matrix &regionReward,
                                std::vector<Real> &out) const
{
    const int cooldown = m_options.cooldown;
    out.assign(plan.size(), 0);
    std::vector<int> searches; // front = soonest
    std::vector<int> entries;
    for (size_t i = plan.size(); i-- > 0;) {
        const TransitionSystem::Action &act = m_system.action(plan[i]);
        Real reward = act.attractivity * regionReward(static_cast<Eigen::Index>(i), act.region);
        if (cooldown > 0 && reward != 0) {
            if (act.kind != ActionKind::Drive) {
                if (std::find(searches.begin(), searches.end(), act.from) != searches.end())
                    reward = 0;
            } else if (m_options.hDrives && std::find(entries.begin(), entries.end(), act.region) != entries.end()) {
                reward = 0;
            }
        }
        out[i] = reward;
        if (cooldown == 0)
            continue;
        if (act.startsSearch)
            searches.insert(searches.begin(), act.from);
        if (act.entersRegion)
            entries.insert(entries.begin(), act.to);
        if (searches.size() > static_cast<size_t>(cooldown))
            searches.pop_back();
        if (entries.size() > static_cast<size_t>(cooldown))
            entries.pop_back();
    }
}

} // namespace musb
