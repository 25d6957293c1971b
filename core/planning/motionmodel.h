#pragma once
// The residents' motion model (Eq. 1–2) with the precomputed reach orders that make it cheap.

#include "model/types.h"

#include <atomic>
#include <memory>
#include <mutex>
#include <span>
#include <vector>

namespace musb {

class Floor;

/// p_m(R1, R2, p, Δt): uniform over the regions within reach v_p·Δt of R1 (Eq. 1–2).
class MotionModel final
{
public:
    explicit MotionModel(const Floor &floor);
    /// Over given distances d(R1, R2), such as a resident's own across levels (SPEC §14).
    explicit MotionModel(Matrix distance);
    ~MotionModel();
    MotionModel(const MotionModel &) = delete;
    MotionModel &operator=(const MotionModel &) = delete;

    int regionCount() const { return m_regionCount; }
    /// d(R1, R2) the model was built over.
    const Matrix &distances() const { return m_distance; }

    /// The regions reachable from `from`, nearest first (ties by index); `from` itself comes first.
    std::span<const RegionIndex> byDistance(RegionIndex from) const;
    /// R^r(from, p, Δt) for radius = v_p·Δt (Eq. 1): a prefix of byDistance(from).
    std::span<const RegionIndex> reach(RegionIndex from, Real radius) const;
    int reachCount(RegionIndex from, Real radius) const;

    /// p_m(from, to, p, Δt) with radius = v_p·Δt (Eq. 2); membership is d ≤ radius + 1e-9.
    Real probability(RegionIndex from, RegionIndex to, Real radius) const;
    Real probability(RegionIndex from, RegionIndex to, Real speed, Seconds dt) const
    {
        return probability(from, to, speed * dt);
    }
    /// p_m(from, ·) into out (size E).
    void row(RegionIndex from, Real radius, Eigen::Ref<RowVector> out) const;

    /// out(R) = Σ_R' L(R') p_m(R', R): one motion-model step of a general distribution.
    void propagate(const Eigen::Ref<const RowVector> &distribution, Real radius,
                   Eigen::Ref<RowVector> out) const;
    /// out += weight · propagate(appointment at `at`), where the appointment distribution is p_a at
    /// `at` and (1 − p_a)/(E − 1) elsewhere; O(E) through the cached column sums.
    void addPropagatedAppointment(RegionIndex at, Real pA, Real radius, Real weight,
                                  Eigen::Ref<RowVector> out) const;

    /// The reach level of a radius: how many distinct finite distances are ≤ radius + 1e-9. Every
    /// reach set is a function of the level alone, so caches are keyed by it.
    int level(Real radius) const;
    int levelCount() const { return static_cast<int>(m_breakpoints.size()); }
    /// c(R, level) = Σ_R' [d(R', R) ≤ D_level] / n(R', level), computed once per level (thread-safe).
    const RowVector &columnSums(int level) const;

private:
    int reachCountAtLevel(RegionIndex from, int level) const;
    RowVector computeColumnSums(int level) const;

    int m_regionCount = 0;
    /// Per region, reachable regions sorted by distance (CSR: m_orderBegin[r] … m_orderBegin[r+1]).
    std::vector<RegionIndex> m_order;
    std::vector<Real> m_orderDistance;
    std::vector<int> m_orderBegin;
    /// The distinct finite distances of the floor, ascending (D_1 = 0 first).
    std::vector<Real> m_breakpoints;
    Matrix m_distance;

    mutable std::mutex m_cacheMutex;
    mutable std::vector<std::unique_ptr<RowVector>> m_columnSumStore;
    std::unique_ptr<std::atomic<const RowVector *>[]> m_columnSums;
};

} // namespace musb
