#include "planning/priorityfunction.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstring>
#include <limits>

namespace musb {

namespace {
constexpr int kMaxSweeps = 20000;   ///< block-coordinate sweeps for the row targets
constexpr Real kSweepTolerance = 1e-13;
constexpr Real kPriorFloor = 0.05;  ///< keeps every available entry positive (SPEC §6: π > 0 where β = 1)
} // namespace

void PriorityFunction::compute(const Matrix &availability, Matrix &priority)
{
    m_residents = static_cast<int>(availability.rows());
    m_steps = static_cast<int>(availability.cols());
    if (priority.rows() != m_residents || priority.cols() != m_steps)
        priority.resize(m_residents, m_steps);
    groupByMask(availability);
    solveRowTargets(m_steps);
    buildPrior(availability);
    scale();
    // π = diag(u)·K·diag(v), each available column normalised so that Eq. 15 holds exactly.
    for (int i = 0; i < m_steps; ++i) {
        auto column = priority.col(i);
        if (m_stepMask[static_cast<size_t>(i)] < 0) {
            column.setZero();
            continue;
        }
        column = m_u.cwiseProduct(m_prior.col(i)) * m_v[i];
        const Real total = column.sum();
        if (total > 0)
            column /= total;
    }
}

void PriorityFunction::groupByMask(const Matrix &availability)
{
    const auto p = static_cast<size_t>(m_residents);
    m_masks.clear();
    m_maskCount.clear();
    m_stepMask.assign(static_cast<size_t>(m_steps), -1);
    m_available = 0;
    std::vector<unsigned char> column(p);
    for (int i = 0; i < m_steps; ++i) {
        bool anyone = false;
        for (size_t r = 0; r < p; ++r) {
            column[r] = availability(static_cast<Eigen::Index>(r), i) > 0.5 ? 1 : 0;
            anyone = anyone || column[r];
        }
        if (!anyone)
            continue;
        ++m_available;
        // Few distinct masks (they change only at appointment bounds): the previous step's first.
        int found = i > 0 ? m_stepMask[static_cast<size_t>(i) - 1] : -1;
        if (found < 0 || std::memcmp(&m_masks[static_cast<size_t>(found) * p], column.data(), p) != 0) {
            found = -1;
            for (size_t m = 0; m < m_maskCount.size() && found < 0; ++m)
                if (std::memcmp(&m_masks[m * p], column.data(), p) == 0)
                    found = static_cast<int>(m);
        }
        if (found < 0) {
            found = static_cast<int>(m_maskCount.size());
            m_masks.insert(m_masks.end(), column.begin(), column.end());
            m_maskCount.push_back(0);
        }
        ++m_maskCount[static_cast<size_t>(found)];
        m_stepMask[static_cast<size_t>(i)] = found;
    }
}

// Eq. 16 in the least-squares sense: the row sums r closest to H/P, i.e. of minimum norm (Σ r is
// fixed), subject to each step giving exactly 1 to its available residents. Block-coordinate
// descent: each mask in turn water-fills its steps onto its least-loaded residents.
void PriorityFunction::solveRowTargets(int steps)
{
    const auto p = static_cast<size_t>(m_residents);
    const auto masks = static_cast<Eigen::Index>(m_maskCount.size());
    m_share.resize(masks, m_residents); // explicit: EIGEN_NO_AUTOMATIC_RESIZING
    m_share.setZero();
    m_targets.resize(m_residents);
    for (Eigen::Index m = 0; m < masks; ++m) {
        const unsigned char *mask = &m_masks[static_cast<size_t>(m) * p];
        const auto members = std::count(mask, mask + p, 1);
        for (size_t r = 0; r < p; ++r)
            if (mask[r])
                m_share(m, static_cast<Eigen::Index>(r)) = Real(m_maskCount[static_cast<size_t>(m)]) / members;
    }
    m_targets = m_share.colwise().sum().transpose();

    for (int sweep = 0; sweep < kMaxSweeps && masks > 1; ++sweep) {
        Real change = 0;
        for (Eigen::Index m = 0; m < masks; ++m) {
            const unsigned char *mask = &m_masks[static_cast<size_t>(m) * p];
            m_sorted.clear();
            for (size_t r = 0; r < p; ++r)
                if (mask[r]) {
                    const auto i = static_cast<Eigen::Index>(r);
                    m_sorted.emplace_back(m_targets[i] - m_share(m, i), static_cast<int>(r));
                }
            std::sort(m_sorted.begin(), m_sorted.end());
            // Water level λ with Σ max(0, λ − b_p) = count_m.
            Real prefix = 0;
            Real level = 0;
            for (size_t j = 0; j < m_sorted.size(); ++j) {
                prefix += m_sorted[j].first;
                level = (m_maskCount[static_cast<size_t>(m)] + prefix) / static_cast<Real>(j + 1);
                if (j + 1 == m_sorted.size() || level <= m_sorted[j + 1].first)
                    break;
            }
            for (const auto &[base, r] : m_sorted) {
                const Real share = std::max<Real>(0, level - base);
                change = std::max(change, std::abs(share - m_share(m, r)));
                m_targets[r] = base + share;
                m_share(m, r) = share;
            }
        }
        if (change <= kSweepTolerance * std::max(1, steps))
            break;
    }
    snapToLevels();

    const Real even = static_cast<Real>(m_available) / std::max(1, m_residents);
    bool allEven = true;
    for (Eigen::Index r = 0; r < m_targets.size(); ++r)
        allEven = allEven && std::abs(m_targets[r] - even) <= kTolerance;
    if (allEven)
        m_targets.setConstant(even); // exactly H/P when every step has someone available
    m_feasible = allEven && m_available == steps;
}

// The optimum's row sums take few distinct values ("levels"): every mask gives all its steps to
// its members on the lowest level among them, so a level's value is (steps of its masks)/(members),
// a ratio of integers with denominator ≤ P. Distinct levels therefore differ by ≥ 1/P², far more
// than the iteration's error: group by that and recompute the values exactly.
void PriorityFunction::snapToLevels()
{
    const auto p = static_cast<size_t>(m_residents);
    if (p == 0)
        return;
    const Real gap = 0.25 / static_cast<Real>(p * p);
    m_sorted.clear();
    for (size_t r = 0; r < p; ++r)
        m_sorted.emplace_back(m_targets[static_cast<Eigen::Index>(r)], static_cast<int>(r));
    std::sort(m_sorted.begin(), m_sorted.end());
    std::vector<int> levelOf(p, 0);
    std::vector<Real> levelSteps(1, 0);
    std::vector<int> levelSize(1, 0);
    for (size_t j = 0; j < p; ++j) {
        if (j > 0 && m_sorted[j].first - m_sorted[j - 1].first > gap) {
            levelSteps.push_back(0);
            levelSize.push_back(0);
        }
        levelOf[static_cast<size_t>(m_sorted[j].second)] = static_cast<int>(levelSize.size()) - 1;
        ++levelSize.back();
    }
    for (size_t m = 0; m < m_maskCount.size(); ++m) {
        int lowest = static_cast<int>(levelSize.size());
        for (size_t r = 0; r < p; ++r)
            if (m_masks[m * p + r])
                lowest = std::min(lowest, levelOf[r]);
        levelSteps[static_cast<size_t>(lowest)] += m_maskCount[m];
    }
    Vector exact(m_residents);
    for (size_t r = 0; r < p; ++r) {
        const auto level = static_cast<size_t>(levelOf[r]);
        exact[static_cast<Eigen::Index>(r)] = levelSteps[level] / levelSize[level];
    }
    // Keep the iterate if the grouping was not the optimum's (cannot happen once converged).
    if ((exact - m_targets).cwiseAbs().maxCoeff() <= gap)
        m_targets = exact;
}

void PriorityFunction::buildPrior(const Matrix &availability)
{
    if (m_prior.rows() != m_residents || m_prior.cols() != m_steps)
        m_prior.resize(m_residents, m_steps);
    const Real slice = static_cast<Real>(m_steps) / std::max(1, m_residents);
    const Real sigma = slice / 2;
    for (int r = 0; r < m_residents; ++r) {
        // Centred on the slice's steps; step i stands for [i, i+1), hence the −½.
        const Real centre = (r + 0.5) * slice - 0.5;
        for (int i = 0; i < m_steps; ++i) {
            const Real z = (i - centre) / sigma;
            // Beyond |z| ≈ 9.5 the bump is below half an ulp of the floor: skip the exp, same value.
            const Real bump = z * z < 90 ? std::exp(-0.5 * z * z) : 0.0;
            m_prior(r, i) = availability(r, i) > 0.5 ? bump + kPriorFloor : 0.0;
        }
    }
    pruneToOptimum();
}

// Some entries are 0 in every matrix with the target row sums: where Eq. 16 cannot hold, a step
// goes only to its available residents on the lowest level; and even where it holds, a resident
// may need every step it is available at (then the others get 0 there). Sinkhorn only creeps
// towards such zeros, so take them out of the support first: an edge (mask m, resident p) can carry
// steps iff it does in the solution found, or p reaches m in the residual graph (p → masks that
// give it steps → their members → …), which closes a cycle along which steps can be moved.
void PriorityFunction::pruneToOptimum()
{
    const auto p = static_cast<size_t>(m_residents);
    const size_t masks = m_maskCount.size();
    if (p == 0 || masks == 0)
        return;
    constexpr Real kCarries = 1e-9;
    std::vector<unsigned char> usable(masks * p, 0);
    std::vector<unsigned char> seenMask(masks), seenResident(p);
    std::vector<int> queue;
    for (size_t start = 0; start < p; ++start) {
        std::fill(seenMask.begin(), seenMask.end(), 0);
        std::fill(seenResident.begin(), seenResident.end(), 0);
        queue.assign(1, static_cast<int>(start));
        seenResident[start] = 1;
        while (!queue.empty()) {
            const auto r = static_cast<size_t>(queue.back());
            queue.pop_back();
            for (size_t m = 0; m < masks; ++m) {
                if (seenMask[m] || m_share(static_cast<Eigen::Index>(m), static_cast<Eigen::Index>(r)) <= kCarries)
                    continue;
                seenMask[m] = 1;
                for (size_t q = 0; q < p; ++q)
                    if (m_masks[m * p + q] && !seenResident[q]) {
                        seenResident[q] = 1;
                        queue.push_back(static_cast<int>(q));
                    }
            }
        }
        for (size_t m = 0; m < masks; ++m)
            usable[m * p + start] = m_masks[m * p + start] &&
                                    (seenMask[m] || m_share(static_cast<Eigen::Index>(m), static_cast<Eigen::Index>(start)) > kCarries);
    }
    // The levels give the first kind of zero exactly, whatever the iterate's rounding.
    const Real gap = 0.25 / static_cast<Real>(p) / static_cast<Real>(p);
    for (size_t m = 0; m < masks; ++m) {
        Real lowest = std::numeric_limits<Real>::infinity();
        for (size_t r = 0; r < p; ++r)
            if (m_masks[m * p + r])
                lowest = std::min(lowest, m_targets[static_cast<Eigen::Index>(r)]);
        for (size_t r = 0; r < p; ++r)
            if (m_targets[static_cast<Eigen::Index>(r)] > lowest + gap)
                usable[m * p + r] = 0;
        // Never leave a step to nobody (Eq. 15); only an unconverged iterate could ask for that.
        if (std::none_of(&usable[m * p], &usable[m * p] + p, [](unsigned char u) { return u != 0; }))
            std::copy(&m_masks[m * p], &m_masks[m * p] + p, &usable[m * p]);
    }
    for (int i = 0; i < m_steps; ++i) {
        const int m = m_stepMask[static_cast<size_t>(i)];
        if (m < 0)
            continue;
        for (int r = 0; r < m_residents; ++r)
            if (!usable[static_cast<size_t>(m) * p + static_cast<size_t>(r)])
                m_prior(r, i) = 0;
    }
}

// Sinkhorn–Knopp: alternately scale rows to the targets and available columns to 1.
void PriorityFunction::scale()
{
    if (m_u.size() != m_residents) {
        m_u.resize(m_residents);
        m_rowSums.resize(m_residents);
    }
    if (m_v.size() != m_steps) {
        m_v.resize(m_steps);
        m_colSums.resize(m_steps);
    }
    for (int i = 0; i < m_steps; ++i)
        m_v[i] = m_stepMask[static_cast<size_t>(i)] < 0 ? 0.0 : 1.0;
    m_u.setZero();
    m_rounds = 0;
    for (;; ++m_rounds) {
        m_rowSums.noalias() = m_prior * m_v;
        if (m_rounds > 0) {
            Real error = 0;
            for (int r = 0; r < m_residents; ++r)
                error = std::max(error, std::abs(m_u[r] * m_rowSums[r] - m_targets[r]) / std::max<Real>(1, m_targets[r]));
            if (error <= kTolerance || m_rounds >= kMaxRounds)
                break;
        }
        for (int r = 0; r < m_residents; ++r)
            m_u[r] = m_rowSums[r] > 0 ? m_targets[r] / m_rowSums[r] : 0.0;
        m_colSums.noalias() = m_prior.transpose() * m_u;
        for (int i = 0; i < m_steps; ++i)
            m_v[i] = m_colSums[i] > 0 ? 1.0 / m_colSums[i] : 0.0;
    }
}

} // namespace musb
