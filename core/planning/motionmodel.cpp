#include "planning/motionmodel.h"

#include "model/floor.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numeric>

namespace musb {

MotionModel::MotionModel(const Floor &floor)
    : MotionModel(floor.distances())
{}

MotionModel::MotionModel(Matrix distance)
    : m_regionCount(static_cast<int>(distance.rows()))
    , m_distance(std::move(distance))
{
    const int n = m_regionCount;
    m_orderBegin.reserve(static_cast<size_t>(n) + 1);
    m_orderBegin.push_back(0);
    std::vector<RegionIndex> row(static_cast<size_t>(n));
    for (RegionIndex from = 0; from < n; ++from) {
        std::iota(row.begin(), row.end(), 0);
        const auto d = [&](RegionIndex r) { return m_distance(from, r); };
        std::sort(row.begin(), row.end(), [&](RegionIndex x, RegionIndex y) {
            // The region itself first even if another one lies at distance 0.
            if (x == from || y == from)
                return x == from && y != from;
            return d(x) < d(y) || (d(x) == d(y) && x < y);
        });
        for (RegionIndex r : row) {
            if (r != from && !std::isfinite(d(r)))
                continue;
            m_order.push_back(r);
            m_orderDistance.push_back(r == from ? 0.0 : d(r));
            m_breakpoints.push_back(m_orderDistance.back());
        }
        m_orderBegin.push_back(static_cast<int>(m_order.size()));
    }
    std::sort(m_breakpoints.begin(), m_breakpoints.end());
    m_breakpoints.erase(std::unique(m_breakpoints.begin(), m_breakpoints.end()), m_breakpoints.end());
    const size_t levels = m_breakpoints.size() + 1; // level 0 is never used: d(R,R) = 0 is level 1
    m_columnSumStore.resize(levels);
    m_columnSums = std::make_unique<std::atomic<const RowVector *>[]>(levels);
    for (size_t i = 0; i < levels; ++i)
        m_columnSums[i].store(nullptr, std::memory_order_relaxed);
}

MotionModel::~MotionModel() = default;

std::span<const RegionIndex> MotionModel::byDistance(RegionIndex from) const
{
    const auto begin = static_cast<size_t>(m_orderBegin[static_cast<size_t>(from)]);
    const auto end = static_cast<size_t>(m_orderBegin[static_cast<size_t>(from) + 1]);
    return {m_order.data() + begin, end - begin};
}

int MotionModel::reachCount(RegionIndex from, Real radius) const
{
    const auto first = m_orderDistance.begin() + m_orderBegin[static_cast<size_t>(from)];
    const auto last = m_orderDistance.begin() + m_orderBegin[static_cast<size_t>(from) + 1];
    // Eq. 1 with SPEC §5's tolerance; the region itself (distance 0) is always inside.
    return std::max(1, static_cast<int>(std::upper_bound(first, last, radius + kMotionEpsilon) - first));
}

std::span<const RegionIndex> MotionModel::reach(RegionIndex from, Real radius) const
{
    return byDistance(from).first(static_cast<size_t>(reachCount(from, radius)));
}

Real MotionModel::probability(RegionIndex from, RegionIndex to, Real radius) const
{
    if (from != to && !(m_distance(from, to) <= radius + kMotionEpsilon))
        return 0;
    return 1.0 / reachCount(from, radius); // Eq. 2: μ = 1 / |R^r|
}

void MotionModel::row(RegionIndex from, Real radius, Eigen::Ref<RowVector> out) const
{
    assert(out.size() == m_regionCount);
    out.setZero();
    const auto members = reach(from, radius);
    const Real mu = 1.0 / static_cast<Real>(members.size());
    for (RegionIndex r : members)
        out[r] = mu;
}

void MotionModel::propagate(const Eigen::Ref<const RowVector> &distribution, Real radius,
                            Eigen::Ref<RowVector> out) const
{
    assert(distribution.size() == m_regionCount && out.size() == m_regionCount);
    out.setZero();
    for (RegionIndex from = 0; from < m_regionCount; ++from) {
        if (distribution[from] == 0)
            continue;
        const auto members = reach(from, radius);
        const Real share = distribution[from] / static_cast<Real>(members.size());
        for (RegionIndex r : members)
            out[r] += share;
    }
}

void MotionModel::addPropagatedAppointment(RegionIndex at, Real pA, Real radius, Real weight,
                                           Eigen::Ref<RowVector> out) const
{
    assert(out.size() == m_regionCount);
    if (m_regionCount == 1) {
        out[0] += weight;
        return;
    }
    // Σ_R' L(R') p_m(R', R) with L = q everywhere but p_a at R_a:
    // q·c(R) + (p_a − q)·p_m(R_a, R).
    const Real q = (1 - pA) / (m_regionCount - 1);
    out.noalias() += (weight * q) * columnSums(level(radius));
    const auto members = reach(at, radius);
    const Real share = weight * (pA - q) / static_cast<Real>(members.size());
    for (RegionIndex r : members)
        out[r] += share;
}

int MotionModel::level(Real radius) const
{
    const auto it = std::upper_bound(m_breakpoints.begin(), m_breakpoints.end(), radius + kMotionEpsilon);
    return std::max(1, static_cast<int>(it - m_breakpoints.begin()));
}

int MotionModel::reachCountAtLevel(RegionIndex from, int lvl) const
{
    const Real limit = m_breakpoints[static_cast<size_t>(lvl) - 1];
    const auto first = m_orderDistance.begin() + m_orderBegin[static_cast<size_t>(from)];
    const auto last = m_orderDistance.begin() + m_orderBegin[static_cast<size_t>(from) + 1];
    return std::max(1, static_cast<int>(std::upper_bound(first, last, limit) - first));
}

RowVector MotionModel::computeColumnSums(int lvl) const
{
    RowVector sums = RowVector::Zero(m_regionCount);
    for (RegionIndex from = 0; from < m_regionCount; ++from) {
        const int n = reachCountAtLevel(from, lvl);
        const RegionIndex *members = m_order.data() + m_orderBegin[static_cast<size_t>(from)];
        for (int i = 0; i < n; ++i)
            sums[members[i]] += 1.0 / n;
    }
    return sums;
}

const RowVector &MotionModel::columnSums(int lvl) const
{
    assert(lvl >= 1 && lvl <= levelCount());
    const auto slot = static_cast<size_t>(lvl);
    // Double-checked: the fast path is one acquire load; planners share this model across threads.
    if (const RowVector *cached = m_columnSums[slot].load(std::memory_order_acquire))
        return *cached;
    std::lock_guard lock(m_cacheMutex);
    if (!m_columnSumStore[slot]) {
        m_columnSumStore[slot] = std::make_unique<RowVector>(computeColumnSums(lvl));
        m_columnSums[slot].store(m_columnSumStore[slot].get(), std::memory_order_release);
    }
    return *m_columnSumStore[slot];
}

} // namespace musb
